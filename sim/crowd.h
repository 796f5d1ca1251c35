// The crowd: pedestrians moved by the social force model. Helbing and
// Molnár (1995): a driving force toward the desired velocity with a
// relaxation time, and repulsion from walls (through the distance field);
// the agent interaction of Moussaïd et al. (2009), which pedsim uses: the
// repulsion grows as another person comes closer along the direction of
// relative motion, so people deviate sideways early instead of bouncing.
//
// Fixed time step. The update is double-buffered: every force is computed
// from the same frozen state, then everyone moves, so the result does not
// depend on the order of the agents. Neighbours come from a uniform grid.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/forces.h"
#include "sim/scenario.h"

namespace norm::sim {

// One pedestrian's state (the spec says where it goes).
struct Pedestrian {
  Body body;
  double speed = 1.2;      // m/s desired
  std::size_t next = 0;    // waypoint index
  bool standing = false;
  int queue = -1;          // queue index it is in (or heading for), -1: none
  double served = 0;       // s waited at the head of its queue
  bool done_queue = false; // served: it walks on, without queueing again
  bool arrived = false;    // at the last waypoint of a path that does not loop
  bool followed = false;   // the person the robot follows
};

class Crowd {
 public:
  // `seed` draws the desired speeds; 0: the scenario's own seed.
  Crowd(const Scenario& sc, SocialForceParams params = {}, std::uint64_t seed = 0);

  // One step of dt seconds. `others` are bodies people avoid but do not
  // move; the first is the robot (a reactive followed person waits for it).
  void step(double dt, const std::vector<Body>& others);

  // Everyone: the scenario's pedestrians in order, then the followed person
  // (a pedestrian on its path who stops at the end), if the scenario has one.
  const std::vector<Pedestrian>& people() const { return people_; }
  std::size_t followed() const { return followed_; }  // index in people(), or people().size()
  bool in_queue(std::size_t i) const;
  // Positions of the members of queue q, front first.
  const std::vector<std::size_t>& queue_members(std::size_t q) const { return queues_[q]; }
  // The place queue member number k stands on.
  Vec2 queue_slot(std::size_t q, std::size_t k) const;
  // An FNV-1a hash of every position and velocity (determinism tests).
  std::uint64_t hash() const;

 private:
  Vec2 desired_velocity(std::size_t i, const std::vector<Body>& others) const;
  void advance_queues(double dt);
  void build_grid(const std::vector<Body>& others);

  const Scenario& sc_;
  SocialForceParams p_;
  std::vector<PedestrianSpec> specs_;  // the pedestrians, then the followed person's path
  std::size_t followed_ = 0;
  std::vector<Pedestrian> people_;
  std::vector<std::vector<std::size_t>> queues_;  // members, front first
  std::vector<Vec2> force_;                       // the frozen step's forces
  std::vector<double> clear_;                     // each person's clearance in the frozen step (walls only)
  // uniform grid over all bodies (people first, then others)
  std::vector<Body> all_;
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_fill_;
  Vec2 grid_origin_;
  double grid_cell_ = 4;
  long grid_nx_ = 0, grid_ny_ = 0;
};

}  // namespace norm::sim
