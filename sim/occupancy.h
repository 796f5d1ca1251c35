// ROS map_server maps (a YAML file naming a PGM or PNG image), which users of Nav2
// already have, as walls: the boundary between occupied and free cells,
// merged into straight segments, so the distance field, line of sight and
// collisions work as with hand-written walls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/geometry.h"

namespace norm::sim {

// Reads `path` (image, resolution, origin, negate, occupied_thresh); false
// with `error` ("office.yaml: image `office.pgm`: not a PGM file").
bool load_ros_map(const std::string& path, std::vector<Segment>& walls, std::string& error);

// The boundary of the occupied cells of a grid (row 0 at the top, as in
// the image), in metres from `origin` (the lower-left corner). Stops after
// `max_walls` + 1 segments, so that a caller can refuse a grid with too
// many (a checkerboard has four a cell) without holding them all.
std::vector<Segment> grid_walls(const std::vector<std::vector<bool>>& occupied, double resolution, Vec2 origin,
                                std::size_t max_walls = std::numeric_limits<std::size_t>::max());

// A PGM image (P5 binary or P2 text, 8-bit), row 0 at the top.
struct Pgm {
  long width = 0, height = 0;
  int maxval = 255;
  std::vector<std::uint8_t> pixels;  // row-major, width * height
};
// Parses `bytes`; false with `error` ("a bad PGM header ..."). The header's
// size is checked against `max_cells` and against the bytes that follow it
// before the pixels are allocated.
bool parse_pgm(const std::string& bytes, Pgm& image, std::string& error, std::size_t max_cells);
// A PNG image (libpng), as map_server takes one: any bit depth or colour
// type, turned to 8-bit grey (colours averaged as libpng weighs them,
// alpha composed over white); the size checked against `max_cells` before
// the pixels are decoded.
bool parse_png(const std::string& bytes, Pgm& image, std::string& error, std::size_t max_cells);

}  // namespace norm::sim
