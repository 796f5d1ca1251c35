// What the simulator's readers accept at most: each is checked before the
// memory it would take is allocated, and a file over a limit gets a
// located error naming it. Together they keep a hostile or broken input
// below 1 GiB of memory and a few seconds of reading. docs/limits.md lists
// them with every other reader's.
#pragma once

#include <cstddef>

namespace norm::sim {

struct InputLimits {
  static constexpr std::size_t kTextFileBytes = std::size_t{16} << 20;   // a scenario, pedsim or map YAML file
  static constexpr std::size_t kYamlNodes = 1'000'000;                   // scalars, sequences and mappings in one file
  static constexpr std::size_t kPeople = 100'000;                        // people in one scenario (the crowd)
  static constexpr std::size_t kPeopleWaypoints = 4'000'000;             // waypoints summed over the people
  static constexpr std::size_t kWalls = 100'000;                         // wall segments, a map's included
  static constexpr std::size_t kImageBytes = std::size_t{64} << 20;      // a map's PGM image file
  static constexpr std::size_t kMapCells = std::size_t{16} << 20;        // width x height of a map's image
  static constexpr long kMapSide = 20'000;                               // width and height of a map's image, each
  static constexpr std::size_t kXmlElements = 1'000'000;                 // elements in one pedsim file
  static constexpr std::size_t kErrors = 100;                            // errors reported for one file; then one line says so
};

}  // namespace norm::sim
