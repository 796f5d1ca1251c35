// `norm test`: the `test` blocks of .norm files (or of every .norm file
// under a folder), as pytest runs a suite: a name filter, a summary, and
// JUnit XML for CI servers.
#pragma once

#include <string>
#include <vector>

namespace norm::cli {

struct TestArgs {
  std::vector<std::string> files;     // .norm files or folders (searched for .norm files, recursively)
  std::vector<std::string> keywords;  // -k: only tests whose name contains one of these
  std::string format = "text";        // text | junit (JUnit XML on stdout)
  std::string stdlib_dir;
  bool verbose = false;
};
int run_test(const TestArgs& args);

}  // namespace norm::cli
