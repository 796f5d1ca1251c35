// Perception: what the robot's sensors tell the norms each cycle, as the
// thesis defines it (section III-A): the topology of the robot's place
// (hard-coded regions), the density (crowded when more than 2 people are
// seen within 5 m: walls hide people, misses count as unseen), and each
// person seen with a distance and an interaction type (and a position and
// velocity, for a navigator that shares this perception). Optionally noisy: Gaussian error on distances, people missed at
// random, all from a seeded generator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/crowd.h"
#include "sim/random.h"

namespace norm::sim {

struct PerceptionConfig {
  double density_radius = 5.0;   // m (thesis: R = 5 m)
  int crowded_above = 2;         // crowded when more people than this are within the radius (thesis: 2)
  double range = 10.0;           // m: people farther away are not seen
  bool line_of_sight = true;     // walls hide people
  double nearing_distance = 0;   // m: nearing-intersection this close to an intersection (0: the regions decide)
  double distance_noise = 0.0;   // m, standard deviation of the error on each distance
  double miss_rate = 0.0;        // chance a person is missed in a frame
  std::uint64_t seed = 1;
};

// The values of std.perception's `interaction` enum.
enum class Interaction : std::uint8_t { Following, Arrived, Crossing, InQueue, Lost };
const char* interaction_name(Interaction i);

struct PerceivedAgent {
  int id = 0;               // the person's index + 1 (stable across frames)
  double distance = 0;      // m, to the robot (with noise)
  Vec2 pos, vel;            // m, m/s: where (at the noisy distance, along the true bearing) and how it moves
  Interaction interaction = Interaction::Crossing;
  bool target = false;      // the followed person
};

struct Percept {
  Topology topology = Topology::Open;
  bool crowded = false;
  int people_near = 0;  // within the density radius (true count, seen or not, for metrics)
  int seen_near = 0;    // of them, seen (what `crowded` counts)
  std::vector<PerceivedAgent> agents;
};

class Perception {
 public:
  explicit Perception(PerceptionConfig cfg = {}) : cfg_(cfg), rng_(cfg.seed) {}

  // The followed person is always in the frame: when not seen, as `lost`
  // with the last distance that was seen (the schema needs one).
  Percept perceive(const World& world, const Body& robot, const Crowd& crowd);

 private:
  PerceptionConfig cfg_;
  Random rng_;
  double last_target_distance_ = 0;
  bool target_at_rest_ = false;  // the followed person arrived and stood still (held while nudged)
};

}  // namespace norm::sim
