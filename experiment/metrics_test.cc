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
  Metrics m = compute_metrics(tr, 0.4, true, 0);
  CHECK(m.distance == doctest::Approx(4.0));
  CHECK(m.norm_share == doctest::Approx(60.0));
  CHECK(m.violation_share == doctest::Approx(100.0 * 2 / 3));
  CHECK(m.violation == doctest::Approx((0.2 + 0.1) / 2));
  CHECK(m.violation_peak == doctest::Approx(0.2));
  // accelerations 5, 1, -1, -0.9 m/s^2: mean square (25 + 1 + 1 + 0.81) / 4
  CHECK(m.accel_energy == doctest::Approx(27.81 / 4));
  CHECK(m.accel_integral == doctest::Approx(27.81 * 0.1));
  // jerks -40, -20, 1 m/s^3: mean square (1600 + 400 + 1) / 3
  CHECK(m.jerk_energy == doctest::Approx(2001.0 / 3));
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
