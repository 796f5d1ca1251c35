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

TEST_CASE("<agent followed=\"true\"> is the person the robot follows") {
  std::vector<std::string> errors, warnings;
  std::optional<Scenario> s =
      load_pedsim(std::string(NORM_SOURCE_DIR) + "/examples/pedsim/corridor-follow.xml", errors, warnings);
  REQUIRE(s.has_value());
  CHECK(errors.empty());
  CHECK(s->pedestrians.size() == 12);  // the followed person is not one of the crowd
  REQUIRE(s->person.path.size() == 3);
  CHECK(s->person.path[0] == Vec2{3, 3});
  CHECK(s->person.path[1] == Vec2{15, 3});
  CHECK(s->person.path[2] == Vec2{15, 14});
  CHECK(s->person.speed == 0.8);
  CHECK(s->person.wait_for_robot == 6);
  CHECK(s->robot.start == Vec2{1, 3});
  CHECK(s->sources.size() == 1);

  auto one = [&](const std::string& agent) {
    errors.clear();
    std::string text = "<scenario>\n<waypoint id=\"a\" x=\"5\" y=\"0\"/><queue id=\"q\" x=\"9\" y=\"0\"/>\n" + agent +
                       "\n</scenario>";
    std::optional<Scenario> r = parse_pedsim("p.xml", text, errors, warnings);
    return r ? std::string("ok ") + std::to_string(r->person.path.size()) + " " + r->person.queue : errors.at(0);
  };
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"true\"><addwaypoint id=\"a\"/><addqueue id=\"q\"/></agent>") ==
        "ok 2 q");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"false\"><addwaypoint id=\"a\"/></agent>") == "ok 0 ");
  CHECK(one("<agent x=\"0\" y=\"0\" n=\"2\" followed=\"true\"><addwaypoint id=\"a\"/></agent>") ==
        "p.xml:3:1: error: <agent>: the followed person is one person: `n` must be 1");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"yes\"/>") ==
        "p.xml:3:1: error: <agent>: attribute `followed` must be true or false, not `yes`");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"true\"/>") ==
        "p.xml:3:1: error: <agent>: the followed person needs an <addwaypoint> to walk to");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"true\" speed=\"0\"><addwaypoint id=\"a\"/></agent>") ==
        "p.xml:3:1: error: <agent>: attribute `speed` must be above 0 and at most 3 m/s");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"true\"><addwaypoint id=\"b\"/></agent>") ==
        "p.xml:3:36: error: <addwaypoint>: no waypoint `b`");
  CHECK(one("<agent x=\"0\" y=\"0\" followed=\"true\"><addwaypoint id=\"a\"/></agent>\n"
            "<agent x=\"1\" y=\"0\" followed=\"true\"><addwaypoint id=\"a\"/></agent>") ==
        "p.xml:4:1: error: <agent>: a second followed person: the robot follows one");
}

TEST_CASE("the XML is read as XML: a DOCTYPE, entity and character references") {
  std::vector<std::string> errors, warnings;
  std::optional<Scenario> s = parse_pedsim(
      "p.xml",
      "<?xml version=\"1.0\"?>\n<!DOCTYPE scenario [ <!ENTITY far \"40\"> ]>\n<scenario>\n"
      "  <waypoint id=\"a&amp;b\" x=\"&far;\" y=\"&#51;\" r=\"1\"/>\n"
      "  <agent x=\"4\" y=\"3\"><addwaypoint id=\"a&amp;b\"/></agent>\n</scenario>\n",
      errors, warnings);
  REQUIRE(s.has_value());
  CHECK(errors.empty());
  REQUIRE(s->pedestrians.size() == 1);
  REQUIRE(s->pedestrians[0].waypoints.size() == 1);
  CHECK(s->pedestrians[0].waypoints[0].at == Vec2{40, 3});
  // errors keep their line and column
  errors.clear();
  CHECK_FALSE(parse_pedsim("p.xml", "<scenario>\n  <agent x=\"1\" y=\"1\">\n</scenario>\n", errors, warnings));
  CHECK(errors == std::vector<std::string>{"p.xml:3:3: error: this end tag does not close <agent>, opened at 2:3"});
}
