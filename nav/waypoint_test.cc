#include "nav/waypoint.h"

#include <doctest/doctest.h>

#include <limits>

using namespace norm;
using namespace norm::nav;

TEST_CASE("the waypoint behind or in front of the person, kept in free space") {
  sim::World w;
  w.walls = {{{0, 0}, {20, 0}}, {{0, 3}, {20, 3}}, {{0, 0}, {0, 3}}};
  w.finish();
  GlobalPlanner p(w);
  PersonPose walking_east{{10, 1.5}, {1, 0}};
  Vec2 b = waypoint(p, walking_east, WaypointMode::Behind, 1.2);
  CHECK(b.x == doctest::Approx(8.8));
  CHECK(b.y == doctest::Approx(1.5));
  Vec2 f = waypoint(p, walking_east, WaypointMode::InFront, 1.2);
  CHECK(f.x == doctest::Approx(11.2));
  // near the end wall: the point behind would be in the wall, so it moves toward the person
  PersonPose near_end{{1.0, 1.5}, {1, 0}};
  Vec2 e = waypoint(p, near_end, WaypointMode::Behind, 1.2);
  CHECK(p.free(e));
  CHECK(e.x > 0.3);
  CHECK(e.x <= 1.0);
  // NaN: the person's position, never NaN
  Vec2 n = waypoint(p, {{10, 1.5}, {std::numeric_limits<double>::quiet_NaN(), 0}}, WaypointMode::Behind, 1.2);
  CHECK(n.x == 10);
  WaypointMode m;
  CHECK(waypoint_mode("in-front", m));
  CHECK(m == WaypointMode::InFront);
  CHECK_FALSE(waypoint_mode("beside", m));
}
