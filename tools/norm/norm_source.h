// A norm file named on the command line, as `check`, `matrix`, `build`,
// `run` and `test` take it: `-` (or /dev/stdin) is standard input, as
// editors pipe a buffer; a file that is something else (a compiled
// network, a scenario, a pedsim file, perception frames, a table, binary
// data) is named for what it is instead of getting a cascade of syntax
// errors.
#pragma once

#include <optional>
#include <string>

#include "compiler/diag/diagnostic.h"
#include "compiler/diag/source.h"
#include "compiler/sema/compile.h"

namespace norm::cli {

// "-" or /dev/stdin.
bool is_stdin(const std::string& arg);

// "" when `path` may be norm source; else "norm: error: PATH: this is ...\n".
// `normc_ok`: a compiled network is fine here (run).
std::string not_norm_source(const std::string& path, bool normc_ok = false);

// Compiles `arg`: the file, or standard input (read in full, bounded by
// opts.max_file_bytes) named "<stdin>" in diagnostics.
std::optional<Program> compile_arg(const std::string& arg, SourceManager& sm, DiagnosticBag& diags,
                                   const CompileOptions& opts);

}  // namespace norm::cli
