// Each critic alone, as the controller runs it, against costs computed by
// hand on a few trajectories laid out by hand.
#include "nav/critics.h"

#include "sim/random.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace norm;
using namespace norm::nav;

namespace {

// `n` trajectories over `steps` steps, each standing still at its own
// point with its own speed and final heading.
struct Layout {
  int n, steps;
  std::vector<float> x, y, v, c, s;
  Layout(std::vector<Vec2> at, int steps_, std::vector<float> speed = {}, std::vector<float> heading = {})
      : n(static_cast<int>(at.size())), steps(steps_) {
    for (int t = 0; t < steps; ++t)
      for (int k = 0; k < n; ++k) {
        x.push_back(static_cast<float>(at[static_cast<std::size_t>(k)].x));
        y.push_back(static_cast<float>(at[static_cast<std::size_t>(k)].y));
        v.push_back(speed.empty() ? 0.0f : speed[static_cast<std::size_t>(k)]);
      }
    for (int k = 0; k < n; ++k) {
      float h = heading.empty() ? 0.0f : heading[static_cast<std::size_t>(k)];
      c.push_back(std::cos(h));
      s.push_back(std::sin(h));
    }
  }
  Trajectories view() const { return {x.data(), y.data(), v.data(), c.data(), s.data(), n, steps, n, 0.05f, n}; }
  std::vector<float> zeros() const { return std::vector<float>(static_cast<std::size_t>(n), 0.0f); }
};

// The social critic as the controller runs it: the people prepared for the
// layout's horizon (PeopleLooks), then the block scored; robot radius 0.3 m.
void score_people(const Layout& l, const std::vector<PersonTrack>& people, const CriticParams& p,
                  std::vector<float>& cost, std::vector<float>& hit) {
  PeopleLooks looks;
  looks.prepare(people, 0.3, p, l.steps, 0.05f);
  social_critic(l.view(), looks, p, cost.data(), hit.data());
}

}  // namespace

TEST_CASE("goal critic: the weight times the end's distance to the target") {
  CriticParams p;
  p.goal = 4;
  Layout l({{3, 4}, {0, 0}}, 3);
  std::vector<float> cost = l.zeros();
  goal_critic(l.view(), {0, 0}, p, cost.data());
  CHECK(cost[0] == doctest::Approx(20.0));  // 5 m away
  CHECK(cost[1] == 0);
}

TEST_CASE("path critic: the mean distance to the plan's segments, every path_stride steps") {
  CriticParams p;
  p.path = 4, p.path_stride = 4;
  // 8 steps: looks at steps 3 and 7, each standing for 4 of the 8 steps
  Layout l({{1, 1}, {3, 0}, {1, 0}}, 8);
  std::vector<float> cost = l.zeros(), scratch = l.zeros();
  path_critic(l.view(), {{0, 0}, {2, 0}}, p, cost.data(), scratch.data());
  CHECK(cost[0] == doctest::Approx(4.0));  // 1 m off the segment
  CHECK(cost[1] == doctest::Approx(4.0));  // 1 m beyond its end
  CHECK(cost[2] == doctest::Approx(0.0));  // on it
  std::vector<float> single = l.zeros();
  path_critic(l.view(), {{1, 0}}, p, single.data(), scratch.data());  // a plan of one point
  CHECK(single[0] == doctest::Approx(4.0));
  CHECK(single[1] == doctest::Approx(8.0));
}

TEST_CASE("obstacle critic: the depth inside the margin, and a collision below the radius") {
  sim::World w;
  w.walls = {{{-10, 0}, {10, 0}}, {{-10, 30}, {10, 30}}};  // the second is beyond reach
  w.finish();
  CriticParams p;
  p.obstacle = 16, p.obstacle_margin = 0.4, p.wall_stride = 2;
  // 4 steps: looks at steps 1 and 3, each for 2 of the 4, so the mean depth is the depth
  Layout l({{0, 0.5}, {0, 2.0}, {0, 0.2}, {10.4, 0}}, 4);
  NearWalls near;
  near.select(w.walls, {0, 1}, 5.0);
  CHECK(near.ax.size() == 1);
  CHECK_FALSE(near.field);
  // the exact distance to the near walls, and (a map too cluttered for
  // that) the distance field: the same costs
  for (bool field : {false, true}) {
    CAPTURE(field);
    near.field = field;
    std::vector<float> cost = l.zeros(), hit = l.zeros(), scratch = l.zeros();
    obstacle_critic(l.view(), near, w, 0.3, p, cost.data(), hit.data(), scratch.data());
    CHECK(cost[0] == doctest::Approx(16 * 0.2).epsilon(1e-4));  // 0.5 from the wall: 0.2 inside 0.3 + 0.4
    CHECK(cost[1] == 0);                                       // beyond the margin
    CHECK(cost[2] == doctest::Approx(16 * 0.5).epsilon(1e-4));
    CHECK(cost[3] == doctest::Approx(16 * 0.3).epsilon(1e-4));  // 0.4 beyond the wall's end
    CHECK(hit[0] == 0);
    CHECK(hit[1] == 0);
    CHECK(hit[2] == 1);  // 0.2 m from the wall, radius 0.3
    CHECK(hit[3] == 0);
  }
  // a block whose points are all beyond every wall's margin: nothing
  Layout far({{0, 2.0}, {3, 1.5}}, 4);
  near.field = false;
  std::vector<float> cost = far.zeros(), hit = far.zeros(), scratch = far.zeros();
  obstacle_critic(far.view(), near, w, 0.3, p, cost.data(), hit.data(), scratch.data());
  CHECK(cost[0] == 0);
  CHECK(cost[1] == 0);
  std::vector<float> none = l.zeros();
  NearWalls empty;
  obstacle_critic(l.view(), empty, sim::World{}, 0.3, p, none.data(), hit.data(), scratch.data());
  CHECK(none[0] == 0);  // no walls, no cost
}

