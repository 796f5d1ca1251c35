// The robot plant: a differential-drive base (Tiago-like) integrated from
// commanded (v, omega) under speed and acceleration limits, with
// collisions against walls and people counted, not hidden: a move into a
// wall is not taken (the base stops), a touch of a person is counted.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/forces.h"
#include "sim/robot_limits.h"
#include "sim/world.h"

namespace norm::sim {

struct RobotState {
  Vec2 pos;            // m
  double heading = 0;  // rad
  double v = 0;        // m/s, forward
  double omega = 0;    // rad/s
};

class RobotPlant {
 public:
  RobotPlant(RobotState start, RobotLimits limits = {}) : s_(start), lim_(limits) {}

  // Applies the command for dt seconds; `people` are checked for contact.
  void step(double v_cmd, double omega_cmd, double dt, const World& world, const std::vector<Body>& people);

  const RobotState& state() const { return s_; }
  const RobotLimits& limits() const { return lim_; }
  Body body() const;  // for the crowd: a body people avoid
  std::uint32_t wall_collisions() const { return wall_hits_; }    // contacts begun
  std::uint32_t people_collisions() const { return people_hits_; }
  // Of those, contacts the robot drove into: at the contact's start it
  // moved toward the person along the line between the centres faster
  // than `kApproach`. The others are people walking into the robot.
  std::uint32_t people_collisions_robot_moving() const { return people_hits_robot_; }
  static constexpr double kApproach = 0.05;  // m/s

 private:
  RobotState s_;
  RobotLimits lim_;
  std::uint32_t wall_hits_ = 0, people_hits_ = 0, people_hits_robot_ = 0;
  bool touching_wall_ = false;
  std::vector<std::uint8_t> touching_;  // by person index
};

}  // namespace norm::sim
