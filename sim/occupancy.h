// ROS map_server maps (a YAML file naming a PGM image), which users of Nav2
// already have, as walls: the boundary between occupied and free cells,
// merged into straight segments, so the distance field, line of sight and
// collisions work as with hand-written walls.
#pragma once

#include <string>
#include <vector>

#include "sim/geometry.h"

namespace norm::sim {

// Reads `path` (image, resolution, origin, negate, occupied_thresh); false
// with `error` ("office.yaml: image `office.pgm`: not a PGM file").
bool load_ros_map(const std::string& path, std::vector<Segment>& walls, std::string& error);

// The boundary of the occupied cells of a grid (row 0 at the top, as in
// the image), in metres from `origin` (the lower-left corner).
std::vector<Segment> grid_walls(const std::vector<std::vector<bool>>& occupied, double resolution, Vec2 origin);

}  // namespace norm::sim