TEST_CASE("near walls: the walls within reach, and the field when there are too many") {
  std::vector<sim::Segment> walls;
  for (int i = 0; i < 40; ++i) walls.push_back({{static_cast<double>(i), -1}, {static_cast<double>(i), 1}});
  NearWalls near;
  near.select(walls, {0, 0}, 3.5);  // the walls at x = 0, 1, 2, 3
  CHECK(near.ax.size() == 4);
  CHECK_FALSE(near.field);
  near.select(walls, {20, 0}, 100);
  CHECK(near.field);
  near.select(walls, {-50, 0}, 3);
  CHECK(near.ax.empty());
  CHECK_FALSE(near.field);
}

double uni(sim::Random& r, double lo, double hi) { return lo + (hi - lo) * r.uniform(); }

// The exact distance (the critic's usual form) against the distance
// field's bilinear interpolation (its form on a cluttered map), on random
// points near office-like walls. The distance is 1-Lipschitz, so a
// bilinear interpolant of its corner values is off by at most half a
// cell's diagonal (3.5 cm at 5 cm cells); most points are far closer, the
// largest gaps at the kinks (ridges between walls, ends of walls).
TEST_CASE("wall distance: the exact form and the distance field agree on random points") {
  sim::World w;
  w.walls = {{{0, 0}, {20, 0}}, {{0, 3}, {8, 3}}, {{9.5, 3}, {20, 3}}, {{8, 3}, {8, 6}}, {{9.5, 3}, {9.5, 6}},
             {{4, 0.8}, {4.6, 1.2}}};
  w.finish();
  NearWalls near;
  near.select(w.walls, {10, 1.5}, 30);
  REQUIRE(near.ax.size() == w.walls.size());
  sim::Random rng(7);
  const int n = 128;
  double worst = 0;
  int compared = 0;
  for (int round = 0; round < 200; ++round) {
    std::vector<float> X(n), Y(n), exact(n), field(n);
    double cx = uni(rng, 1, 19), cy = uni(rng, 0.2, 5), spread = uni(rng, 0.05, 2);
    for (int k = 0; k < n; ++k)
      X[static_cast<std::size_t>(k)] = static_cast<float>(cx + uni(rng, -spread, spread)),
      Y[static_cast<std::size_t>(k)] = static_cast<float>(cy + uni(rng, -spread, spread));
    if (!wall_distance(near, X.data(), Y.data(), n, 0.7f, exact.data())) continue;
    clearance_at(w.field, X.data(), Y.data(), n, field.data());
    for (int k = 0; k < n; ++k) {
      float e = exact[static_cast<std::size_t>(k)];
      if (e >= 0.7f) continue;  // beyond the margin the critic reads neither
      ++compared;
      worst = std::max(worst, static_cast<double>(std::fabs(e - field[static_cast<std::size_t>(k)])));
    }
  }
  MESSAGE("compared " << compared << " points, largest difference " << worst << " m");
  CHECK(compared > 5000);
  CHECK(worst <= w.field.config().resolution * std::sqrt(0.5));
}

