// The social force model's terms, each a small function of plain values,
// tested alone against hand-computed values (sim/forces_test.cc). Forces
// are accelerations (m/s^2): every body has unit mass.
#pragma once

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
Vec2 agent_force(const Body& me, const Body& other, const SocialForceParams& p);

// Repulsion from the nearest wall: A_w exp((r - c) / B_w) along the
// direction away from it (c: clearance, g: the distance field's gradient).
inline Vec2 wall_force(double clearance, Vec2 away, double radius, const SocialForceParams& p) {
  if (clearance > radius + 6 * p.wall_range) return {};
  return away * (p.wall_strength * std::exp((radius - clearance) / p.wall_range));
}

}  // namespace norm::sim
