// The local controller: Model Predictive Path Integral control, as Nav2's
// MPPI does it. Each cycle: shift the last optimal control sequence,
// sample K noisy copies (Gaussian on v and omega), roll them out through
// the differential-drive model with acceleration limits, score them with
// the critics (nav/critics.h), weight them by softmax of their cost
// (temperature and Nav2's control-cost term gamma), average, smooth
// (Savitzky-Golay over the last applied commands and the new sequence, as
// Nav2 does), and command the first step. People are rolled forward at
// their velocity over the horizon.
//
// The speed limit is reconfigured at run time (set_speed_limit, as Nav2's
// speed-limit topic). Two modes: Immediate (the thesis's: the limit jumps,
// and so does the robot's acceleration) and Smooth (the admissible speed
// moves toward the new limit on an S-curve, under acceleration and jerk
// bounds; the command is clamped to it). A slowdown is met within
// (v_old - v_new) / brake + 2 brake / brake_jerk seconds, plus one cycle
// (2.0 s from 1.0 to 0.4 m/s with the defaults).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nav/critics.h"
#include "sim/robot.h"
#include "sim/robot_limits.h"
#include "sim/world.h"

namespace norm::nav {

struct MppiConfig {
  int samples = 1000;        // K (Nav2 batch_size)
  int steps = 56;            // T (Nav2 time_steps)
  double dt = 0.05;          // s per step, and the control period (Nav2 model_dt)
  double temperature = 0.8;  // lambda of the softmax (Nav2: 0.3, with its own critic weights; see docs/navigation.md)
  double gamma = 0.003;      // control cost weight (Nav2: 0.015)
  double v_std = 0.15;       // m/s, noise on v (Nav2 vx_std: 0.2; see docs/navigation.md)
  double w_std = 0.4;        // rad/s, noise on omega (Nav2 wz_std)
  double noise_correlation = 0.99;  // of each sample's noise from one step to the next (Nav2: 0, white)
  // m/s (norm's own; 0 = off, as Nav2): below this speed limit the
  // controller is as gentle as the limit is low. At a limit L below it,
  // with g = L / gentle_below, the noise on v is v_std g and the
  // acceleration critic's weight accel / g, so a start to a low limit takes
  // about as long as a start to the top speed (docs/navigation.md: 4.9-5.1 s
  // to 90 % of 0.4 m/s, 5.2-6.3 s to 90 % of 0.8). At or above it (the
  // walking pace of the followed person, and every rise to it) nothing
  // changes: a raised limit is tracked as briskly as before.
  double gentle_below = 0.7;
  sim::RobotLimits robot;    // the base's radius, speeds and accelerations, for the rollouts and collisions
  std::uint64_t seed = 1;
  int threads = 1;           // rollouts and critics split over this many threads (same result)
  CriticParams critics;
};

// What the last cycle did, for traces and benchmarks.
struct CycleStats {
  double ess = 0;         // effective sample size of the softmax weights, 1 / sum w^2 (1 .. samples)
  int people_scored = 0;  // people within reach of a trajectory, scored by the social critic
  int critics_active = 0; // critics that ran: goal, motion, and acceleration, path, walls, people, the angles when on (collisions come with walls and people)
  bool path_angle = false, goal_angle = false;  // whether the two conditional critics ran
};

enum class LimitMode : std::uint8_t { Immediate, Smooth };

// The Smooth mode's S-curve is gentler than the velocity smoother's bounds
// (nav/velocity_smoother.h), which every system's commands go through: a
// limit change executed smoothly is what distinguishes it, at the price of
// meeting a lower limit later.
struct SpeedLimitConfig {
  LimitMode mode = LimitMode::Smooth;
  double accel = 0.4;       // m/s^2: how fast the admissible speed may rise
  double jerk = 1.0;        // m/s^3: how fast a rise may start and end
  double brake = 1.0;       // m/s^2: how fast it falls (a slowdown starts at once, from the robot's speed)
  double brake_jerk = 1.5;  // m/s^3: how fast a fall may start and end
};

struct Command {
  double v = 0, w = 0;  // m/s, rad/s
  bool ok = true;       // false: stop (v = w = 0), with the reason
  std::string error;
};

// The point `ahead` metres along `path` from the robot's nearest point on
// it (the goal when the path is shorter or missing).
Vec2 carrot(const std::vector<Vec2>& path, Vec2 robot, Vec2 goal, double ahead);

class Mppi {
 public:
  Mppi(const sim::World& world, MppiConfig cfg = {}, SpeedLimitConfig limit = {});
  ~Mppi();
  Mppi(const Mppi&) = delete;
  Mppi& operator=(const Mppi&) = delete;

  // A limit <= 0 or NaN stops the robot (limit 0) and returns the reason.
  std::string set_speed_limit(double v);
  double speed_limit() const;
  double admissible_speed() const;  // where the smooth limit has got to

  // One control cycle. `path`: the global plan to follow; `goal` its end;
  // `goal_heading` (rad) the way to face there (NaN: any).
  Command compute(const sim::RobotState& state, const std::vector<Vec2>& path, Vec2 goal,
                  const std::vector<sim::Body>& people,
                  double goal_heading = std::numeric_limits<double>::quiet_NaN());

  const MppiConfig& config() const;
  const CycleStats& last_stats() const;
  // Which instruction set the kernel runs with ("avx512f", "avx2" or "sse2"), chosen at run time.
  static const char* kernel_isa();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace norm::nav
