// The controller in closed loop with the robot base: around a corner,
// past a standing person, and under speed-limit changes in both modes.
#include "nav/mppi.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/planner.h"

using namespace norm;
using namespace norm::nav;

namespace {
struct Run {
  double min_clearance = 1e9, min_person = 1e9, peak_jerk = 0, final_goal = 1e9;
  std::uint32_t collisions = 0;
  std::vector<double> speeds;
};

// Drives from `start` to `goal` for `seconds`; `limits` (time, limit) change the speed limit.
Run drive(const sim::World& w, sim::RobotState start, Vec2 goal, double seconds, std::vector<sim::Body> people = {},
          LimitMode mode = LimitMode::Smooth, std::vector<std::pair<double, double>> limits = {}, double jerk_from = 0,
          MppiConfig cfg = {}) {
  GlobalPlanner planner(w);
  cfg.samples = 400;  // enough for the tests, quick
  SpeedLimitConfig lc;
  lc.mode = mode;
  Mppi mppi(w, cfg, lc);
  sim::RobotPlant robot(start);
  Run r;
  double prev_a = 0, prev_v = start.v;
  for (double t = 0; t < seconds; t += cfg.dt) {
    for (auto& [at, lim] : limits)
      if (std::fabs(t - at) < cfg.dt / 2) mppi.set_speed_limit(lim);
    Plan plan = planner.plan(robot.state().pos, goal, people);
    Command c = mppi.compute(robot.state(), plan.path, goal, people);
    REQUIRE(c.ok);
    robot.step(c.v, c.w, cfg.dt, w, people);
    double v = robot.state().v, a = (v - prev_v) / cfg.dt, j = (a - prev_a) / cfg.dt;
    if (t >= jerk_from) r.peak_jerk = std::max(r.peak_jerk, std::fabs(j));
    prev_v = v, prev_a = a;
    r.speeds.push_back(v);
    if (!w.walls.empty()) r.min_clearance = std::min(r.min_clearance, w.field.clearance(robot.state().pos));
    for (const sim::Body& p : people) r.min_person = std::min(r.min_person, sim::length(p.pos - robot.state().pos));
  }
  r.final_goal = sim::length(robot.state().pos - goal);
  r.collisions = robot.wall_collisions() + robot.people_collisions();
  return r;
}

sim::World l_corridor() {
  sim::World w;
  w.walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 12}}, {{0, 2.5}, {7.5, 2.5}}, {{7.5, 2.5}, {7.5, 12}}, {{0, 0}, {0, 2.5}}};
  w.finish();
  return w;
}
}  // namespace

TEST_CASE("the robot reaches a goal around an L-shaped corner without touching a wall") {
  Run r = drive(l_corridor(), {{1, 1.25}, 0, 0, 0}, {8.75, 10}, 30);
  CHECK(r.final_goal < 0.5);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance > 0.27);
}

TEST_CASE("the robot passes a standing person outside their personal space") {
  sim::World w;
  w.walls = {{{0, 0}, {14, 0}}, {{0, 4}, {14, 4}}};
  w.finish();
  std::vector<sim::Body> person = {{{7, 2}, {0, 0}, 0.25}};
  Run r = drive(w, {{1, 2}, 0, 0, 0}, {13, 2}, 25, person);
  CHECK(r.final_goal < 0.5);
  CHECK(r.collisions == 0);
  CHECK(r.min_person > 0.8);  // around them, not brushing past
}

TEST_CASE("a lower speed limit is met within the documented time; a higher one is never overshot") {
  sim::World open;  // no walls
  // near full speed by t = 5 s; the limit drops to 0.4 at 5 s, rises to 0.7 at 8 s
  Run r =
      drive(open, {{0, 0}, 0, 0, 0}, {60, 0}, 12, {}, LimitMode::Smooth, {{5.0, 0.4}, {8.0, 0.7}});
  // documented: (1.0 - 0.4) / brake + 2 brake / brake_jerk, plus a cycle (1.98 s)
  SpeedLimitConfig lc;
  double within = (1.0 - 0.4) / lc.brake + 2 * lc.brake / lc.brake_jerk + 0.05;
  CHECK(within == doctest::Approx(1.9833).epsilon(1e-3));
  std::size_t drop = 100, rise = 160,
              met = static_cast<std::size_t>(std::ceil((5.0 + within) / 0.05 - 1e-9));
  MESSAGE("speed before the drop " << r.speeds[drop - 1] << " m/s, at the end " << r.speeds.back()
                                   << " m/s");
  CHECK(r.speeds[drop - 1] > 0.7);
  for (std::size_t i = met; i < rise; ++i) CHECK(r.speeds[i] <= 0.4 + 0.02);
  for (std::size_t i = rise; i < r.speeds.size(); ++i) CHECK(r.speeds[i] <= 0.7 + 0.02);
  // and it tracks the higher limit: at least 0.65 m/s within 1.5 s, and from then on
  std::size_t tracked = rise + 30;
  MESSAGE("1.5 s after the rise: " << r.speeds[tracked] << " m/s");
  for (std::size_t i = tracked; i < r.speeds.size(); ++i) CHECK(r.speeds[i] >= 0.65);
}

// The acceleration energy of a start from rest, (m/s^2)^2 s.
double start_energy(const Run& r) {
  double e = 0;
  for (std::size_t i = 1; i < r.speeds.size(); ++i) e += std::pow((r.speeds[i] - r.speeds[i - 1]) / 0.05, 2) * 0.05;
  return e;
}

