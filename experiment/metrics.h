// The metrics of a run, as docs/metrics.md defines them: the thesis's
// Table III (distance to the person, run duration, speed-violation
// magnitude and duration, acceleration and jerk energy) and the common
// social-navigation ones (minimum distance, space intrusions, collisions,
// path length, time not moving, success).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiment/trace.h"

namespace norm::exp {

struct MetricParams {
  double top_speed = 1.0;             // m/s: a norm "applies" while it limits the speed below this
  double violation_tolerance = 0.02;  // m/s: speed above the norm's by more than this violates it
  double moving_speed = 0.05;         // m/s: slower counts as not moving
  // m: Hall's zones, measured between the bodies' edges (the robot's radius
  // and a person's taken off the centre distance), so that an intrusion
  // into the intimate zone is possible without a contact.
  double intimate = 0.45, personal = 1.2, social = 3.6;
  double robot_radius = 0.3, person_radius = 0.25;  // m: the closed loop sets them from the scenario
  double switch_before = 0.25, switch_after = 1.0;  // s: the window around a limit change (windowed jerk)
};

struct Metrics {
  double distance = 0;         // m, mean distance to the followed person
  double duration = 0;         // s, until the person arrived and the robot settled (or the timeout)
  double violation = 0;        // m/s, mean excess over the norm's speed while violating it
  double violation_peak = 0;   // m/s, largest excess
  double violation_share = 0;  // %, of the time the norm applies
  double norm_share = 0;       // %, of the run during which a norm applies
  double accel_energy = 0;     // (m/s^2)^2 s: the thesis's "energy of the signal", sum of a^2 dt over the run
  double jerk_energy = 0;      // (m/s^3)^2 s: the same of the jerk
  double accel_mean_square = 0;  // (m/s^2)^2: mean of a^2 (not the thesis's; independent of the run's length)
  double jerk_mean_square = 0;   // (m/s^3)^2
  double peak_jerk = 0;        // m/s^3
  double mean_speed = 0;       // m/s
  double min_distance = 0;     // m, to any other person
  double intimate = 0, personal = 0, social = 0;  // %, of the time another person is that close
  double collisions = 0;                          // contacts begun with walls and people
  double path_length = 0;                         // m
  double not_moving = 0;                          // %, of the run
  double success = 0;  // 1: the person arrived and the robot settled, without a collision
  double speed_change = 0;  // m/s, RMS change of the measured speed from one control cycle to the next
  double ess = 0;           // the controller's mean effective sample size (of its samples)
  double contacts_robot_moving = 0;   // contacts with people the robot drove into (of `collisions`)
  double contacts_people_moving = 0;  // contacts of people walking into the robot (of `collisions`)
  double wall_contacts = 0;           // contacts with walls (of `collisions`)
  // The decisions of the reference norms, % of the control cycles that
  // ended in each impasse kind.
  double tie_share = 0, conflict_share = 0, none_share = 0, constraint_share = 0;
  double switches = 0;          // changes of the navigator's speed limit per minute of run
  double window_jerk = 0;       // (m/s^3)^2: mean j^2 in the windows around limit changes (0: none)
  double window_jerk_energy = 0;  // (m/s^3)^2 s: the sum of j^2 dt in them
};

Metrics compute_metrics(const Trace& trace, double duration, bool settled, double collisions,
                        const MetricParams& p = {});

// The metrics by name, in table order, with their units, for the tables
// and the JSON Lines: {"distance", &Metrics::distance}, ...
struct MetricInfo {
  const char* name;
  const char* header;  // for the tables
  const char* unit;
  double Metrics::*field;
  int digits;
};
const std::vector<MetricInfo>& metric_infos();

}  // namespace norm::exp
