#include "sim/pedsim.h"

#include <doctest/doctest.h>

#include "sim/crowd.h"

using namespace norm::sim;

TEST_CASE("a pedsim_ros scenario is imported: walls, waypoints, queues, agents, the robot") {
  std::vector<std::string> errors, warnings;
  std::optional<Scenario> s =
      load_pedsim(std::string(NORM_SOURCE_DIR) + "/examples/pedsim/corridor-crossing.xml", errors, warnings);
  REQUIRE(s.has_value());
  CHECK(errors.empty());
  CHECK(s->world.walls.size() == 5);
  CHECK(s->pedestrians.size() == 15);  // 6 + 6 + 3; the type-2 agent is the robot
  CHECK(s->robot.start == Vec2{1, 1.5});
  REQUIRE(s->queues.size() == 1);
  CHECK(s->queues[0].direction == doctest::Approx(3.14159265));
  CHECK(s->pedestrians[12].queue == "desk");
  CHECK(s->pedestrians[6].waypoints.size() == 3);
  // people of one <agent> are spread over dx by dy around (x, y)
  for (int k = 0; k < 6; ++k) {
    CHECK(std::fabs(s->pedestrians[static_cast<std::size_t>(k)].start.x - 4) <= 1.5);
    CHECK(std::fabs(s->pedestrians[static_cast<std::size_t>(k)].start.y - 3) <= 1.5);
  }
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find(":32:3: warning: <attraction>: not supported: ignored") != std::string::npos);
  // and it runs
  Crowd c(*s);
  for (int i = 0; i < 400; ++i) c.step(0.05, {});
  for (const Pedestrian& p : c.people()) CHECK(s->world.field.clearance(p.body.pos) > 0.05);
}

TEST_CASE("broken pedsim files get located errors") {
  std::vector<std::string> errors, warnings;
  CHECK_FALSE(parse_pedsim("p.xml", "<scenario><agent x=\"1\" y=\"2\" n=\"0\"/></scenario>", errors, warnings));
  CHECK(errors == std::vector<std::string>{
                      "p.xml:1:11: error: <agent>: attribute `n` must be a whole number of people (1 to 100000)"});
  errors.clear();
  CHECK_FALSE(parse_pedsim("p.xml", "<scenario>\n  <obstacle x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">\n", errors, warnings));
  CHECK(errors == std::vector<std::string>{"p.xml:3:1: error: <obstacle> is not closed"});
}