TEST_CASE("below gentle_below a start is as gentle as the limit is low; at or above it nothing changes") {
  sim::World open;
  MppiConfig gentle, plain;
  plain.gentle_below = 0;
  REQUIRE(gentle.gentle_below == doctest::Approx(0.7));
  auto start = [&](double limit, const MppiConfig& cfg) {
    return drive(open, {{0, 0}, 0, 0, 0}, {60, 0}, 10, {}, LimitMode::Smooth, {{0.0, limit}}, 0, cfg);
  };
  Run fast = start(1.0, gentle), slow = start(0.4, gentle), slow_plain = start(0.4, plain);
  // At the top speed the two configurations command the same, bit for bit.
  CHECK(fast.speeds == start(1.0, plain).speeds);
  double ef = start_energy(fast), es = start_energy(slow), ep = start_energy(slow_plain);
  MESSAGE("start energy: 1.0 m/s " << ef << ", 0.4 m/s " << es << " (without gentle_below " << ep << ")");
  // Both reach their limit; the slow start spends what (0.4 / 1.0)^2 of
  // the fast one would, give or take, where without the scaling it
  // spends about 0.4 of it (the same acceleration, for less time).
  CHECK(slow.speeds.back() > 0.38);
  CHECK(slow_plain.speeds.back() > 0.38);
  CHECK(es < 0.3 * ef);
  CHECK(ep > 0.3 * ef);
  for (double v : slow.speeds) CHECK(v <= 0.4 + 0.02);
}

TEST_CASE("the smooth reconfiguration removes the jerk spike of the immediate one") {
  sim::World open;
  std::vector<std::pair<double, double>> changes = {{3.0, 0.4}, {5.0, 1.0}};
  // peak jerk from 2.5 s on: around the two changes, after the start-up
  Run jumpy = drive(open, {{0, 0}, 0, 0, 0}, {80, 0}, 8, {}, LimitMode::Immediate, changes, 2.5);
  Run smooth = drive(open, {{0, 0}, 0, 0, 0}, {80, 0}, 8, {}, LimitMode::Smooth, changes, 2.5);
  MESSAGE("peak jerk: immediate " << jumpy.peak_jerk << " m/s^3, smooth " << smooth.peak_jerk << " m/s^3");
  // The limit changes themselves are jerk-bounded (4 m/s^3); what remains
  // is the sampling's own jitter.
  CHECK(smooth.peak_jerk < 0.4 * jumpy.peak_jerk);
}

TEST_CASE("bad input stops the robot, never a NaN command") {
  sim::World open;
  Mppi m(open);
  double nan = std::numeric_limits<double>::quiet_NaN();
  Command c = m.compute({{nan, 0}, 0, 0, 0}, {}, {5, 0}, {});
  CHECK_FALSE(c.ok);
  CHECK(c.v == 0);
  CHECK(c.error == "the robot's state is not a number: stopping");
  c = m.compute({{0, 0}, 0, 0, 0}, {}, {nan, 0}, {});
  CHECK(c.error == "the goal is not a number: stopping");
  CHECK(m.set_speed_limit(nan) == "the speed limit is not a number: stopping");
  CHECK(m.set_speed_limit(-1) == "the speed limit is not positive: stopping");
  sim::RobotPlant base({{0, 0}, 0, 0.5, 0});
  for (int i = 0; i < 80; ++i) {
    c = m.compute(base.state(), {}, {5, 0}, {});
    base.step(c.v, c.w, 0.05, open, {});
  }
  CHECK(c.ok);
  CHECK(std::fabs(base.state().v) < 0.02);  // limit 0: it has stopped, smoothly
}

TEST_CASE("two threads give the same commands as one") {
  sim::World w;
  w.walls = {{{0, 0}, {14, 0}}, {{0, 4}, {14, 4}}};
  w.finish();
  std::vector<sim::Body> people = {{{7, 2}, {0.5, 0}, 0.25}};
  MppiConfig one, two;
  one.samples = two.samples = 300;
  two.threads = 2;
  Mppi a(w, one), b(w, two);
  sim::RobotState s{{1, 2}, 0, 0.3, 0};
  std::vector<Vec2> path = {{1, 2}, {13, 2}};
  for (int i = 0; i < 20; ++i) {
    Command ca = a.compute(s, path, {13, 2}, people), cb = b.compute(s, path, {13, 2}, people);
    CHECK(ca.v == cb.v);
    CHECK(ca.w == cb.w);
  }
}

TEST_CASE("with a goal heading the robot arrives facing it (the goal-angle critic)") {
  sim::World open;
  GlobalPlanner planner(open);
  MppiConfig cfg;
  cfg.samples = 400;
  auto arrive = [&](double goal_heading) {
    Mppi mppi(open, cfg);
    sim::RobotPlant robot({{0, 0}, 0, 0, 0});
    Vec2 goal{4, 0};
    for (int k = 0; k < 400; ++k) {  // 20 s
      Plan plan = planner.plan(robot.state().pos, goal);
      Command c = mppi.compute(robot.state(), plan.path, goal, {}, goal_heading);
      robot.step(c.v, c.w, cfg.dt, open, {});
    }
    return robot.state();
  };
  // Arriving along +x, asked to face +y there: it turns within 0.35 rad of it.
  sim::RobotState s = arrive(1.5707963);
  MESSAGE("at (" << s.pos.x << ", " << s.pos.y << ") heading " << s.heading);
  CHECK(sim::length(s.pos - Vec2{4, 0}) < 0.5);
  CHECK(std::fabs(std::remainder(s.heading - 1.5707963, 2 * 3.14159265358979)) < 0.35);
  // Without a goal heading it is not turned that way.
  sim::RobotState free = arrive(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::fabs(std::remainder(free.heading - 1.5707963, 2 * 3.14159265358979)) > 0.7);
}
