// libFuzzer target over the scenario readers: the bytes as a YAML scenario
// and as a pedsim XML file; what is accepted runs a few steps of the crowd
// and of perception. Errors are fine; crashes, sanitizer reports and hangs
// are bugs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/crowd.h"
#include "sim/pedsim.h"
#include "sim/perception.h"

namespace {
void run(const norm::sim::Scenario& s) {
  if (s.pedestrians.size() > 2000) return;  // big but valid: not this target's business
  norm::sim::Crowd c(s);
  norm::sim::Perception p;
  norm::sim::Body robot{s.robot.start, {}, s.robot.limits.radius};
  for (int i = 0; i < 5; ++i) {
    c.step(s.time_step, {robot});
    p.perceive(s.world, robot, c);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> errors, warnings;
  if (auto s = norm::sim::parse_scenario("fuzz.yaml", text, errors)) run(*s);
  errors.clear();
  if (auto s = norm::sim::parse_pedsim("fuzz.xml", text, errors, warnings)) run(*s);
  return 0;
}
