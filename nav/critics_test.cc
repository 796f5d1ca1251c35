// Each critic alone, against costs computed by hand.
#include "nav/critics.h"

#include <doctest/doctest.h>

#include <limits>

using namespace norm;
using namespace norm::nav;

TEST_CASE("critics: goal, path, obstacle, forward, speed limit") {
  CriticParams p;
  CHECK(goal_cost({3, 4}, {0, 0}, p) == doctest::Approx(100.0));  // 20 per m, 5 m away
  CHECK(distance_to_path({1, 1}, {{0, 0}, {2, 0}}) == doctest::Approx(1.0));
  CHECK(distance_to_path({3, 0}, {{0, 0}, {2, 0}}) == doctest::Approx(1.0));  // beyond the end
  CHECK(obstacle_cost(2.0, 0.27, p) == 0);                                  // beyond the 0.4 m margin
  CHECK(obstacle_cost(0.47, 0.27, p) == doctest::Approx(80.0 * 0.2));       // 0.2 m inside the margin
  CHECK(obstacle_cost(0.2, 0.27, p) == p.collision);                        // touching
  CHECK(forward_cost(-0.5, 0.05, p) == doctest::Approx(20.0 * 0.5 * 0.05));
  CHECK(forward_cost(0.5, 0.05, p) == 0);
  CHECK(speed_limit_cost(0.6, 0.4, 0.05, p) == doctest::Approx(200.0 * 0.04 * 0.05));
  CHECK(speed_limit_cost(0.3, 0.4, 0.05, p) == 0);
}

TEST_CASE("critics: the social cost is an asymmetric Gaussian, longer ahead of a walking person") {
  CriticParams p;
  sim::Body standing{{0, 0}, {0, 0}, 0.25};
  CHECK(social_cost({0, 0}, standing, p) == doctest::Approx(40.0));
  CHECK(social_cost({0, 0.5}, standing, p) == doctest::Approx(40.0 * std::exp(-0.5)));  // one sigma to the side
  sim::Body walking{{0, 0}, {1, 0}, 0.25};  // 1 m/s east: 2 m ahead
  CHECK(social_cost({2, 0}, walking, p) == doctest::Approx(40.0 * std::exp(-0.5)));
  CHECK(social_cost({-0.5, 0}, walking, p) == doctest::Approx(40.0 * std::exp(-0.5)));  // 0.5 m behind
  CHECK(social_cost({2, 0}, walking, p) > social_cost({-2, 0}, walking, p));
  CHECK(social_cost({10, 10}, walking, p) == 0);
}

TEST_CASE("path angle: off while the robot faces the target; the final heading's angle to it when it faces away") {
  CriticParams p;
  // Facing the target (0.3 rad off, under 0.785): no cost, whatever the end.
  CHECK(path_angle_cost(0.3, {0, 0}, 3.0, {1, 0}, {5, 0}, p) == 0);
  // Facing away (pi): the end at (1, 0) heading pi/2, target (5, 0): the
  // angle from +y to +x is pi/2, so the cost is 8 * pi/2.
  CHECK(path_angle_cost(3.14159265, {0, 0}, 1.5707963, {1, 0}, {5, 0}, p) == doctest::Approx(8 * 1.5707963));
  // Turned round by the end: nothing to pay.
  CHECK(path_angle_cost(3.14159265, {0, 0}, 0.0, {1, 0}, {5, 0}, p) == doctest::Approx(0).epsilon(1e-9));
}

TEST_CASE("goal angle: only near the goal; the angle between the final heading and the goal's") {
  CriticParams p;
  CHECK(goal_angle_cost(1.5, 0.0, 1.0, p) == 0);  // farther than 1 m
  CHECK(goal_angle_cost(0.5, 0.0, std::numeric_limits<double>::quiet_NaN(), p) ==
        0);                                                          // no heading wanted
  CHECK(goal_angle_cost(0.5, 0.0, 1.0, p) == doctest::Approx(6.0));  // 1 rad off: 6 per rad
  CHECK(goal_angle_cost(0.5, 3.0, -3.0, p) ==
        doctest::Approx(6.0 * (2 * 3.14159265358979 - 6.0)));  // the short way round
}
