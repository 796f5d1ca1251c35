// The office map of the thesis (examples/office): every scenario reads
// clean, and the crowd runs it: the followed person gets through each
// section at 0.8 m/s (queueing in section 1), nobody walks into a wall,
// and the same seed gives the same run. The robot is not in these runs (a
// reactive person would wait for a robot that stands still).
#include <doctest/doctest.h>

#include <string>

#include "sim/crowd.h"
#include "sim/perception.h"

using namespace norm::sim;

namespace {
Scenario load(int k) {
  std::vector<std::string> errors;
  std::string path = std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-" + std::to_string(k) + ".yaml";
  std::optional<Scenario> s = load_scenario(path, errors);
  std::string all;
  for (const std::string& e : errors) all += e + "\n";
  REQUIRE_MESSAGE(s.has_value(), all);
  return *s;
}

struct RunResult {
  double arrived_at = -1;  // s, when the followed person arrived
  double worst_clearance = 1e9;
  bool queued = false;
  std::uint64_t hash = 0;
};

RunResult run(const Scenario& s) {
  Crowd crowd(s);
  Perception perception;
  RunResult r;
  Body robot{s.robot.start, {}, s.robot.limits.radius};
  for (double t = 0; t < s.duration; t += s.time_step) {
    crowd.step(s.time_step, {});
    const Pedestrian& person = crowd.people()[crowd.followed()];
    r.queued = r.queued || crowd.in_queue(crowd.followed());
    if (person.arrived && r.arrived_at < 0) r.arrived_at = t;
    for (const Pedestrian& p : crowd.people())
      r.worst_clearance = std::min(r.worst_clearance, s.world.field.clearance(p.body.pos));
    perception.perceive(s.world, robot, crowd);
  }
  r.hash = crowd.hash();
  return r;
}
}  // namespace

TEST_CASE("the office scenarios run: the person gets through every section") {
  for (int k = 0; k <= 5; ++k) {
    CAPTURE(k);
    Scenario s = load(k);
    RunResult r = run(s);
    CHECK(r.arrived_at > 0);                  // within the scenario's duration
    CHECK(r.worst_clearance > 0.1);           // nobody in a wall
    if (k == 0 || k == 1) CHECK(r.queued);    // section 1: the person queues
    if (k == 0) {
      CHECK(r.arrived_at > 100);              // the whole map: 77 m of path and a queue
      CHECK(r.arrived_at < 200);
    }
    if (k > 0) {
      CHECK(r.arrived_at > 20);               // a section: about 20-25 m, or the queue
      CHECK(r.arrived_at < 95);
    }
  }
}

TEST_CASE("an office scenario gives the same run twice, bit for bit") {
  Scenario s = load(4);
  CHECK(run(s).hash == run(s).hash);
}
