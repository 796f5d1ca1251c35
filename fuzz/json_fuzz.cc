// libFuzzer target over the command line's JSON readers, the code `norm
// run --facts` and `norm experiment merge` run: the bytes as one line,
// parsed, then converted to a perception frame against the social-speed
// norms' schema and given to an agent that decides, and read as a run
// record. Errors are fine; crashes, sanitizer reports and hangs are bugs.
// Seeds: the golden frames and run records (tools/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "norm/agent.h"
#include "norm/compile.h"
#include "tools/norm/facts.h"
#include "tools/norm/json.h"
#include "tools/norm/records.h"

namespace {

norm::rt::Agent& agent() {
  static std::unique_ptr<norm::rt::Agent> a = [] {
    std::string error;
    norm::rt::NetworkPtr net = norm::rt::compile_norm(NORM_SOURCE_DIR "/norms/social-speed.norm", error);
    if (!net) std::abort();  // the target is of no use without its norms
    return std::make_unique<norm::rt::Agent>(net);
  }();
  return *a;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  norm::cli::Json j;
  std::string error;
  norm::cli::JsonLimits limits;
  limits.max_values = 100'000;  // the same code as the default, smaller inputs
  if (!norm::cli::parse_json(text, j, error, limits)) return 0;
  norm::rt::Frame f;
  if (norm::cli::to_frame(j, agent(), f, error) && agent().set_frame(f).ok()) agent().step();
  norm::exp::RunRecord r;
  (void)norm::cli::record_from_json(j, r);
  return 0;
}
