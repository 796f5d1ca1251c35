// Reading a whole text file (scenarios, maps).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace norm::sim {

// False when the file cannot be opened.
inline bool read_text_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

}  // namespace norm::sim
