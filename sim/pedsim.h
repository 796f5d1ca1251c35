// pedsim_ros scenario files (XML), so users bring the scenarios they have.
// Supported: <obstacle x1 y1 x2 y2>, <waypoint id x y r>, <queue id x y
// direction> (direction in degrees), <agent x y n dx dy type> with
// <addwaypoint id> and <addqueue id>: n people spread over dx by dy metres
// around (x, y) (from the seed), the agent of type 2 is the robot's start.
// Ignored, with a warning: <attraction>, <source>, and waypoint behaviours
// other than simple (b != 0). docs/scenarios.md has the details.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace norm::sim {

// Errors and warnings read "file:line:col: error|warning: message".
std::optional<Scenario> parse_pedsim(const std::string& file, const std::string& text, std::vector<std::string>& errors,
                                     std::vector<std::string>& warnings);
std::optional<Scenario> load_pedsim(const std::string& path, std::vector<std::string>& errors,
                                    std::vector<std::string>& warnings);

}  // namespace norm::sim
