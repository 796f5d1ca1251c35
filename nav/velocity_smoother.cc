#include "nav/velocity_smoother.h"

#include <algorithm>
#include <cmath>

namespace norm::nav {

void VelocitySmoother::track(Axis& axis, double target, double up, double down, double jerk, double dt) {
  double diff = target - axis.value;
  // Speeding up (away from zero) is bounded by `up`, slowing by `down`.
  bool away = std::fabs(target) > std::fabs(axis.value) && (target >= 0) == (axis.value >= 0);
  double amax = away ? up : down;
  if (jerk <= 0) {
    double step = std::clamp(diff, -amax * dt, amax * dt);
    axis.rate = step / dt;
    axis.value += step;
    return;
  }
  // The rate that still stops in time: ramped down by jerk * dt a period,
  // a rate r covers dt (r + (r - j) + (r - 2j) + ...) = r^2 / (2 jerk) +
  // r dt / 2 more (j = jerk dt), so aim for the r that makes this |diff|
  // (the jerk-limited tracking law, in discrete time), capped at amax.
  double j = jerk * dt;
  double reach = j * (std::sqrt(0.25 + 2 * std::fabs(diff) / (j * dt)) - 0.5);
  double want = std::copysign(std::min(amax, reach), diff);
  double r = axis.rate + std::clamp(want - axis.rate, -j, j);
  double next = axis.value + r * dt;
  // Never past the target: land on it (the last step's jerk is then below
  // what the law gives; it is the step that ends the curve).
  if ((diff >= 0 && next > target) || (diff <= 0 && next < target)) {
    next = target;
    r = (next - axis.value) / dt;
  }
  axis.rate = r;
  axis.value = next;
}

VelocitySmoother::Out VelocitySmoother::step(double v_cmd, double w_cmd, double v_measured, double w_measured,
                                             bool emergency) {
  const double dt = cfg_.dt;
  if (!cfg_.enabled) {
    a_ = (v_cmd - v_.value) / dt;
    v_.value = v_cmd, w_.value = w_cmd;
    return {v_cmd, w_cmd};
  }
  if (std::fabs(v_.value - v_measured) > cfg_.resync) v_ = {v_measured, 0};
  if (std::fabs(w_.value - w_measured) > cfg_.resync * 4) w_ = {w_measured, 0};
  double before = v_.value;
  if (emergency) {
    double step = std::clamp(v_cmd - v_.value, -cfg_.emergency_decel * dt, cfg_.emergency_decel * dt);
    v_.value += step;
    v_.rate = step / dt;
    w_.value = w_cmd;
    w_.rate = 0;
  } else {
    track(v_, v_cmd, cfg_.accel, cfg_.decel, cfg_.jerk, dt);
    track(w_, w_cmd, cfg_.omega_accel, cfg_.omega_accel, cfg_.omega_jerk, dt);
  }
  a_ = (v_.value - before) / dt;
  return {v_.value, w_.value};
}

}  // namespace norm::nav
