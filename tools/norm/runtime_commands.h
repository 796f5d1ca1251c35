// The runtime's commands: `norm build`, `norm run`, `norm test`, and the
// network dump of `norm check --dump=rete`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace norm::cli {

struct BuildArgs {
  std::string file, out, stdlib_dir;
};
int run_build(const BuildArgs& args);

struct RunArgs {
  std::string file;   // .norm or .normc
  std::string facts;  // JSON Lines; "-" = stdin
  std::string format = "text";  // text | jsonl
  bool trace = false;           // working memory and the preference chain each cycle
  std::vector<std::string> explain;  // operators to explain each cycle
  std::uint64_t seed = 1;
  bool timing = false;  // jsonl: the time of each step (not reproducible, so off by default)
  bool jit = false;     // the network's tests in native code (runtime/jit)
  bool ignore_unknown = false;  // unknown inputs and attributes: a warning once per key, not a frame error
  std::string stdlib_dir;
};
int run_run(const RunArgs& args);



// `norm check --dump=rete [--format=dot]` for one checked file.
int dump_rete(const std::string& file, const std::string& format, const std::string& stdlib_dir);

}  // namespace norm::cli