TEST_CASE("social critic: an asymmetric Gaussian around where each person will be") {
  CriticParams p;
  p.social = 8, p.people_stride = 2, p.social_front = 1.2, p.social_front_per_speed = 0.8;
  p.social_rear = 0.5, p.social_side = 0.5, p.contact_margin = 0.05;
  // 2 steps: one look, at step 1, 0.1 s ahead; it stands for both steps
  const double e05 = std::exp(-0.5);
  SUBCASE("standing: sigma 0.5 all round") {
    Layout l({{0, 0}, {0, 0.5}, {-0.5, 0}, {0.5, 0}, {5, 5}}, 2);
    std::vector<float> cost = l.zeros(), hit = l.zeros();
    score_people(l, {{{0, 0}, {0, 0}, 0.25}}, p, cost, hit);
    CHECK(cost[0] == doctest::Approx(8.0));
    CHECK(cost[1] == doctest::Approx(8 * e05).epsilon(1e-5));  // one sigma to the side
    CHECK(cost[2] == doctest::Approx(8 * e05).epsilon(1e-5));  // behind
    CHECK(cost[3] == doctest::Approx(8 * e05).epsilon(1e-5));  // ahead: a standing person's front is short too
    CHECK(cost[4] == 0);                                       // e = 100: cut off
    CHECK(hit[0] == 1);  // on top of them
    CHECK(hit[1] == 1);  // 0.5 m: under 0.3 + 0.25 + 0.05
    CHECK(hit[4] == 0);
  }
  SUBCASE("walking at 1 m/s: 2 m ahead, 0.5 m behind, measured from 0.1 s on") {
    Layout l({{2.1, 0}, {-0.4, 0}, {-1.9, 0}}, 2);
    std::vector<float> cost = l.zeros(), hit = l.zeros();
    score_people(l, {{{0, 0}, {1, 0}, 0.25}}, p, cost, hit);
    CHECK(cost[0] == doctest::Approx(8 * e05).epsilon(1e-5));  // 2 m ahead of (0.1, 0)
    CHECK(cost[1] == doctest::Approx(8 * e05).epsilon(1e-5));  // 0.5 m behind it
    CHECK(cost[2] == doctest::Approx(8 * std::exp(-8.0)).epsilon(1e-4));  // 2 m behind: 4 sigma
    CHECK(hit[0] == 0);
    CHECK(hit[1] == 1);  // 0.5 m from where they will be: under 0.3 + 0.25 + 0.05
    CHECK(hit[2] == 0);
  }
  SUBCASE("the prediction stops at predict_for") {
    p.predict_for = 0.05;  // the look at 0.1 s sees them where they are at 0.05 s
    Layout l({{2.05, 0}}, 2);
    std::vector<float> cost = l.zeros(), hit = l.zeros();
    score_people(l, {{{0, 0}, {1, 0}, 0.25}}, p, cost, hit);
    CHECK(cost[0] == doctest::Approx(8 * e05).epsilon(1e-5));
  }
  SUBCASE("prepared for a longer horizon: the looks beyond the block's are not read") {
    // 40 steps laid out on the person, a block of the first 2 of them
    Layout l({{0, 0}}, 40);
    Trajectories two = l.view();
    two.steps = 2;
    std::vector<float> cost = l.zeros(), hit = l.zeros();
    PeopleLooks looks;
    looks.prepare({{{0, 0}, {0, 0}, 0.25}}, 0.3, p, 40, 0.05f);  // 20 looks; the block has 1
    social_critic(two, looks, p, cost.data(), hit.data());
    CHECK(cost[0] == doctest::Approx(8.0));  // one look, at step 1, for both steps (20 looks would give 160)
  }
  SUBCASE("each person adds") {
    Layout l({{0, 0}}, 2);
    std::vector<float> cost = l.zeros(), hit = l.zeros();
    score_people(l, {{{0, 0}, {0, 0}, 0.25}, {{0, 0.5}, {0, 0}, 0.25}}, p, cost, hit);
    CHECK(cost[0] == doctest::Approx(8 + 8 * e05).epsilon(1e-5));
  }
}

TEST_CASE("collision, motion and the angle critics") {
  CriticParams p;
  p.collision = 1e4, p.forward = 4, p.speed_limit = 40, p.path_angle = 1.6, p.goal_angle = 1.2;
  std::vector<float> hit = {0, 1}, cost = {0, 0};
  collision_critic(2, hit.data(), p, cost.data());
  CHECK(cost[0] == 0);
  CHECK(cost[1] == doctest::Approx(1e4));

  // two steps of 0.05 s: reversing at 0.5 m/s; 0.2 m/s over a limit of 0.4; within it
  Layout l({{0, 0}, {0, 0}, {0, 0}}, 2, {-0.5f, 0.6f, 0.3f});
  std::vector<float> m = l.zeros();
  motion_critic(l.view(), 0.4, p, m.data());
  CHECK(m[0] == doctest::Approx(2 * 4 * 0.5 * 0.05));
  CHECK(m[1] == doctest::Approx(2 * 40 * 0.04 * 0.05));
  CHECK(m[2] == 0);

  // ends at (1, 0): heading +y (pi/2 off the way to (5, 0)), +x (on it), -x (pi off)
  Layout a({{1, 0}, {1, 0}, {1, 0}}, 1, {}, {1.5707963f, 0.0f, 3.14159265f});
  std::vector<float> pa = a.zeros();
  path_angle_critic(a.view(), {5, 0}, p, pa.data());
  CHECK(pa[0] == doctest::Approx(1.6 * 1.5707963).epsilon(1e-5));
  CHECK(pa[1] == doctest::Approx(0).epsilon(1e-3));
  CHECK(pa[2] == doctest::Approx(1.6 * 3.14159265).epsilon(1e-3));
  std::vector<float> ga = a.zeros();
  goal_angle_critic(a.view(), 1.5707963, p, ga.data());  // the goal's heading: +y
  CHECK(ga[0] == doctest::Approx(0).epsilon(1e-3));
  CHECK(ga[1] == doctest::Approx(1.2 * 1.5707963).epsilon(1e-5));
  CHECK(ga[2] == doctest::Approx(1.2 * 1.5707963).epsilon(1e-5));
}

