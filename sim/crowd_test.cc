#include "sim/crowd.h"

#include <doctest/doctest.h>

#include <algorithm>

using namespace norm::sim;

namespace {
Scenario corridor() {
  Scenario s;
  s.world.walls = {{{0, 0}, {20, 0}}, {{0, 3}, {20, 3}}};
  s.world.finish();
  return s;
}
PedestrianSpec walker(Vec2 start, std::vector<Vec2> to, double speed = 1.2) {
  PedestrianSpec p;
  p.start = start;
  for (Vec2 w : to) p.waypoints.push_back({w, 0.5});
  p.speed = speed;
  return p;
}
double run(Crowd& c, double seconds, const std::vector<Body>& others = {}) {
  double min_gap = 1e9;
  for (double t = 0; t < seconds; t += 0.05) {
    c.step(0.05, others);
    const auto& ps = c.people();
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j) min_gap = std::min(min_gap, length(ps[i].body.pos - ps[j].body.pos));
  }
  return min_gap;
}
}  // namespace

TEST_CASE("a pedestrian reaches its desired speed and its waypoint") {
  Scenario s;
  s.pedestrians.push_back(walker({0, 0}, {{10, 0}, {0, 0}}));
  SocialForceParams exact;
  exact.speed_spread = 0;  // exactly the desired speed the scenario gives
  Crowd c(s, exact);
  run(c, 3);
  CHECK(length(c.people()[0].body.vel) == doctest::Approx(1.2).epsilon(0.02));
  run(c, 5.5);  // 10 m at 1.2 m/s, after the relaxation
  CHECK(c.people()[0].next == 1);  // reached the first waypoint, heading back
}

TEST_CASE("two people meeting head-on in a corridor pass each other") {
  Scenario s = corridor();
  s.pedestrians.push_back(walker({1, 1.45}, {{19, 1.5}, {1, 1.5}}));
  s.pedestrians.push_back(walker({19, 1.55}, {{1, 1.5}, {19, 1.5}}));
  Crowd c(s);
  double gap = run(c, 20);  // 18 m at 1.2 m/s, and the detour
  CHECK(gap > 0.5);  // never closer than two bodies
  CHECK(c.people()[0].next == 1);  // both got through
  CHECK(c.people()[1].next == 1);
}

TEST_CASE("walls keep people clear") {
  Scenario s = corridor();
  s.pedestrians.push_back(walker({1, 0.4}, {{19, 0.3}, {1, 0.3}}));  // aims close to the wall
  Crowd c(s);
  double closest = 1e9;
  for (int i = 0; i < 300; ++i) {
    c.step(0.05, {});
    closest = std::min(closest, s.world.field.clearance(c.people()[0].body.pos));
  }
  CHECK(closest > 0.15);
}

TEST_CASE("people go around the robot") {
  Scenario s;
  s.pedestrians.push_back(walker({0, 0.05}, {{10, 0}, {0, 0}}));
  Crowd c(s);
  Body robot{{5, 0}, {0, 0}, 0.3};
  double closest = 1e9;
  for (int i = 0; i < 200; ++i) {
    c.step(0.05, {robot});
    closest = std::min(closest, length(c.people()[0].body.pos - robot.pos));
  }
  CHECK(closest > 0.45);
}

TEST_CASE("a queue forms behind its head, serves, and moves up") {
  Scenario s;
  s.queues.push_back({"coffee", {0, 0}, 0, 0.8, 2.0});  // grows toward +x
  for (int k = 0; k < 3; ++k) {
    PedestrianSpec p;
    p.start = {5.0 + k, 2};
    p.queue = "coffee";
    s.pedestrians.push_back(p);
  }
  Crowd c(s);
  run(c, 1.5);
  REQUIRE(c.queue_members(0).size() == 3);
  run(c, 6);  // walk there, then the first is served after 2 s
  CHECK(c.queue_members(0).size() <= 2);
  std::size_t front = c.queue_members(0).front();
  // the next one moves up to the head within 2 s (and, served there, may leave again)
  double closest = 1e9;
  for (int k = 0; k < 40; ++k) {
    c.step(0.05, {});
    closest = std::min(closest, length(c.people()[front].body.pos - c.queue_slot(0, 0)));
  }
  CHECK(closest < 0.5);
}

