// Each force term against values computed by hand from the formulas
// (Helbing & Molnar 1995; Moussaid et al. 2009), with the default
// parameters.
#include "sim/forces.h"

#include <doctest/doctest.h>

using namespace norm::sim;

TEST_CASE("driving force: relaxation toward the desired velocity") {
  SocialForceParams p;  // tau = 0.5 s
  Vec2 f = driving_force({1.2, 0}, {0.2, 0.5}, p);
  CHECK(f.x == doctest::Approx(2.0));   // (1.2 - 0.2) / 0.5
  CHECK(f.y == doctest::Approx(-1.0));  // (0 - 0.5) / 0.5
}

TEST_CASE("wall force: A_w at contact, decaying with B_w, zero far away") {
  SocialForceParams p;  // A_w = 6 m/s^2, B_w = 0.25 m
  CHECK(wall_force(0.25, {0, 1}, 0.25, p).y == doctest::Approx(6.0));
  CHECK(wall_force(0.5, {0, 1}, 0.25, p).y == doctest::Approx(2.207276647));  // 6 e^-1
  CHECK(wall_force(0.5, {1, 0}, 0.25, p).x == doctest::Approx(2.207276647));
  Vec2 far = wall_force(1.8, {0, 1}, 0.25, p);
  CHECK(far.x == 0);
  CHECK(far.y == 0);
}

TEST_CASE("agent force (Moussaid 2009): braking head-on, sideways when off-axis") {
  SocialForceParams p;
  Body me{{0, 0}, {1, 0}, 0.25};
  // Straight ahead, standing: t = 2(1,0) + (1,0) = (3,0), B = 1.05, theta = 0:
  // braking only, -4.5 exp(-2/1.05).
  Vec2 ahead = agent_force(me, Body{{2, 0}, {0, 0}, 0.25}, p);
  CHECK(ahead.x == doctest::Approx(-0.669861364));
  CHECK(ahead.y == doctest::Approx(0).epsilon(1e-12));
  // Ahead and to the left: pushed back and to the right.
  Vec2 left = agent_force(me, Body{{2, 1}, {0, 0}, 0.25}, p);
  CHECK(left.x == doctest::Approx(-0.150158024));
  CHECK(left.y == doctest::Approx(-0.366093266));
  // Mirror image.
  Vec2 right = agent_force(me, Body{{2, -1}, {0, 0}, 0.25}, p);
  CHECK(right.x == doctest::Approx(-0.150158024));
  CHECK(right.y == doctest::Approx(0.366093266));
  // Beyond the neighbour range: nothing.
  Vec2 far = agent_force(me, Body{{10, 0}, {0, 0}, 0.25}, p);
  CHECK(far.x == 0);
  // Overlapping bodies: the contact force pushes apart (50 m/s^2 per m).
  Body still{{0, 0}, {0, 0}, 0.25};
  Vec2 contact = agent_force(still, Body{{0.4, 0}, {0, 0}, 0.25}, p);
  CHECK(contact.x < -0.1 * p.contact_stiffness * 0.9);
}

TEST_CASE("robot force: from the robot's edge, toward where it is going, and contact") {
  SocialForceParams p;  // 3 m/s^2 at contact, 0.35 m decay, 0.5 s ahead
  Body me{{0, 0}, {0, 0}, 0.25};
  Body standing{{1, 0}, {0, 0}, 0.3};
  Vec2 f = robot_force(me, standing, p);
  CHECK(f.x == doctest::Approx(-3 * std::exp((0.55 - 1.0) / 0.35)));  // pushed away along -x
  CHECK(f.y == doctest::Approx(0));
  // coming at 1 m/s: taken 0.5 m nearer
  Body coming{{1, 0}, {-1, 0}, 0.3};
  CHECK(robot_force(me, coming, p).x == doctest::Approx(-3 * std::exp((0.55 - 0.5) / 0.35)));
  // going away at 1 m/s: it is nearer now than then, so now counts
  Body going{{1, 0}, {1, 0}, 0.3};
  CHECK(robot_force(me, going, p).x == doctest::Approx(f.x));
  // far: nothing; overlapping: the contact force too
  CHECK(robot_force(me, Body{{9, 0}, {0, 0}, 0.3}, p).x == 0);
  Body touching{{0.45, 0}, {0, 0}, 0.3};
  CHECK(robot_force(me, touching, p).x ==
        doctest::Approx(-3 * std::exp(0.1 / 0.35) - p.contact_stiffness * 0.1));
}
