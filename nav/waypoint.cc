#include "nav/waypoint.h"

#include <cmath>

namespace norm::nav {

bool waypoint_mode(std::string_view name, WaypointMode& out) {
  if (name == "behind") return out = WaypointMode::Behind, true;
  if (name == "in-front") return out = WaypointMode::InFront, true;
  return false;
}

Vec2 waypoint(const GlobalPlanner& planner, const PersonPose& person, WaypointMode mode, double distance) {
  Vec2 h = person.heading;
  double len = sim::length(h);
  if (!std::isfinite(len) || len < 1e-9 || !std::isfinite(distance) || distance < 0) return person.pos;
  h = h * (1 / len);
  Vec2 dir = mode == WaypointMode::Behind ? h * -1.0 : h;
  // From the wanted point back toward the person, the first free point.
  for (double d = distance; d > 0; d -= 0.05) {
    Vec2 p = person.pos + dir * d;
    if (planner.free(p)) return p;
  }
  return person.pos;
}

}  // namespace norm::nav
