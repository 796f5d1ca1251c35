// The front end's entry points: a .norm file (and its imports) in, a checked
// Program out, with every problem as a diagnostic.
#pragma once

#include <optional>
#include <string>

#include "compiler/diag/diagnostic.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/parse.h"

namespace norm {

struct CompileOptions {
  ParseLimits limits;
  std::size_t max_file_bytes = 8u << 20;  // larger files are refused (file-too-large)
  std::string stdlib_dir;  // "" = the stdlib embedded in the binary
};

// Loads `path` and everything it imports, and checks the program. Returns no
// program when there are errors (all in `diags`).
std::optional<Program> compile_file(const std::string& path, SourceManager& sm,
                                    DiagnosticBag& diags, const CompileOptions& opts = {});

// The same for text held in memory (tests, fuzzing); `name` is its path.
std::optional<Program> compile_source(const std::string& name, std::string text, SourceManager& sm,
                                      DiagnosticBag& diags, const CompileOptions& opts = {});

}  // namespace norm
