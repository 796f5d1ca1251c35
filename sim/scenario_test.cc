#include "sim/scenario.h"

#include <doctest/doctest.h>

using namespace norm::sim;

namespace {
const char* kGood = R"(name: corridor-test
duration: 60
seed: 7
walls:
  - [0, 0, 20, 0]
  - [0, 3, 20, 3]
regions:
  - {name: hall, topology: corridor, polygon: [[0, 0], [20, 0], [20, 3], [0, 3]]}
queues:
  - {name: coffee, head: [18, 1.5], direction: 180}
robot: {start: [1, 1.5], max_speed: 1.0}
person: {path: [[2, 1.5], [19, 1.5]], speed: 0.3}
pedestrians:
  - {start: [10, 1], waypoints: [[15, 2], [5, 2]], speed: 1.1, group: 1}
  - {start: [12, 2], standing: true}
  - {start: [16, 1.5], queue: coffee}
)";

std::vector<std::string> errors_of(const std::string& text) {
  std::vector<std::string> errors;
  CHECK_FALSE(parse_scenario("s.yaml", text, errors).has_value());
  return errors;
}
}  // namespace

TEST_CASE("a scenario is read with its units and defaults") {
  std::vector<std::string> errors;
  std::optional<Scenario> s = parse_scenario("s.yaml", kGood, errors);
  std::string first = errors.empty() ? std::string() : errors[0];
  REQUIRE_MESSAGE(s.has_value(), first);
  CHECK(s->name == "corridor-test");
  CHECK(s->seed == 7);
  CHECK(s->time_step == doctest::Approx(0.05));
  CHECK(s->world.walls.size() == 2);
  CHECK(s->world.topology_at({5, 1}) == Topology::Corridor);
  CHECK(s->queues[0].direction == doctest::Approx(3.14159265).epsilon(1e-6));
  CHECK(s->pedestrians.size() == 3);
  CHECK(s->pedestrians[1].standing);
  CHECK(s->pedestrians[2].queue == "coffee");
  CHECK(s->person.path.size() == 2);
}

TEST_CASE("every error in a scenario has a file, a line, a column and a key path") {
  std::string bad = kGood;
  SUBCASE("unknown key, with a suggestion") {
    bad.replace(bad.find("duration"), 8, "duraton");
    CHECK(errors_of(bad) == std::vector<std::string>{"s.yaml:2:1: error: duraton: unknown key; did you mean `duration`?"});
  }
  SUBCASE("a waypoint inside a wall") {
    bad.replace(bad.find("[15, 2]"), 7, "[15, 2.9]");
    CHECK(errors_of(bad) == std::vector<std::string>{
                                "s.yaml:14:34: error: pedestrians[0].waypoints[0]: (15, 2.9) is inside a wall: 0.1 m "
                                "from it, a body needs 0.25 m"});
  }
  SUBCASE("a region that is not a simple polygon") {
    bad.replace(bad.find("[[0, 0], [20, 0], [20, 3], [0, 3]]"), 34, "[[0, 0], [20, 3], [20, 0], [0, 3]]");
    CHECK(errors_of(bad) == std::vector<std::string>{
                                "s.yaml:8:47: error: regions[0].polygon: not a simple polygon: edges 1 and 3 cross"});
  }
  SUBCASE("a missing field") {
    bad.replace(bad.find("robot: {start: [1, 1.5], max_speed: 1.0}"), 40, "robot: {max_speed: 1.0}");
    CHECK(errors_of(bad) == std::vector<std::string>{"s.yaml:11:8: error: robot: `start` is missing"});
  }
  SUBCASE("a bad topology, a bad number, an unknown queue: all reported") {
    bad.replace(bad.find("topology: corridor"), 18, "topology: coridor");
    bad.replace(bad.find("speed: 1.1"), 10, "speed: fast");
    bad.replace(bad.find("queue: coffee"), 13, "queue: cofee");
    CHECK(errors_of(bad) ==
          std::vector<std::string>{
              "s.yaml:8:28: error: regions[0].topology: `coridor` is not a topology (open, corridor, "
              "nearing-intersection, on-intersection); did you mean `corridor`?",
              "s.yaml:14:59: error: pedestrians[0].speed: `fast` is not a number",
              "s.yaml:16:31: error: pedestrians[2].queue: no queue named `cofee`; did you mean `coffee`?"});
  }
  SUBCASE("the person's path through a wall") {
    bad.replace(bad.find("[19, 1.5]], speed: 0.3"), 9, "[19, 5]");
    auto e = errors_of(bad);
    REQUIRE(e.size() == 1);
    CHECK(e[0] == "s.yaml:12:27: error: person.path[1]: the way from the previous point to (19, 5) crosses a wall");
  }
  SUBCASE("broken YAML") {
    CHECK(errors_of("name: [unclosed\n") ==
          std::vector<std::string>{"s.yaml:2:1: error: did not find expected ',' or ']' (while parsing a flow sequence)"});
  }
}
