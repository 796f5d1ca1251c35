#include "experiment/metrics.h"

#include <algorithm>
#include <cmath>

namespace norm::exp {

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
    intimate += q.nearest < p.intimate;
    personal += q.nearest < p.personal;
    social += q.nearest < p.social;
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
  if (n > 1) m.accel_energy = a2 / (dn - 1), m.accel_integral = a2 * dt;
  if (n > 2) m.jerk_energy = j2 / (dn - 2), m.jerk_integral = j2 * dt;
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
      {"accel_energy", "acceleration energy", "(m/s2)2", &Metrics::accel_energy, 4},
      {"jerk_energy", "jerk energy", "(m/s3)2", &Metrics::jerk_energy, 3},
      {"accel_integral", "acceleration energy integral", "(m/s2)2 s", &Metrics::accel_integral, 3},
      {"jerk_integral", "jerk energy integral", "(m/s3)2 s", &Metrics::jerk_integral, 1},
      {"peak_jerk", "peak jerk", "m/s3", &Metrics::peak_jerk, 2},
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
  };
  return infos;
}

}  // namespace norm::exp
