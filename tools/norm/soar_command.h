// `norm export soar`, `norm import soar`, and the Soar files `norm check`
// reads (docs/soar.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/diag/diagnostic.h"
#include "compiler/sema/compile.h"

namespace norm::cli {

struct ExportArgs {
  std::string file;
  std::string out;  // the folder
  std::string stdlib_dir;
};
int run_export_soar(const ExportArgs& args);

struct ImportArgs {
  std::vector<std::string> files;
  std::string out;     // the .norm file; "" or "-": standard output
  std::string schema;  // a module path or a .norm file; "": inferred
  std::string name;    // the module name written; "": from the output's name
  std::string stdlib_dir;
};
int run_import_soar(const ImportArgs& args);

// Reads Soar files, imports them and checks the result; the program's
// operators and preferences point at the Soar productions they came from.
std::optional<Program> compile_soar(const std::vector<std::string>& files, const std::string& schema,
                                    SourceManager& sm, DiagnosticBag& diags, const CompileOptions& opts);

bool is_soar_file(const std::string& path);

}  // namespace norm::cli
