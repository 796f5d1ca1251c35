#include "sim/forces.h"

#include <cmath>

namespace norm::sim {

Vec2 agent_force(const Body& me, const Body& other, const SocialForceParams& p) {
  Vec2 diff = other.pos - me.pos;
  double d = length(diff);
  if (d > p.neighbour_range) return {};
  if (d < 1e-9) return {p.interaction_strength, 0};  // on top of each other: any direction, always the same
  Vec2 e = diff * (1 / d);
  Vec2 t = (me.vel - other.vel) * p.lambda + e;
  double tl = length(t);
  Vec2 th = t * (1 / tl);
  double B = p.gamma * tl;
  double theta = std::atan2(cross(th, e), dot(th, e));
  double sign = theta > 0 ? 1 : theta < 0 ? -1 : 0;
  double braking = -p.interaction_strength * std::exp(-d / B - (p.n_velocity * B * theta) * (p.n_velocity * B * theta));
  double sideways = -p.interaction_strength * sign * std::exp(-d / B - (p.n_angle * B * theta) * (p.n_angle * B * theta));
  Vec2 normal{-th.y, th.x};
  Vec2 f = th * braking + normal * sideways;
  double overlap = me.radius + other.radius - d;
  if (overlap > 0) f = f - e * (p.contact_stiffness * overlap);
  return f;
}

}  // namespace norm::sim
