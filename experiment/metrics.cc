#include "experiment/metrics.h"

#include <algorithm>
#include <cmath>

#include "norm/agent.h"

namespace norm::exp {

namespace {

// Limit changes, and the jerk in the windows around them: from
// switch_before before each change to switch_after after it (overlapping
// windows count once). Leaves the count of changes in m.switches.
void switch_windows(const std::vector<Sample>& s, const MetricParams& p, Metrics& m) {
  std::vector<double> at;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].limit != s[k - 1].limit) at.push_back(s[k].t);
  m.switches = static_cast<double>(at.size());
  if (at.empty() || s.size() < 3) return;
  double sum = 0;
  std::size_t count = 0, next = 0;
  for (std::size_t k = 2; k < s.size(); ++k) {
    double t = s[k].t;
    while (next < at.size() && at[next] + p.switch_after < t) ++next;
    if (next == at.size() || at[next] - p.switch_before > t) continue;
    double dt = s[k].t - s[k - 1].t, dt0 = s[k - 1].t - s[k - 2].t;
    double j = ((s[k].v - s[k - 1].v) / dt - (s[k - 1].v - s[k - 2].v) / dt0) / dt;
    sum += j * j;
    ++count;
    m.window_jerk_energy += j * j * dt;
  }
  m.window_jerk = count ? sum / static_cast<double>(count) : 0;
}

}  // namespace

