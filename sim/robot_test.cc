#include "sim/robot.h"

#include <doctest/doctest.h>

using namespace norm::sim;

TEST_CASE("the base accelerates within its limits and drives arcs exactly") {
  World w;
  RobotPlant r({{0, 0}, 0, 0, 0});
  r.step(1.0, 0, 0.1, w, {});
  CHECK(r.state().v == doctest::Approx(0.1));  // 1 m/s^2 for 0.1 s
  for (int i = 0; i < 20; ++i) r.step(5.0, 0, 0.1, w, {});
  CHECK(r.state().v == doctest::Approx(1.0));  // capped at max_speed
  r.step(0, 0, 0.1, w, {});
  CHECK(r.state().v == doctest::Approx(0.8));  // 2 m/s^2 slowing down
  // a full circle at v = 0.5 m/s, omega = 0.5 rad/s: radius 1 m, back to the start
  RobotPlant c({{0, 0}, 0, 0.5, 0.5});
  double steps = 2 * 3.141592653589793 / 0.5 / 0.01;
  for (int i = 0; i < static_cast<int>(std::round(steps)); ++i) c.step(0.5, 0.5, 0.01, w, {});
  CHECK(length(c.state().pos) < 0.01);
}

TEST_CASE("collisions are counted, and the base does not go through a wall") {
  World w;
  w.walls = {{{2, -5}, {2, 5}}};
  w.finish();
  RobotPlant r({{0, 0}, 0, 0, 0});
  for (int i = 0; i < 100; ++i) r.step(1.0, 0, 0.05, w, {});
  CHECK(r.wall_collisions() == 1);  // one contact, however long it lasts
  CHECK(r.state().pos.x < 2 - 0.27 + 0.06);
  std::vector<Body> people = {{{r.state().pos.x, 0.4}, {}, 0.25}};
  r.step(0, 0, 0.05, w, people);
  CHECK(r.people_collisions() == 1);
}
