// The metrics on hand-made traces, where every figure can be worked out.
#include "experiment/metrics.h"

#include <doctest/doctest.h>

using namespace norm::exp;

namespace {
Sample at(double t, double x, double v, double norm_limit, double target, double nearest = 1e9) {
  Sample s;
  s.t = t, s.x = x, s.v = v, s.norm_limit = norm_limit, s.target_distance = target,
  s.nearest = nearest;
  return s;
}
}  // namespace

TEST_CASE("metrics: distance, violation, its share, and the energies of a made-up run") {
  Trace tr;
  // 0.1 s apart. The norm applies (0.4 m/s) in the last three samples; the
  // robot exceeds it by 0.2 and 0.1 in two of them (0.41 is inside the 0.02 tolerance).
  tr.samples = {at(0.0, 0.0, 0.0, 1.0, 2.0), at(0.1, 0.05, 0.5, 1.0, 3.0, 2.0),
                at(0.2, 0.1, 0.6, 0.4, 4.0, 0.4), at(0.3, 0.15, 0.5, 0.4, 5.0, 1.0),
                at(0.4, 0.2, 0.41, 0.4, 6.0, 3.0)};
  MetricParams centres;  // zones centre to centre here (the bodies' edges: the next case)
  centres.robot_radius = centres.person_radius = 0;
  Metrics m = compute_metrics(tr, 0.4, true, 0, centres);
  CHECK(m.distance == doctest::Approx(4.0));
  CHECK(m.norm_share == doctest::Approx(60.0));
  CHECK(m.violation_share == doctest::Approx(100.0 * 2 / 3));
  CHECK(m.violation == doctest::Approx((0.2 + 0.1) / 2));
  CHECK(m.violation_peak == doctest::Approx(0.2));
  // accelerations 5, 1, -1, -0.9 m/s^2: energy (the thesis's squared sum
  // over the run, times dt) (25 + 1 + 1 + 0.81) * 0.1; mean square / 4
  CHECK(m.accel_energy == doctest::Approx(27.81 * 0.1));
  CHECK(m.accel_mean_square == doctest::Approx(27.81 / 4));
  // jerks -40, -20, 1 m/s^3: energy (1600 + 400 + 1) * 0.1, mean square / 3
  CHECK(m.jerk_energy == doctest::Approx(2001.0 * 0.1));
  CHECK(m.jerk_mean_square == doctest::Approx(2001.0 / 3));
  CHECK(m.peak_jerk == doctest::Approx(40.0));
  CHECK(m.path_length == doctest::Approx(0.2));
  CHECK(m.min_distance == doctest::Approx(0.4));
  CHECK(m.intimate == doctest::Approx(20.0));  // 0.4 < 0.45 in one sample of five
  CHECK(m.personal == doctest::Approx(40.0));  // and 1.0 < 1.2
  CHECK(m.social == doctest::Approx(80.0));    // 2.0 and 3.0 < 3.6 too
  CHECK(m.not_moving == doctest::Approx(20.0));
  CHECK(m.success == 1);
  CHECK(compute_metrics(tr, 0.4, true, 1).success == 0);   // a collision
  CHECK(compute_metrics(tr, 0.4, false, 0).success == 0);  // did not settle
}

TEST_CASE("metrics: a norm that never applies gives no violation, not a division by zero") {
  Trace tr;
  tr.samples = {at(0, 0, 0.9, 1.0, 2), at(0.1, 0.09, 0.9, 1.0, 2)};
  Metrics m = compute_metrics(tr, 0.1, true, 0);
  CHECK(m.violation_share == 0);
  CHECK(m.violation == 0);
  CHECK(m.min_distance == 0);  // nobody else: reported as 0
  CHECK(compute_metrics(Trace{}, 0, false, 0).distance == 0);
}

TEST_CASE("metrics: intrusion zones are measured between the bodies' edges") {
  Trace tr;
  // centre distances 0.9, 1.8 and 4.0 m: edges 0.35, 1.25 and 3.45 m apart
  tr.samples = {at(0, 0, 0, 1, 2, 0.9), at(0.1, 0, 0, 1, 2, 1.8), at(0.2, 0, 0, 1, 2, 4.0), at(0.3, 0, 0, 1, 2)};
  MetricParams p;
  p.robot_radius = 0.3, p.person_radius = 0.25;
  Metrics m = compute_metrics(tr, 0.3, true, 0, p);
  CHECK(m.intimate == doctest::Approx(25.0));  // 0.35 < 0.45, though no contact (0.9 > 0.55)
  CHECK(m.personal == doctest::Approx(25.0));  // 1.25 is not < 1.2
  CHECK(m.social == doctest::Approx(75.0));
  CHECK(m.min_distance == doctest::Approx(0.9));  // centre to centre, as recorded
  p.robot_radius = p.person_radius = 0;
  CHECK(compute_metrics(tr, 0.3, true, 0, p).intimate == 0);  // centre to centre: 0.9 is no intrusion
}

TEST_CASE("metrics: impasse shares, limit switches and the jerk around them") {
  Trace tr;
  // 0.1 s apart, 21 samples (0 to 2 s). The limit changes at t = 0.5
  // (1 -> 0.4) and back at t = 1.5: windows [0.25, 1.5] and [1.25, 2.5].
  for (int k = 0; k <= 20; ++k) {
    Sample s = at(0.1 * k, 0, 0.5, 1, 2);
    s.limit = k >= 5 && k < 15 ? 0.4 : 1.0;
    s.outcome = k < 4 ? 2 : k < 6 ? 3 : k == 6 ? 5 : 0;  // 4 tie, 2 conflict, 1 none
    tr.samples.push_back(s);
  }
  Metrics m = compute_metrics(tr, 2.0, true, 0);
  CHECK(m.tie_share == doctest::Approx(100.0 * 4 / 21));
  CHECK(m.conflict_share == doctest::Approx(100.0 * 2 / 21));
  CHECK(m.none_share == doctest::Approx(100.0 / 21));
  CHECK(m.constraint_share == 0);
  CHECK(m.switches == doctest::Approx(2 / (21 * 0.1 / 60)));  // 2 in 2.1 s
  CHECK(m.window_jerk == 0);  // constant speed: no jerk anywhere
  // A speed step of 0.1 m/s at t = 0.3: an acceleration of 1 m/s^2 for one
  // step, jerks +10 and -10 m/s^3 at t = 0.3 and 0.4, both in the first window.
  for (int k = 3; k <= 20; ++k) tr.samples[static_cast<std::size_t>(k)].v = 0.6;
  m = compute_metrics(tr, 2.0, true, 0);
  // the windows [0.25, 1.5] and [1.25, 2.5] cover t = 0.3 ... 2.0: 18 jerk samples
  CHECK(m.window_jerk == doctest::Approx(200.0 / 18));
  CHECK(m.window_jerk_energy == doctest::Approx(200.0 * 0.1));
  // The step two samples earlier, at t = 0.1: its jerk of -10 at t = 0.2 is
  // before the first window (the jerk at 0.1 would need two earlier samples).
  for (int k = 1; k <= 20; ++k) tr.samples[static_cast<std::size_t>(k)].v = 0.6;
  m = compute_metrics(tr, 2.0, true, 0);
  CHECK(m.window_jerk == 0);
  CHECK(m.jerk_energy == doctest::Approx(100.0 * 0.1));
}
