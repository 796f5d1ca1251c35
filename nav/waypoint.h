// Where the robot should go, from the decision's outputs: `behind` the
// followed person (follow-distance back along their heading), `in-front`
// (the thesis's "paused": ahead of them, facing them), projected to free
// space so the planner always gets a reachable goal.
#pragma once

#include <string_view>

#include "nav/planner.h"

namespace norm::nav {

enum class WaypointMode { Behind, InFront };
// "behind" / "in-front" (the values of std.perception's `waypoint` enum).
bool waypoint_mode(std::string_view name, WaypointMode& out);

struct PersonPose {
  Vec2 pos;
  Vec2 heading;  // unit vector of the way they walk (or face)
};

// The goal point: `distance` m behind (or ahead of) the person. When that
// point is not free (a wall, the inflation), the nearest free point on the
// line from the person toward it is taken; if none, the person's own
// position (the planner then snaps it). A NaN input gives the person's
// position.
Vec2 waypoint(const GlobalPlanner& planner, const PersonPose& person, WaypointMode mode, double distance);

}  // namespace norm::nav
