// The robot's body and motion limits: read from the scenario (`robot:`),
// and from there the one source of the plant's, the controller's and the
// planner's geometry and limits.
#pragma once

namespace norm::sim {

struct RobotLimits {
  double radius = 0.3;       // m (the base's footprint, a disc)
  double max_speed = 1.0;    // m/s forward
  double max_reverse = 0.2;  // m/s backward
  double max_omega = 1.0;    // rad/s
  double accel = 1.0;        // m/s^2 speeding up
  double decel = 2.0;        // m/s^2 slowing down
  double alpha = 2.0;        // rad/s^2
};

}  // namespace norm::sim
