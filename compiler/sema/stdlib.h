// The standard library (stdlib/*.norm), embedded in the binary at build time.
#pragma once

#include <string>
#include <vector>

namespace norm {

struct StdlibFile {
  std::string module;  // "std.proxemics"
  std::string path;    // "std/proxemics.norm", under stdlib/
  std::string text;
};
const std::vector<StdlibFile>& stdlib_files();

}  // namespace norm
