// The velocity smoother between the controller and the base, as Nav2's
// standard stack has one (nav2_velocity_smoother): it limits the commanded
// speed's acceleration and deceleration and, beyond Nav2's, its jerk, so
// the base is driven along S-curves whatever the controller's command does
// from one cycle to the next. Open loop, as Nav2's default: it integrates
// its own output, and takes the base's measured speed back only when the
// two part by more than `resync` (a bumper stop, a push).
//
// An emergency stop (a command that is not ok, or a stop asked for by a
// speed limit of 0) bypasses the jerk limit: it brakes at `emergency_decel`.
#pragma once

namespace norm::nav {

struct SmootherConfig {
  bool enabled = true;
  double accel = 0.5;            // m/s^2: largest speed-up of the forward speed
  double decel = 1.5;            // m/s^2: largest slow-down
  double jerk = 3.0;             // m/s^3: largest change of acceleration (0: none; at most 1.25x on the period that ends a curve)
  double omega_accel = 2.0;      // rad/s^2
  double omega_jerk = 12.0;      // rad/s^3 (0: none)
  double emergency_decel = 2.0;  // m/s^2: a stop brakes this hard, jerk unlimited
  double resync = 0.15;          // m/s: farther from the base's speed than this, start from the base's
  double dt = 0.05;              // s: the control period
};

class VelocitySmoother {
 public:
  explicit VelocitySmoother(SmootherConfig cfg = {}) : cfg_(cfg) {}

  struct Out {
    double v = 0, w = 0;  // m/s, rad/s: what to send the base
  };
  // One control period: the controller's command, the base's measured
  // speeds, and whether this is an emergency stop.
  Out step(double v_cmd, double w_cmd, double v_measured, double w_measured, bool emergency = false);

  const SmootherConfig& config() const { return cfg_; }
  double acceleration() const { return a_; }  // m/s^2, of the last output

 private:
  struct Axis {
    double value = 0, rate = 0;
  };
  // Moves `axis` toward `target` with |rate| <= amax_up/amax_down and
  // |change of rate| <= jerk * dt, easing off so as not to overshoot.
  static void track(Axis& axis, double target, double up, double down, double jerk, double dt);

  SmootherConfig cfg_;
  Axis v_, w_;
  double a_ = 0;
};

}  // namespace norm::nav
