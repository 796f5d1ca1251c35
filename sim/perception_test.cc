#include "sim/perception.h"

#include <doctest/doctest.h>

using namespace norm::sim;

namespace {
Scenario room() {
  Scenario s;
  s.world.walls = {{{0, 0}, {20, 0}}, {{0, 10}, {20, 10}}, {{10, 0}, {10, 4}}};  // a half wall at x = 10
  s.world.regions.push_back({"corridor", Topology::Corridor, {{0, 0}, {5, 0}, {5, 10}, {0, 10}}});
  s.world.finish();
  s.person.path = {{3, 5}, {8, 5}};
  s.person.speed = 0.3;
  return s;
}
void add_standing(Scenario& s, Vec2 at) {
  PedestrianSpec p;
  p.start = at;
  p.standing = true;
  s.pedestrians.push_back(p);
}
}  // namespace

TEST_CASE("topology, density and the followed person, as the thesis defines them") {
  Scenario s = room();
  for (double x : {2.0, 3.0, 4.0}) add_standing(s, {x, 2});  // three people within 5 m: crowded (more than 2)
  Crowd crowd(s);
  Perception per;
  Body robot{{1, 5}, {}, 0.3};
  Percept p = per.perceive(s.world, robot, crowd);
  CHECK(p.topology == Topology::Corridor);
  CHECK(p.people_near == 4);  // the three and the followed person
  CHECK(p.crowded);
  REQUIRE(p.agents.size() == 4);
  const PerceivedAgent& target = p.agents.back();
  CHECK(target.target);
  CHECK(target.id == 4);
  CHECK(target.distance == doctest::Approx(2));
  CHECK(target.interaction == Interaction::Following);
  CHECK(p.agents[0].interaction == Interaction::Arrived);  // standing
  robot.pos = {15, 5};
  CHECK(per.perceive(s.world, robot, crowd).topology == Topology::Open);
}

TEST_CASE("a person behind a wall is not seen; the followed one is then lost") {
  Scenario s = room();
  s.person.path = {{12, 2}, {12, 3}};  // behind the half wall from the robot
  PedestrianSpec other;
  other.start = {14, 1};
  other.standing = true;
  s.pedestrians.push_back(other);
  Crowd crowd(s);
  Perception per;
  Body robot{{8, 2}, {}, 0.3};
  Percept p = per.perceive(s.world, robot, crowd);
  REQUIRE(p.agents.size() == 1);
  CHECK(p.agents[0].target);
  CHECK(p.agents[0].interaction == Interaction::Lost);
}

TEST_CASE("noisy perception is seeded: the same seed, the same errors") {
  Scenario s = room();
  Crowd crowd(s);
  PerceptionConfig cfg;
  cfg.distance_noise = 0.2;
  cfg.seed = 9;
  Perception a(cfg), b(cfg);
  Body robot{{1, 5}, {}, 0.3};
  double sum = 0;
  for (int i = 0; i < 2000; ++i) {
    double da = a.perceive(s.world, robot, crowd).agents[0].distance;
    CHECK(da == b.perceive(s.world, robot, crowd).agents[0].distance);
    sum += da - 2;
  }
  CHECK(std::fabs(sum / 2000) < 0.02);  // unbiased
}

TEST_CASE("the followed person queues, then goes on, then arrives") {
  Scenario s = room();
  s.queues.push_back({"desk", {6, 5}, 3.14159265358979, 0.8, 3.0});
  s.person.path = {{3, 5}, {5, 5}, {8, 5}};
  s.person.speed = 0.6;
  s.person.queue = "desk";
  s.person.queue_after = 1;  // on reaching (5, 5)
  Crowd crowd(s);
  Perception per;
  Body robot{{1, 5}, {}, 0.3};
  std::vector<Interaction> seen;
  for (int i = 0; i < 600; ++i) {
    crowd.step(0.05, {robot});
    Interaction it = per.perceive(s.world, robot, crowd).agents.back().interaction;
    if (seen.empty() || seen.back() != it) seen.push_back(it);
  }
  CHECK(seen == std::vector<Interaction>{Interaction::Following, Interaction::InQueue, Interaction::Following,
                                         Interaction::Arrived});
}

TEST_CASE("crowded counts the people seen: not those behind a wall, nor the missed") {
  Scenario s = room();
  s.person.path = {{8, 6}, {8, 7}};
  for (double y : {1.0, 2.0, 3.0}) add_standing(s, {11, y});  // three people 3-4 m away, behind the half wall at x = 10
  Crowd crowd(s);
  Perception per;
  Body robot{{8, 2}, {}, 0.3};
  Percept p = per.perceive(s.world, robot, crowd);
  CHECK(p.people_near == 4);  // the three and the followed person, within 5 m
  CHECK(p.seen_near == 1);    // only the followed person is in sight
  CHECK_FALSE(p.crowded);
  robot.pos = {11, 5};  // past the wall's end: all four in sight
  p = per.perceive(s.world, robot, crowd);
  CHECK(p.seen_near == 4);
  CHECK(p.crowded);
  // where a seen person is: at the perceived distance along the true bearing
  PerceptionConfig noisy;
  noisy.distance_noise = 0.3;
  Perception pn(noisy);
  for (const PerceivedAgent& a : pn.perceive(s.world, robot, crowd).agents) {
    const Body& b = crowd.people()[static_cast<std::size_t>(a.id - 1)].body;
    CHECK(length(a.pos - robot.pos) == doctest::Approx(a.distance));
    CHECK(cross(a.pos - robot.pos, b.pos - robot.pos) == doctest::Approx(0).epsilon(1e-9));
  }
  PerceptionConfig blind;
  blind.miss_rate = 1;  // every person missed: nobody counts
  Perception pb(blind);
  CHECK(pb.perceive(s.world, robot, crowd).seen_near == 0);
}
