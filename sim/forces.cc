#include "sim/forces.h"

#include <algorithm>
#include <cmath>

namespace norm::sim {
namespace {
// atan2 to about 1e-5 rad (a minimax polynomial for atan on [0, 1] and the
// octant symmetries): the angle only enters an exponent, and libm's exact
// atan2 was a third of the crowd's time.
double fast_atan2(double y, double x) {
  double ax = std::fabs(x), ay = std::fabs(y);
  double mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (mx == 0) return 0;
  double a = mn / mx, s = a * a;
  double r = a * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 + s * (0.05265332 + s * -0.01172120)))));
  if (ay > ax) r = 1.5707963267948966 - r;
  if (x < 0) r = 3.141592653589793 - r;
  return y < 0 ? -r : r;
}
}  // namespace

Vec2 agent_force(const Body& me, const Body& other, const SocialForceParams& p) {
  Vec2 diff = other.pos - me.pos;
  double d2 = norm2(diff);
  if (d2 > p.neighbour_range * p.neighbour_range) return {};
  double d = std::sqrt(d2);
  if (d < 1e-9) return {p.interaction_strength, 0};  // on top of each other: any direction, always the same
  Vec2 e = diff * (1 / d);
  Vec2 t = (me.vel - other.vel) * p.lambda + e;
  double tl = length(t);
  Vec2 th = t * (1 / tl);
  double B = p.gamma * tl;
  double overlap = me.radius + other.radius - d;
  // exp(-d/B) bounds both terms: beyond exp(-9) (under 6e-4 m/s^2) the
  // force is below anything the integration notices.
  if (d > 9 * B && overlap <= 0) return {};
  double theta = fast_atan2(cross(th, e), dot(th, e));
  double sign = theta > 0 ? 1 : theta < 0 ? -1 : 0;
  double braking = -p.interaction_strength * std::exp(-d / B - (p.n_velocity * B * theta) * (p.n_velocity * B * theta));
  double sideways = -p.interaction_strength * sign * std::exp(-d / B - (p.n_angle * B * theta) * (p.n_angle * B * theta));
  Vec2 normal{-th.y, th.x};
  Vec2 f = th * braking + normal * sideways;
  if (overlap > 0) f = f - e * (p.contact_stiffness * overlap);
  return f;
}

}  // namespace norm::sim
