#include "sim/perception.h"

#include <cmath>

namespace norm::sim {

const char* interaction_name(Interaction i) {
  switch (i) {
    case Interaction::Following: return "following";
    case Interaction::Arrived: return "arrived";
    case Interaction::Crossing: return "crossing";
    case Interaction::InQueue: return "in-queue";
    case Interaction::Lost: return "lost";
  }
  return "?";
}

Percept Perception::perceive(const World& world, const Body& robot, const Crowd& crowd) {
  Percept out;
  out.topology = world.topology_at(robot.pos, cfg_.nearing_distance);
  const auto& people = crowd.people();
  for (std::size_t i = 0; i < people.size(); ++i) {
    const Pedestrian& p = people[i];
    double d = length(p.body.pos - robot.pos);
    if (d <= cfg_.density_radius) ++out.people_near;
    bool visible = d <= cfg_.range && !(cfg_.line_of_sight && world.blocked(robot.pos, p.body.pos));
    if (visible && cfg_.miss_rate > 0 && rng_.uniform() < cfg_.miss_rate) visible = false;
    if (visible && d <= cfg_.density_radius) ++out.seen_near;
    if (!visible && !p.followed) continue;
    PerceivedAgent a;
    a.id = static_cast<int>(i) + 1;
    a.target = p.followed;
    a.distance = d;
    if (cfg_.distance_noise > 0) a.distance = std::max(0.0, d + cfg_.distance_noise * rng_.gaussian());
    a.pos = d > 1e-9 ? robot.pos + (p.body.pos - robot.pos) * (a.distance / d) : p.body.pos;
    a.vel = p.body.vel;
    if (p.followed) {
      if (!visible) {
        a.interaction = Interaction::Lost;
        a.distance = last_target_distance_;
      } else {
        last_target_distance_ = a.distance;
        // Arrived: at the destination and standing. A person who has come
        // to rest there stays arrived while nudged (below 0.3 m/s): the
        // robot taking its place beside them moves them a little, and
        // that is not walking on.
        const double speed = length(p.body.vel);
        target_at_rest_ = p.arrived && (speed < 0.1 || (target_at_rest_ && speed < 0.3));
        a.interaction = crowd.in_queue(i) ? Interaction::InQueue
                        : target_at_rest_ ? Interaction::Arrived
                                          : Interaction::Following;
      }
    } else {
      // Other people: queueing, standing (arrived where they are), or on the move.
      a.interaction = crowd.in_queue(i) ? Interaction::InQueue
                      : length(p.body.vel) < 0.1 ? Interaction::Arrived
                                                 : Interaction::Crossing;
    }
    out.agents.push_back(a);
  }
  out.crowded = out.seen_near > cfg_.crowded_above;
  return out;
}

}  // namespace norm::sim
