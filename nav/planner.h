// The global planner: A* on an 8-connected grid over the world, with walls
// inflated by the robot's radius and a cost for running close to them, so
// paths keep to the middle of corridors. Replanning is cheap (the grid is
// built once per world; each plan reuses its buffers), so it can run every
// control cycle while the followed person walks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/forces.h"
#include "sim/robot_limits.h"
#include "sim/world.h"

namespace norm::nav {

using sim::Vec2;

struct PlannerConfig {
  double resolution = 0.1;        // m per cell
  double robot_radius = sim::RobotLimits{}.radius;  // m: from the scenario (sim::RobotLimits)
  double wall_margin = 0.05;      // m: cells closer to a wall than radius + this are not entered
  double comfort = 1.0;           // m: closer than this to a wall costs extra
  double clearance_weight = 3.0;  // extra cost per cell at the inflation edge (falls to 0 at `comfort`)
  double snap = 1.0;              // m: a start or goal inside the inflation moves to free space this close
  double person_margin = 0.15;    // m: nearer a person's edge than radius + this is not entered
  double person_comfort = 1.2;    // m: closer than this to a person costs extra (personal space)
  double person_weight = 4.0;     // extra cost per cell at the clearance edge

  double inflation() const { return robot_radius + wall_margin; }            // m from a wall
  double person_clearance() const { return robot_radius + person_margin; }   // m from a person's edge
};

struct Plan {
  bool found = false;
  std::vector<Vec2> path;  // from the start to the goal, one point per cell, smoothed of collinear points
  double length = 0;       // m
  std::string error;       // why not: "the goal (3, 4) is unreachable", "the start is not a number"
};

class GlobalPlanner {
 public:
  GlobalPlanner(const sim::World& world, PlannerConfig cfg = {});
  // People (position, radius) are obstacles for this plan: not entered
  // within `person_clearance` of their edge, and costly within
  // `person_comfort`, as the social costmap layers make them for Nav2.
  Plan plan(Vec2 from, Vec2 to, const std::vector<sim::Body>& people = {});
  bool free(Vec2 p) const;  // outside the inflated walls
  const PlannerConfig& config() const { return cfg_; }

 private:
  long cell(Vec2 p) const;  // -1 off the grid
  Vec2 center(long c) const;
  long snap_to_free(Vec2 p) const;

  PlannerConfig cfg_;
  Vec2 origin_;
  long nx_ = 0, ny_ = 0;
  std::vector<float> cost_;  // per cell: < 0 blocked, else the cost of entering it per cell length
  // A* buffers, reused
  std::vector<float> g_;
  std::vector<long> parent_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
  std::vector<std::pair<float, long>> heap_;
};

}  // namespace norm::nav
