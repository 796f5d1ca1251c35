// The MPPI critics, each a small scorer of one rolled-out trajectory step,
// tested alone (nav/critics_test.cc). A cost is added per trajectory; the
// controller sums them. Distances in metres, speeds in m/s.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/forces.h"
#include "sim/geometry.h"

namespace norm::nav {

using sim::Vec2;

struct CriticParams {
  // Weights are relative to the softmax temperature (0.3): a cost
  // difference of 1 between two samples weighs them e^3.3 apart.
  double goal = 20.0;         // per m from the target point (on the path, ahead) at the trajectory's end
  double lookahead_speed = 1.0;  // m/s: the target is this speed times the horizon ahead on the path
  double path = 20.0;         // per m from the path, averaged over the trajectory
  double obstacle = 80.0;     // per m inside `obstacle_margin` of the robot's clearance
  double obstacle_margin = 0.4;  // m beyond the robot's radius where walls start to cost
  double collision = 1e5;     // a trajectory that touches a wall
  double social = 40.0;       // at the centre of a person's personal space, per step (averaged)
  double social_front = 1.2;  // m: personal space ahead of a standing person ...
  double social_front_per_speed = 0.8;  // ... plus this many m per m/s they walk
  double social_rear = 0.5;   // m behind
  double social_side = 0.5;   // m to the sides
  double forward = 20.0;      // per m/s of reversing, per second
  double speed_limit = 200.0; // per (m/s)^2 above the admissible speed, per second
  double path_angle = 8.0;    // per rad between the final heading and the way to the target ...
  double path_angle_from = 0.785;  // ... when the robot now faces more than this (rad) away from it
  double goal_angle = 6.0;         // per rad between the final heading and the goal's heading ...
  double goal_angle_within = 1.0;  // ... when the robot is this close (m) to the goal
};

// Distance to the goal (m) times the weight.
inline double goal_cost(Vec2 end, Vec2 goal, const CriticParams& p) { return p.goal * sim::length(end - goal); }

// The distance from a point to a polyline (m).
double distance_to_path(Vec2 q, const std::vector<Vec2>& path);

// Walls: 0 beyond the margin, growing linearly inside it; a collision
// (clearance below the robot's radius) costs `collision`.
inline double obstacle_cost(double clearance, double radius, const CriticParams& p) {
  if (clearance < radius) return p.collision;
  double inside = p.obstacle_margin - (clearance - radius);
  return inside > 0 ? p.obstacle * inside : 0;
}

// The social (proxemic) cost of standing at q near a person: an asymmetric
// Gaussian (the social costmap layers' formulation), stretched ahead of the
// person in the direction they walk.
inline double social_cost(Vec2 q, const sim::Body& person, const CriticParams& p) {
  Vec2 d = q - person.pos;
  double speed = sim::length(person.vel);
  Vec2 ahead = speed > 0.05 ? person.vel * (1 / speed) : Vec2{1, 0};
  double along = sim::dot(d, ahead), side = sim::cross(ahead, d);
  double sa = along > 0 ? (speed > 0.05 ? p.social_front + p.social_front_per_speed * speed : p.social_rear) : p.social_rear;
  double e = along * along / (2 * sa * sa) + side * side / (2 * p.social_side * p.social_side);
  return e > 12 ? 0 : p.social * std::exp(-e);
}

// Reversing costs, per second of it.
inline double forward_cost(double v, double dt, const CriticParams& p) { return v < 0 ? p.forward * -v * dt : 0; }

// Going faster than the admissible speed, per second.
inline double speed_limit_cost(double v, double limit, double dt, const CriticParams& p) {
  double over = v - limit;
  return over > 0 ? p.speed_limit * over * over * dt : 0;
}

// Facing the way to go (Nav2's path-angle critic): while the robot faces
// more than `path_angle_from` away from the target, each trajectory pays
// for the angle between its final heading and the way from its end to the
// target, so turning round beats creeping backwards.
inline double path_angle_cost(double start_heading, Vec2 start, double end_heading, Vec2 end,
                              Vec2 target, const CriticParams& p) {
  auto off = [](double heading, Vec2 from, Vec2 to) {
    Vec2 d = to - from;
    double l = sim::length(d);
    if (l < 1e-9) return 0.0;
    double c = (std::cos(heading) * d.x + std::sin(heading) * d.y) / l;
    return std::acos(std::clamp(c, -1.0, 1.0));
  };
  if (off(start_heading, start, target) <= p.path_angle_from) return 0;
  return p.path_angle * off(end_heading, end, target);
}

// Arriving facing the right way (Nav2's goal-angle critic): within
// `goal_angle_within` of the goal, each trajectory pays for the angle
// between its final heading and the goal's (none when that is NaN).
inline double goal_angle_cost(double distance_to_goal, double end_heading, double goal_heading,
                              const CriticParams& p) {
  if (!(distance_to_goal <= p.goal_angle_within) || !std::isfinite(goal_heading)) return 0;
  return p.goal_angle * std::acos(std::clamp(std::cos(end_heading - goal_heading), -1.0, 1.0));
}

}  // namespace norm::nav
