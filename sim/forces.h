// The social force model's terms, each a small function of plain values,
// tested alone against hand-computed values (sim/forces_test.cc). Forces
// are accelerations (m/s^2): every body has unit mass.
#pragma once

#include <algorithm>
#include <cmath>

#include "sim/geometry.h"

namespace norm::sim {

struct SocialForceParams {
  double relaxation_time = 0.5;       // s: tau, Helbing & Molnar 1995
  double interaction_strength = 4.5;  // m/s^2: A, Moussaid et al. 2009
  double lambda = 2.0;                // weight of the relative velocity in the interaction direction (Moussaid 2009)
  double gamma = 0.35;                // B = gamma * |interaction vector| (Moussaid 2009)
  double n_angle = 2.0;               // angular decay of the sideways force (n, Moussaid 2009)
  double n_velocity = 3.0;            // angular decay of the braking force (n', Moussaid 2009)
  double contact_stiffness = 50.0;    // m/s^2 per m of overlap: bodies do not pass through each other
  double wall_strength = 6.0;         // m/s^2 at contact
  double wall_range = 0.25;           // m: decay length of the wall force
  double neighbour_range = 4.0;       // m: people farther away exert no force (and the grid's cell size)
  double max_speed_factor = 1.3;      // speed is capped at this times the desired speed
  double arrival_slowdown = 0.8;      // m: slow down within this distance of a place to stand
  double speed_spread = 0.05;         // relative standard deviation of desired speeds (drawn from the seed)
  double queue_step_speed = 0.6;      // m/s: at least this pace when moving up to a place in a queue
  double at_queue_head = 0.5;         // m: the first in a queue is served once this close to the head
  // The robot: besides the interaction above (which measures centre to
  // centre, as between people of one size), a repulsion from its body's
  // edge, so that people keep clear of a base larger than a person and
  // moving as it does (pedsim's robot agent is treated apart the same way).
  double robot_strength = 3.0;        // m/s^2 at contact
  double robot_range = 0.35;          // m: decay length, from the robot's edge
  double robot_anticipation = 0.5;    // s: the robot's position is taken this far ahead
};

struct Body {
  Vec2 pos, vel;  // m, m/s
  double radius = 0.25;  // m
};

// Helbing & Molnar (1995): relax toward the desired velocity.
inline Vec2 driving_force(Vec2 desired, Vec2 vel, const SocialForceParams& p) {
  return (desired - vel) * (1 / p.relaxation_time);
}

// Moussaid et al. (2009): the force `other` exerts on `me`. With
// e = the unit vector from me to other and t = lambda (v_me - v_other) + e,
// B = gamma |t| and theta the signed angle from t to e:
//   braking  -A exp(-d/B - (n' B theta)^2) along t,
//   sideways -A sign(theta) exp(-d/B - (n B theta)^2) along t's left normal,
// plus a contact force when the bodies overlap.
// (Inline: it is the crowd's inner loop.)

namespace detail {
// atan2 to about 1e-5 rad (a minimax polynomial for atan on [0, 1] and the
// octant symmetries): the angle only enters an exponent, and libm's exact
// atan2 was a third of the crowd's time.
inline double fast_atan2(double y, double x) {
  double ax = std::fabs(x), ay = std::fabs(y);
  double mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (mx == 0) return 0;
  double a = mn / mx, s = a * a;
  double r = a * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 + s * (0.05265332 + s * -0.01172120)))));
  if (ay > ax) r = 1.5707963267948966 - r;
  if (x < 0) r = 3.141592653589793 - r;
  return y < 0 ? -r : r;
}
}  // namespace detail

inline Vec2 agent_force(const Body& me, const Body& other, const SocialForceParams& p) {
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
  // A exp(-d/B) bounds both terms: beyond exp(-7) (under 5e-3 m/s^2,
  // against driving forces of about 1 m/s^2) the force is left out.
  if (d > 7 * B && overlap <= 0) return {};
  double theta = detail::fast_atan2(cross(th, e), dot(th, e));
  double sign = theta > 0 ? 1 : theta < 0 ? -1 : 0;
  double braking = -p.interaction_strength * std::exp(-d / B - (p.n_velocity * B * theta) * (p.n_velocity * B * theta));
  double sideways = -p.interaction_strength * sign * std::exp(-d / B - (p.n_angle * B * theta) * (p.n_angle * B * theta));
  Vec2 normal{-th.y, th.x};
  Vec2 f = th * braking + normal * sideways;
  if (overlap > 0) f = f - e * (p.contact_stiffness * overlap);
  return f;
}


// Repulsion from the robot's body: A_r exp((r_me + r_robot - d) / B_r),
// away from where the robot will be `robot_anticipation` seconds from now
// (relative to where `me` will be), plus the contact force on overlap.
inline Vec2 robot_force(const Body& me, const Body& robot, const SocialForceParams& p) {
  Vec2 rel = robot.pos - me.pos;
  Vec2 ahead = rel + (robot.vel - me.vel) * p.robot_anticipation;
  // the nearer of now and then: a robot passing close counts
  Vec2 diff = norm2(ahead) < norm2(rel) ? ahead : rel;
  double d = length(diff), reach = me.radius + robot.radius;
  if (d > reach + 8 * p.robot_range) return {};
  Vec2 e = d < 1e-9 ? Vec2{1, 0} : diff * (1 / d);
  Vec2 f = e * (-p.robot_strength * std::exp((reach - d) / p.robot_range));
  double overlap = reach - length(rel);
  if (overlap > 0 && length(rel) > 1e-9) f = f - rel * (p.contact_stiffness * overlap / length(rel));
  return f;
}

// Repulsion from the nearest wall: A_w exp((r - c) / B_w) along the
// direction away from it (c: clearance, g: the distance field's gradient).
inline Vec2 wall_force(double clearance, Vec2 away, double radius, const SocialForceParams& p) {
  if (clearance > radius + 6 * p.wall_range) return {};
  return away * (p.wall_strength * std::exp((radius - clearance) / p.wall_range));
}

}  // namespace norm::sim
