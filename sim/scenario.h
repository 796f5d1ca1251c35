// Scenario files (YAML): the map, the regions, the people, the followed
// person, the robot, the duration and the seed. Every problem is reported
// with file, line, column and the key path:
//
//   office.yaml:14:7: error: pedestrians[2].waypoints[1]: (3, 0.1) is inside a wall: 0.1 m from it, a body needs 0.25 m
//
// The format is in docs/scenarios.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot_limits.h"
#include "sim/world.h"

namespace norm::sim {

struct Waypoint {
  Vec2 at;
  double radius = 0.5;  // m: reached when this close
};

struct QueueSpec {
  std::string name;
  Vec2 head;                  // m: where the first person stands
  double direction = 0;       // rad: the way the queue grows from the head
  double spacing = 0.8;       // m between people
  double service_time = 8.0;  // s the first person waits before leaving
};

struct PedestrianSpec {
  Vec2 start;
  std::vector<Waypoint> waypoints;  // visited in order, then again from the first
  double speed = 1.2;               // m/s, desired
  int group = -1;                   // people of one group keep together; -1: alone
  bool standing = false;            // stays at start
  std::string queue;                // joins this queue ("": none) ...
  int queue_after = -1;             // ... on reaching this waypoint (-1: after the last)
  bool loop = true;                 // after the last waypoint, start again (else stay there)
};

struct PersonSpec {  // the person the robot follows
  std::vector<Vec2> path;  // m, at least two points; the person stops at the last
  double speed = 0.3;      // m/s
  std::string queue;       // joins this queue on the way ("": none) ...
  int queue_after = -1;    // ... on reaching this point of the path (-1: the last)
  double wait_for_robot = 0;  // m: a reactive person waits while the robot is farther than this (0: never)
};

struct RobotSpec {
  Vec2 start;
  double heading = 0;   // rad
  RobotLimits limits;   // radius, speeds and accelerations (robot.radius, robot.max_speed, ...)
};

struct Scenario {
  std::string name;
  double duration = 300;   // s
  double time_step = 0.05; // s
  std::uint64_t seed = 1;
  double body_radius = 0.25;  // m: how close to a wall a person may stand
  World world;
  std::vector<QueueSpec> queues;
  RobotSpec robot;
  PersonSpec person;
  std::vector<PedestrianSpec> pedestrians;
  // The files it was read from: the scenario, then its `map:` file and its
  // `occupancy:` map's YAML (run records digest them; see experiment/provenance.h).
  std::vector<std::string> sources;
};

// Reads a scenario; nullopt when anything is wrong, every problem in
// `errors` ("file:line:col: error: path: message"), in file order.
std::optional<Scenario> parse_scenario(const std::string& file, const std::string& text,
                                       std::vector<std::string>& errors);
std::optional<Scenario> load_scenario(const std::string& path, std::vector<std::string>& errors);

}  // namespace norm::sim
