// `norm check`: load, check and report; optionally dump what was understood.
#pragma once

#include <string>
#include <vector>

#include "compiler/diag/diagnostic.h"

namespace norm::cli {

struct CheckArgs {
  std::vector<std::string> files;
  std::string format = "text";  // text | json
  std::string dump;             // "" | ast
  DiagnosticOptions diag;
  std::string stdlib_dir;
  bool analysis = true;  // run the preference analysis on a clean program
  bool stats = false;    // print the analysis' size and time
  long analysis_budget = 0;  // search steps; 0: the default
  std::string analysis_mode = "auto";  // full, pairwise, or auto (pairwise above 40 operators)
  std::string soar_schema;  // .soar files: the schema module or file ("" infer)
};

struct MatrixArgs {
  std::string file;
  std::string format = "text";  // text | markdown | csv | json | html
  std::string stdlib_dir;
  std::string compare;  // a hand-made matrix (CSV) to compare with
};
int run_matrix(const MatrixArgs& args);

// Returns the exit code: 0 clean (warnings allowed), 1 errors.
int run_check(const CheckArgs& args);

}  // namespace norm::cli
