// From a .norm file (or a .normc) to a runtime network, for the CLI and the
// embedding API (include/norm/compile.h).
#pragma once

#include <optional>
#include <string>

#include "compiler/diag/diagnostic.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "norm/agent.h"

namespace norm {

struct BuiltNetwork {
  std::optional<Program> program;  // absent when loaded from a .normc
  rt::NetworkPtr network;
};

// `path` ending in .normc is read as a compiled network; anything else is
// compiled. Diagnostics go to `diags` (with `sm`), load errors to `error`.
BuiltNetwork build_network(const std::string& path, SourceManager& sm, DiagnosticBag& diags, std::string& error,
                           const CompileOptions& opts = {}, const LowerOptions& lopts = {});

}  // namespace norm
