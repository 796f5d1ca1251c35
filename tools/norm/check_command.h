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
};

// Returns the exit code: 0 clean (warnings allowed), 1 errors.
int run_check(const CheckArgs& args);

}  // namespace norm::cli
