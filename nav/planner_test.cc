#include "nav/planner.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace norm;
using namespace norm::nav;

namespace {
// An L-shaped corridor, 2 m wide: east along y in [0, 2], then north along x in [8, 10].
sim::World l_corridor() {
  sim::World w;
  w.walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 12}}, {{0, 2}, {8, 2}}, {{8, 2}, {8, 12}}, {{0, 0}, {0, 2}}};
  w.finish();
  return w;
}
}  // namespace

TEST_CASE("a path around an L-shaped corner keeps off the walls") {
  sim::World w = l_corridor();
  GlobalPlanner p(w);
  Plan plan = p.plan({1, 1}, {9, 11});
  REQUIRE_MESSAGE(plan.found, plan.error);
  CHECK(plan.path.front().x == doctest::Approx(1).epsilon(0.1));
  CHECK(sim::length(plan.path.back() - Vec2{9, 11}) < 0.1);
  // no shorter than the corner distance (8 m east, then 10 m north, cut by the bend), not much longer
  CHECK(plan.length > 16.0);
  CHECK(plan.length < 19.5);
  for (std::size_t i = 1; i < plan.path.size(); ++i)
    for (double t = 0; t <= 1; t += 0.1) {
      Vec2 q = plan.path[i - 1] + (plan.path[i] - plan.path[i - 1]) * t;
      CHECK(w.field.clearance(q) >= p.config().inflation() - 0.08);
    }
}

TEST_CASE("bad goals are reported, never a NaN path") {
  sim::World w = l_corridor();
  GlobalPlanner p(w);
  double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(p.plan({nan, 1}, {9, 11}).error == "the start is not a number");
  CHECK(p.plan({1, 1}, {9, nan}).error == "the goal is not a number");
  CHECK(p.plan({1, 1}, {100, 100}).error == "the goal (100, 100) is in a wall or off the map");
  // a goal right at a wall moves to free space nearby
  Plan near = p.plan({1, 1}, {5, 0.1});
  REQUIRE(near.found);
  CHECK(w.field.clearance(near.path.back()) >= p.config().inflation() - 0.08);
  // a closed-off room is unreachable
  sim::World closed = l_corridor();
  closed.walls.push_back({{4, 0}, {4, 2}});
  closed.finish();
  GlobalPlanner q(closed);
  Plan none = q.plan({1, 1}, {9, 11});
  CHECK_FALSE(none.found);
  CHECK(none.error == "the goal (9, 11) is unreachable from (1, 1)");
  CHECK(none.path.empty());
}
