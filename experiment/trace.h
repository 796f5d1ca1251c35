// What a closed-loop run records each control cycle: the robot, the
// navigator's settings, the reference norms' speed, the people near it.
// The metrics (experiment/metrics.h) are computed from it; `norm
// experiment --traces` writes it as CSV; the report plots and replays it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry.h"

namespace norm::exp {

struct Sample {
  double t = 0;                   // s since the start
  double x = 0, y = 0;            // m, the robot
  double heading = 0;             // rad
  double v = 0, w = 0;            // m/s, rad/s: the base's measured speed
  double limit = 1;               // m/s: the speed limit the navigator was given
  double cmd_v = 0;               // m/s: the controller's command (before the velocity smoother)
  double ess = 0;                 // the controller's effective sample size this cycle (of MppiConfig::samples)
  double admissible = 1;          // m/s: where the navigator's (smooth) limit had got to
  double norm_limit = 1;          // m/s: the reference norms' ^max-speed for this situation
  double target_distance = 0;     // m, robot centre to the followed person's centre
  double nearest = 1e9;           // m, robot centre to the nearest other person's centre
  double goal_x = 0, goal_y = 0;  // m, the waypoint
  std::int32_t op = -1;           // operator applied by the reference norms this cycle (-1: none)
  std::uint8_t outcome = 0;       // rt::OutcomeKind of that decision
  std::uint64_t involved = 0;     // an impasse's tied / conflicting / required operators, bit k for operator k (< 64)
  bool person_arrived = false;
};

// Where everyone is, for the report's replay: every `snapshot_every` seconds.
struct Snapshot {
  double t = 0;                   // s
  std::vector<sim::Vec2> people;  // m, by person index (the followed one is Trace::followed)
  std::vector<sim::Vec2> path;    // the global plan then, thinned to at most 25 points
};

struct Trace {
  std::vector<Sample> samples;
  std::vector<std::string> operators;  // names, by operator number
  std::vector<std::string> outcomes;   // names, by outcome kind
  std::vector<Snapshot> snapshots;
  std::size_t followed = 0;  // the followed person's index in Snapshot::people
};

}  // namespace norm::exp