TEST_CASE("the same scenario gives the same run, bit for bit; agent order does not matter") {
  Scenario s = corridor();
  for (int k = 0; k < 12; ++k)
    s.pedestrians.push_back(walker({1.0 + k, 0.6 + 0.15 * k}, {{19.0 - k, 2.4 - 0.1 * k}, {1, 1.5}}, 0.9 + 0.05 * k));
  Crowd a(s), b(s);
  run(a, 10);
  run(b, 10);
  CHECK(a.hash() == b.hash());
  Scenario other_seed = s;
  other_seed.seed = 2;  // the seed draws the desired speeds
  Crowd d(other_seed);
  run(d, 10);
  CHECK(d.hash() != a.hash());
  // Without the drawn speeds, the order of the agents does not matter.
  SocialForceParams exact;
  exact.speed_spread = 0;
  Crowd e(s, exact);
  run(e, 10);
  Scenario r = s;
  std::reverse(r.pedestrians.begin(), r.pedestrians.end());
  Crowd c(r, exact);
  run(c, 10);
  double worst = 0;
  for (std::size_t i = 0; i < s.pedestrians.size(); ++i)
    worst = std::max(worst, length(e.people()[i].body.pos - c.people()[s.pedestrians.size() - 1 - i].body.pos));
  CHECK(worst < 1e-9);  // only the order of floating-point sums differs
}

TEST_CASE("five people queue at the documented spacing and are served in order") {
  Scenario s;
  s.queues.push_back({"desk", {0, 0}, 1.5707963267948966, 0.8, 3.0});  // grows toward +y, 0.8 m apart
  for (int k = 0; k < 5; ++k) {
    PedestrianSpec p;
    p.start = {3.0 + 0.7 * k, -2.0 + 0.3 * k};
    p.queue = "desk";
    s.pedestrians.push_back(p);
  }
  Crowd c(s);
  run(c, 12);  // they walk to their places; the first has been served by now or soon
  std::vector<std::size_t> served_order;
  std::vector<std::size_t> before(c.queue_members(0).begin(), c.queue_members(0).end());
  // the ones still queued stand on their slots, 0.8 m apart
  for (std::size_t k = 0; k < before.size(); ++k)
    CHECK(length(c.people()[before[k]].body.pos - c.queue_slot(0, k)) < 0.35);
  for (int t = 0; t < 800 && !c.queue_members(0).empty(); ++t) {
    std::size_t front = c.queue_members(0).front();
    c.step(0.05, {});
    if (c.queue_members(0).empty() || c.queue_members(0).front() != front) served_order.push_back(front);
  }
  CHECK(c.queue_members(0).empty());
  // served in the order they queued (index order: they joined together, in index order)
  std::vector<std::size_t> sorted = served_order;
  std::sort(sorted.begin(), sorted.end());
  CHECK(served_order == sorted);
}

TEST_CASE("nobody walks through a wall at ten times the normal density") {
  // 2.5 people per square metre in a 10 m x 4 m corridor, all pushing to the far end.
  Scenario s;
  s.world.walls = {{{0, 0}, {10, 0}}, {{0, 4}, {10, 4}}, {{0, 0}, {0, 4}}, {{10, 0}, {10, 4}}};
  s.world.finish();
  for (int k = 0; k < 100; ++k)
    s.pedestrians.push_back(walker({0.4 + 0.37 * (k % 25), 0.4 + 1.05 * (k / 25)}, {{9.5, 2}, {0.5, 2}}));
  Crowd c(s);
  double worst = 1e9;
  for (int t = 0; t < 600; ++t) {
    c.step(0.05, {});
    for (const Pedestrian& p : c.people()) {
      worst = std::min(worst, s.world.field.clearance(p.body.pos));
      REQUIRE(p.body.pos.x > 0);
      REQUIRE(p.body.pos.x < 10);
      REQUIRE(p.body.pos.y > 0);
      REQUIRE(p.body.pos.y < 4);
    }
  }
  CHECK(worst > 0.05);
}

TEST_CASE("the whole trajectory of a short scenario hashes the same for the same seed") {
  auto trajectory = [](std::uint64_t seed) {
    std::vector<std::string> errors;
    std::optional<Scenario> s = load_scenario(std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-4.yaml", errors);
    REQUIRE(s.has_value());
    s->seed = seed;
    Crowd c(*s);
    Body robot{s->robot.start, {}, s->robot.limits.radius};
    std::uint64_t h = 0;
    for (int i = 0; i < 400; ++i) {  // 20 s
      c.step(s->time_step, {robot});
      h = h * 0x100000001b3ull ^ c.hash();  // every step's state, in order
    }
    return h;
  };
  CHECK(trajectory(1) == trajectory(1));
  CHECK(trajectory(1) != trajectory(2));
}

TEST_CASE("a reactive followed person waits while the robot is too far behind") {
  Scenario s;
  s.person.path = {{0, 0}, {20, 0}};
  s.person.speed = 0.5;
  s.person.wait_for_robot = 3;
  Crowd c(s);
  Body robot{{0, -1}, {}, 0.3};  // stays where it is
  run(c, 20, {robot});
  double x = c.people()[c.followed()].body.pos.x;
  CHECK(x > 1.5);  // walked on until 3 m away ...
  CHECK(x < 3.5);  // ... then waited
  s.person.wait_for_robot = 0;  // the thesis's person keeps its pace
  Crowd d(s);
  run(d, 20, {robot});
  CHECK(d.people()[d.followed()].body.pos.x > 8);
}