Metrics compute_metrics(const Trace& trace, double duration, bool settled, double collisions,
                        const MetricParams& p) {
  Metrics m;
  const std::vector<Sample>& s = trace.samples;
  m.duration = duration;
  m.collisions = collisions;
  m.success = settled && collisions == 0 ? 1 : 0;
  if (s.empty()) return m;
  std::size_t n = s.size(), applies = 0, violates = 0, still = 0;
  std::size_t intimate = 0, personal = 0, social = 0;
  std::size_t outcomes[6] = {};
  const double bodies = p.robot_radius + p.person_radius;
  double excess_sum = 0, dist_sum = 0, speed_sum = 0, a2 = 0, j2 = 0, prev_a = 0, dv2 = 0, ess = 0;
  m.min_distance = 1e9;
  for (std::size_t k = 0; k < n; ++k) {
    const Sample& q = s[k];
    dist_sum += q.target_distance;
    ess += q.ess;
    double speed = std::fabs(q.v);
    speed_sum += speed;
    if (speed < p.moving_speed) ++still;
    m.min_distance = std::min(m.min_distance, q.nearest);
    intimate += q.nearest - bodies < p.intimate;
    personal += q.nearest - bodies < p.personal;
    social += q.nearest - bodies < p.social;
    ++outcomes[std::min<std::size_t>(q.outcome, 5)];
    if (q.norm_limit < p.top_speed - 1e-9) {
      ++applies;
      double excess = speed - q.norm_limit;
      if (excess > p.violation_tolerance) {
        ++violates;
        excess_sum += excess;
        m.violation_peak = std::max(m.violation_peak, excess);
      }
    }
    if (k > 0) {
      double dt = q.t - s[k - 1].t;
      m.path_length += std::hypot(q.x - s[k - 1].x, q.y - s[k - 1].y);
      // Differences of the measured speed: acceleration from the second
      // sample on, jerk from the third (the first has no previous acceleration).
      double a = (q.v - s[k - 1].v) / dt;
      dv2 += (q.v - s[k - 1].v) * (q.v - s[k - 1].v);
      a2 += a * a;
      if (k > 1) {
        double j = (a - prev_a) / dt;
        j2 += j * j;
        m.peak_jerk = std::max(m.peak_jerk, std::fabs(j));
      }
      prev_a = a;
    }
  }
  double dn = static_cast<double>(n);
  double dt = n > 1 ? (s.back().t - s.front().t) / (dn - 1) : 0;
  m.distance = dist_sum / dn;
  m.mean_speed = speed_sum / dn;
  m.not_moving = 100.0 * static_cast<double>(still) / dn;
  m.intimate = 100.0 * static_cast<double>(intimate) / dn;
  m.personal = 100.0 * static_cast<double>(personal) / dn;
  m.social = 100.0 * static_cast<double>(social) / dn;
  m.norm_share = 100.0 * static_cast<double>(applies) / dn;
  m.violation_share =
      applies ? 100.0 * static_cast<double>(violates) / static_cast<double>(applies) : 0;
  m.violation = violates ? excess_sum / static_cast<double>(violates) : 0;
  m.ess = ess / dn;
  if (n > 1) m.speed_change = std::sqrt(dv2 / (dn - 1));
  if (n > 1) m.accel_mean_square = a2 / (dn - 1), m.accel_energy = a2 * dt;
  if (n > 2) m.jerk_mean_square = j2 / (dn - 2), m.jerk_energy = j2 * dt;
  auto share = [&](rt::OutcomeKind k) { return 100.0 * static_cast<double>(outcomes[static_cast<int>(k)]) / dn; };
  m.tie_share = share(rt::OutcomeKind::Tie);
  m.conflict_share = share(rt::OutcomeKind::Conflict);
  m.none_share = share(rt::OutcomeKind::None);
  m.constraint_share = share(rt::OutcomeKind::ConstraintFailure);
  switch_windows(s, p, m);
  if (n > 1) m.switches /= dn * dt / 60;
  if (m.min_distance >= 1e9) m.min_distance = 0;  // nobody else in the scenario
  return m;
}

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> infos = {
      {"distance", "distance to target", "m", &Metrics::distance, 2},
      {"duration", "duration run", "s", &Metrics::duration, 1},
      {"violation", "speed violation", "m/s", &Metrics::violation, 3},
      {"violation_peak", "violation peak", "m/s", &Metrics::violation_peak, 3},
      {"violation_share", "duration violation", "%", &Metrics::violation_share, 1},
      {"accel_energy", "acceleration energy", "(m/s²)² s", &Metrics::accel_energy, 3},
      {"jerk_energy", "jerk energy", "(m/s³)² s", &Metrics::jerk_energy, 2},
      {"accel_mean_square", "mean squared acceleration", "(m/s²)²", &Metrics::accel_mean_square, 4},
      {"jerk_mean_square", "mean squared jerk", "(m/s³)²", &Metrics::jerk_mean_square, 3},
      {"peak_jerk", "peak jerk", "m/s³", &Metrics::peak_jerk, 2},
      {"mean_speed", "mean speed", "m/s", &Metrics::mean_speed, 3},
      {"norm_share", "norm applies", "%", &Metrics::norm_share, 1},
      {"min_distance", "minimum distance", "m", &Metrics::min_distance, 2},
      {"intimate", "intimate intrusion", "%", &Metrics::intimate, 1},
      {"personal", "personal intrusion", "%", &Metrics::personal, 1},
      {"social", "social intrusion", "%", &Metrics::social, 1},
      {"collisions", "collisions", "", &Metrics::collisions, 1},
      {"path_length", "path length", "m", &Metrics::path_length, 1},
      {"not_moving", "time not moving", "%", &Metrics::not_moving, 1},
      {"success", "success", "", &Metrics::success, 2},
      {"speed_change", "speed change per cycle (RMS)", "m/s", &Metrics::speed_change, 4},
      {"ess", "effective sample size", "", &Metrics::ess, 0},
      {"contacts_robot_moving", "contacts, robot moving toward the person", "", &Metrics::contacts_robot_moving, 1},
      {"contacts_people_moving", "contacts, person walking into the robot", "", &Metrics::contacts_people_moving, 1},
      {"wall_contacts", "wall contacts", "", &Metrics::wall_contacts, 1},
      {"tie_share", "tie impasses", "%", &Metrics::tie_share, 1},
      {"conflict_share", "conflict impasses", "%", &Metrics::conflict_share, 1},
      {"none_share", "no-change impasses", "%", &Metrics::none_share, 1},
      {"constraint_share", "constraint failures", "%", &Metrics::constraint_share, 1},
      {"switches", "limit switches", "/min", &Metrics::switches, 1},
      {"window_jerk", "jerk around switches", "(m/s³)²", &Metrics::window_jerk, 2},
      {"window_jerk_energy", "jerk energy around switches", "(m/s³)² s", &Metrics::window_jerk_energy, 2},
  };
  return infos;
}

}  // namespace norm::exp
