// Reading a whole text file (scenarios, maps) within the simulator's
// input limits (sim/limits.h).
#pragma once

#include <string>

#include "compiler/diag/input_file.h"
#include "sim/limits.h"

namespace norm::sim {

// "" with the text in `out`, or why not ("it is a directory (give a regular file)").
inline std::string read_text_file(const std::string& path, std::string& out,
                                  std::size_t max_bytes = InputLimits::kTextFileBytes) {
  return read_input_file(path, max_bytes, out);
}

}  // namespace norm::sim
