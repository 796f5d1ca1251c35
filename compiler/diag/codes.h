// Every diagnostic code the compiler and the analysis report, with its
// default severity: the table the -W flags and `pragma warning` are
// checked against (compiler/diag/codes_test.cc checks that every code the
// sources report is in it).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "compiler/diag/diagnostic.h"

namespace norm {

struct CodeInfo {
  std::string_view code;
  Severity severity;  // by default; warnings and notes can be changed, errors cannot
};

const std::vector<CodeInfo>& diagnostic_codes();
// The codes whose level -W and `pragma warning` may set (warnings and notes).
std::vector<std::string> adjustable_codes();
// nullptr when `code` is not a diagnostic code.
const CodeInfo* find_code(std::string_view code);

}  // namespace norm
