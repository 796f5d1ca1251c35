// The velocity smoother alone: its limits, no overshoot, emergency stops,
// and taking the base's speed back after a push.
#include "nav/velocity_smoother.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace norm::nav;

namespace {
struct Profile {
  std::vector<double> v, a, j;
};
// Feeds `cmd(t)` for `steps` periods, the base following exactly (open loop).
template <class F>
Profile feed(VelocitySmoother& s, int steps, F cmd, double v0 = 0) {
  Profile p;
  double prev_v = v0, prev_a = 0, dt = s.config().dt;
  for (int k = 0; k < steps; ++k) {
    double v = s.step(cmd(k), 0, prev_v, 0).v, a = (v - prev_v) / dt;
    p.v.push_back(v);
    p.a.push_back(a);
    p.j.push_back((a - prev_a) / dt);
    prev_v = v, prev_a = a;
  }
  return p;
}
double peak(const std::vector<double>& x) {
  double m = 0;
  for (double y : x) m = std::max(m, std::fabs(y));
  return m;
}
}  // namespace

TEST_CASE("a step from 0 to 1 m/s: an S-curve within the acceleration and jerk limits, no overshoot") {
  SmootherConfig c;  // 0.5 m/s^2, 1 m/s^3
  VelocitySmoother s(c);
  Profile p = feed(s, 100, [](int) { return 1.0; });
  CHECK(peak(p.a) <= c.accel + 1e-9);
  // the jerk limit holds but on the period that ends a curve (it lands on
  // the target: documented as at most 1.25 times the limit)
  int over = 0;
  for (double j : p.j) over += std::fabs(j) > c.jerk + 1e-9;
  CHECK(over <= 1);
  CHECK(peak(p.j) <= 1.25 * c.jerk);
  CHECK(*std::max_element(p.v.begin(), p.v.end()) <= 1.0 + 1e-12);
  CHECK(p.v.back() == doctest::Approx(1.0));
  // an S-curve to 1 m/s takes 1 / accel + accel / jerk (ramps of accel / jerk at each end)
  double reached =
      static_cast<double>(std::find_if(p.v.begin(), p.v.end(), [](double v) { return v > 0.99; }) - p.v.begin()) * c.dt;
  double ideal = 1.0 / c.accel + c.accel / c.jerk;
  MESSAGE("0.99 m/s after " << reached << " s (an ideal S-curve: " << ideal << " s)");
  CHECK(reached < 1.1 * ideal);
  CHECK(reached > 0.85 * ideal);
}

TEST_CASE("slowing down uses the deceleration limit, and a jittering command is smoothed") {
  SmootherConfig c;
  VelocitySmoother s(c);
  feed(s, 100, [](int) { return 1.0; });
  Profile down = feed(s, 100, [](int) { return 0.2; }, 1.0);
  CHECK(peak(down.a) <= c.decel + 1e-9);
  CHECK(peak(down.j) <= 1.25 * c.jerk);
  CHECK(down.v.back() == doctest::Approx(0.2));
  CHECK(*std::min_element(down.v.begin(), down.v.end()) >= 0.2 - 1e-12);
  // +-0.02 m/s of jitter around 0.5 m/s: the output's changes are a fraction of the input's
  Profile jitter = feed(s, 200, [](int k) { return 0.5 + (k % 2 ? 0.02 : -0.02); }, 0.2);
  double in = 0.04, out = 0;
  for (std::size_t k = 100; k < jitter.v.size(); ++k) out = std::max(out, std::fabs(jitter.v[k] - jitter.v[k - 1]));
  MESSAGE("largest change per period under jitter: " << out << " m/s (input " << in << ")");
  CHECK(out < 0.25 * in);
}

TEST_CASE("an emergency stop brakes at once, jerk unlimited; a push is taken from the base") {
  SmootherConfig c;
  VelocitySmoother s(c);
  feed(s, 100, [](int) { return 1.0; });
  double v = 1.0;
  v = s.step(0, 0, v, 0, true).v;
  CHECK(v == doctest::Approx(1.0 - c.emergency_decel * c.dt));
  for (int k = 0; k < 20; ++k) v = s.step(0, 0, v, 0, true).v;
  CHECK(v == 0);
  // the base was stopped by a bumper: the smoother starts from its speed
  VelocitySmoother t(c);
  feed(t, 100, [](int) { return 1.0; });
  double out = t.step(1.0, 0, 0.0, 0).v;
  CHECK(out < 0.1);
  // disabled: the command passes through
  c.enabled = false;
  VelocitySmoother off(c);
  CHECK(off.step(0.7, 0.3, 0, 0).v == 0.7);
}