TEST_CASE("acceleration critic: the squared mean acceleration over each stride, times its time") {
  CriticParams p;
  p.accel = 36, p.accel_stride = 4;
  // 12 steps of 0.05 s (three strides of 0.2 s), from 0.4 m/s now: sample 0
  // keeps 0.4; sample 1 speeds up by 0.1 m/s each stride (0.5 m/s^2);
  // sample 2 jumps to 0.6 at once and then holds; sample 3 wiggles within a
  // stride (its speed at each stride's end is 0.4): unseen
  const int T = 12;
  std::vector<float> v(4 * T);
  for (int t = 0; t < T; ++t) {
    v[static_cast<std::size_t>(t * 4 + 0)] = 0.4f;
    v[static_cast<std::size_t>(t * 4 + 1)] = 0.4f + 0.1f * static_cast<float>(t / 4 + 1) * ((t % 4 == 3) ? 1.0f : 0.5f);
    v[static_cast<std::size_t>(t * 4 + 2)] = 0.6f;
    v[static_cast<std::size_t>(t * 4 + 3)] = t % 4 == 3 ? 0.4f : 0.7f;
  }
  std::vector<float> xy(4 * T, 0.0f), c(4, 1.0f), s(4, 0.0f), cost(4, 0.0f);
  Trajectories r{xy.data(), xy.data(), v.data(), c.data(), s.data(), 4, T, 4, 0.05f, 4, 0.4f};
  acceleration_critic(r, p, cost.data());
  CHECK(cost[0] == 0);
  // each stride: a = 0.1 / 0.2 = 0.5 m/s^2, costing 36 * 0.25 * 0.2 = 1.8, three times
  CHECK(cost[1] == doctest::Approx(3 * 1.8).epsilon(1e-4));
  // one stride at 0.2 / 0.2 = 1 m/s^2: 36 * 1 * 0.2
  CHECK(cost[2] == doctest::Approx(7.2).epsilon(1e-4));
  CHECK(cost[3] == 0);
  // a horizon shorter than one stride: nothing to measure
  std::vector<float> none(4, 0.0f);
  Trajectories shortr = r;
  shortr.steps = 3;
  acceleration_critic(shortr, p, none.data());
  CHECK(none[1] == 0);
  // off
  p.accel = 0;
  std::vector<float> off(4, 0.0f);
  acceleration_critic(r, p, off.data());
  CHECK(off[2] == 0);
}

TEST_CASE("the critics' exponential against libm's over its range") {
  double worst = 0;
  for (int i = 0; i <= 80000; ++i) {
    float e = static_cast<float>(i) * 0.001f;
    double want = std::exp(-static_cast<double>(e));
    worst = std::max(worst, std::fabs(static_cast<double>(detail::exp_neg(e)) - want) / want);
  }
  MESSAGE("largest relative error " << worst);
  CHECK(worst < 1e-5);
  CHECK(detail::exp_neg(0) == 1.0f);
  CHECK(detail::exp_neg(1e6f) == detail::exp_neg(80.0f));  // capped, never subnormal
  CHECK(std::isnormal(detail::exp_neg(1e6f)));
}

TEST_CASE("the critics' arc cosine against libm's over [-1, 1]") {
  double worst = 0;
  for (int i = -100000; i <= 100000; ++i) {
    float x = static_cast<float>(i) * 1e-5f;
    worst = std::max(worst, std::fabs(static_cast<double>(detail::acos_f(x)) - std::acos(static_cast<double>(x))));
  }
  MESSAGE("largest absolute error " << worst << " rad");
  CHECK(worst < 2e-6);
  CHECK(detail::acos_f(1.0f) == 0.0f);
  CHECK(detail::acos_f(2.0f) == 0.0f);  // clamped
}
