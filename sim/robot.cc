#include "sim/robot.h"

#include <algorithm>
#include <cmath>

namespace norm::sim {

namespace {
// Moves toward `target` by at most `up` (when growing in magnitude) or
// `down` (when shrinking), over one step.
double approach(double current, double target, double up, double down) {
  bool speeding = std::fabs(target) > std::fabs(current) && (target >= 0) == (current >= 0);
  double limit = speeding ? up : down;
  return current + std::clamp(target - current, -limit, limit);
}
}  // namespace

Body RobotPlant::body() const {
  return Body{s_.pos, {s_.v * std::cos(s_.heading), s_.v * std::sin(s_.heading)}, lim_.radius};
}

void RobotPlant::step(double v_cmd, double omega_cmd, double dt, const World& world, const std::vector<Body>& people) {
  v_cmd = std::clamp(v_cmd, -lim_.max_reverse, lim_.max_speed);
  omega_cmd = std::clamp(omega_cmd, -lim_.max_omega, lim_.max_omega);
  s_.v = approach(s_.v, v_cmd, lim_.accel * dt, lim_.decel * dt);
  s_.omega = approach(s_.omega, omega_cmd, lim_.alpha * dt, lim_.alpha * dt);
  // Exact unicycle motion over the step: an arc (a line when omega = 0).
  Vec2 next;
  double h1 = s_.heading + s_.omega * dt;
  if (std::fabs(s_.omega) < 1e-9) {
    next = s_.pos + Vec2{std::cos(s_.heading), std::sin(s_.heading)} * (s_.v * dt);
  } else {
    double r = s_.v / s_.omega;
    next = s_.pos + Vec2{r * (std::sin(h1) - std::sin(s_.heading)), -r * (std::cos(h1) - std::cos(s_.heading))};
  }
  bool hits_wall = !world.walls.empty() && (world.field.clearance(next) < lim_.radius || world.blocked(s_.pos, next));
  if (hits_wall) {
    if (!touching_wall_) ++wall_hits_;  // a contact begins
    s_.v = 0;  // the bumper stops the base; the turn still happens
  } else {
    s_.pos = next;
  }
  // A contact lasts until the base has backed off 5 cm: pushing on, stop
  // and go, is one collision.
  touching_wall_ = hits_wall || (touching_wall_ && world.field.clearance(s_.pos) < lim_.radius + 0.05);
  s_.heading = std::remainder(h1, 2 * 3.141592653589793);
  touching_.resize(people.size(), 0);
  for (std::size_t i = 0; i < people.size(); ++i) {
    bool touch = length(people[i].pos - s_.pos) < lim_.radius + people[i].radius;
    if (touch && !touching_[i]) {
      ++people_hits_;
      Vec2 n = people[i].pos - s_.pos;
      double d = length(n);
      Vec2 vel{s_.v * std::cos(s_.heading), s_.v * std::sin(s_.heading)};
      if (d > 1e-9 && dot(vel, n) / d > kApproach) ++people_hits_robot_;
    }
    touching_[i] = touch;
  }
}

}  // namespace norm::sim
