#include "nav/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace norm::nav {

GlobalPlanner::GlobalPlanner(const sim::World& world, PlannerConfig cfg) : cfg_(cfg) {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  if (!world.walls.empty()) {
    x0 = y0 = std::numeric_limits<double>::max();
    x1 = y1 = -x0;
    for (const sim::Segment& s : world.walls)
      for (Vec2 p : {s.a, s.b}) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  double margin = 2.0;
  origin_ = {x0 - margin, y0 - margin};
  double w = x1 - x0 + 2 * margin, h = y1 - y0 + 2 * margin;
  if (w / cfg_.resolution * (h / cfg_.resolution) > 16e6) cfg_.resolution = std::sqrt(w * h / 16e6);
  nx_ = static_cast<long>(std::ceil(w / cfg_.resolution));
  ny_ = static_cast<long>(std::ceil(h / cfg_.resolution));
  cost_.resize(static_cast<std::size_t>(nx_ * ny_));
  for (long c = 0; c < nx_ * ny_; ++c) {
    double clear = world.walls.empty() ? 1e9 : world.field.clearance(center(c));
    if (clear < cfg_.inflation()) {
      cost_[static_cast<std::size_t>(c)] = -1;
      continue;
    }
    double near = std::clamp((cfg_.comfort - clear) / (cfg_.comfort - cfg_.inflation()), 0.0, 1.0);
    cost_[static_cast<std::size_t>(c)] = static_cast<float>(1 + cfg_.clearance_weight * near);
  }
  g_.resize(cost_.size());
  parent_.resize(cost_.size());
  seen_.assign(cost_.size(), 0);
}

long GlobalPlanner::cell(Vec2 p) const {
  double fx = (p.x - origin_.x) / cfg_.resolution, fy = (p.y - origin_.y) / cfg_.resolution;
  if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_))) return -1;
  return static_cast<long>(fy) * nx_ + static_cast<long>(fx);
}

Vec2 GlobalPlanner::center(long c) const {
  return {origin_.x + (static_cast<double>(c % nx_) + 0.5) * cfg_.resolution,
          origin_.y + (static_cast<double>(c / nx_) + 0.5) * cfg_.resolution};
}

bool GlobalPlanner::free(Vec2 p) const {
  long c = cell(p);
  return c >= 0 && cost_[static_cast<std::size_t>(c)] >= 0;
}

// The nearest free cell within `snap` metres (ring by ring), or -1.
long GlobalPlanner::snap_to_free(Vec2 p) const {
  long c = cell(p);
  if (c < 0) return -1;
  if (cost_[static_cast<std::size_t>(c)] >= 0) return c;
  long cx = c % nx_, cy = c / nx_, rings = static_cast<long>(std::ceil(cfg_.snap / cfg_.resolution));
  long best = -1;
  double best_d = 1e18;
  for (long r = 1; r <= rings && best < 0; ++r)
    for (long y = cy - r; y <= cy + r; ++y)
      for (long x = cx - r; x <= cx + r; ++x) {
        if (std::max(std::labs(x - cx), std::labs(y - cy)) != r || x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        long k = y * nx_ + x;
        if (cost_[static_cast<std::size_t>(k)] < 0) continue;
        double d = sim::norm2(center(k) - p);
        if (d < best_d) best_d = d, best = k;
      }
  return best;
}

Plan GlobalPlanner::plan(Vec2 from, Vec2 to, const std::vector<sim::Body>& people) {
  Plan out;
  auto text = [](Vec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
    return std::string(buf);
  };
  if (!std::isfinite(from.x) || !std::isfinite(from.y)) return out.error = "the start is not a number", out;
  if (!std::isfinite(to.x) || !std::isfinite(to.y)) return out.error = "the goal is not a number", out;
  long s = snap_to_free(from), g = snap_to_free(to);
  if (s < 0) return out.error = "the start " + text(from) + " is in a wall or off the map", out;
  if (g < 0) return out.error = "the goal " + text(to) + " is in a wall or off the map", out;
  if (++stamp_ == 0) std::fill(seen_.begin(), seen_.end(), 0), stamp_ = 1;
  Vec2 gc = center(g);
  auto h = [&](long c) {  // octile distance in cells: admissible (every cell costs at least 1)
    Vec2 d = center(c) - gc;
    double dx = std::fabs(d.x) / cfg_.resolution, dy = std::fabs(d.y) / cfg_.resolution;
    return static_cast<float>(std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
  };
  heap_.clear();
  seen_[static_cast<std::size_t>(s)] = stamp_;
  g_[static_cast<std::size_t>(s)] = 0;
  parent_[static_cast<std::size_t>(s)] = -1;
  heap_.push_back({-h(s), s});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool reached = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end());
    auto [negf, c] = heap_.back();
    heap_.pop_back();
    float gc_cost = g_[static_cast<std::size_t>(c)];
    if (-negf > gc_cost + h(c) + 1e-3f) continue;  // a stale entry
    if (c == g) {
      reached = true;
      break;
    }
    long cx = c % nx_, cy = c / nx_;
    for (int k = 0; k < 8; ++k) {
      long x = cx + dx[k], y = cy + dy[k];
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      long n = y * nx_ + x;
      float cn = cost_[static_cast<std::size_t>(n)];
      if (cn < 0) continue;
      if (!people.empty()) {
        Vec2 q = center(n);
        bool blocked = false;
        for (const sim::Body& b : people) {
          double d = sim::length(q - b.pos) - b.radius;
          if (d < cfg_.person_clearance() && sim::length(center(g) - b.pos) > b.radius + cfg_.person_clearance()) {
            blocked = true;  // (unless the goal itself is by the person: then it must be reachable)
            break;
          }
          if (d < cfg_.person_comfort)
            cn += static_cast<float>(cfg_.person_weight * (cfg_.person_comfort - d) / (cfg_.person_comfort - cfg_.person_clearance()));
        }
        if (blocked) continue;
      }
      if (k >= 4 && (cost_[static_cast<std::size_t>(cy * nx_ + x)] < 0 || cost_[static_cast<std::size_t>(y * nx_ + cx)] < 0))
        continue;  // no corner cutting past a blocked cell
      float step = (k >= 4 ? 1.41421356f : 1.0f) * cn;
      float ng = gc_cost + step;
      std::size_t ni = static_cast<std::size_t>(n);
      if (seen_[ni] == stamp_ && g_[ni] <= ng) continue;
      seen_[ni] = stamp_;
      g_[ni] = ng;
      parent_[ni] = c;
      heap_.push_back({-(ng + h(n)), n});
      std::push_heap(heap_.begin(), heap_.end());
    }
  }
  if (!reached) return out.error = "the goal " + text(to) + " is unreachable from " + text(from), out;
  for (long c = g; c >= 0; c = parent_[static_cast<std::size_t>(c)]) out.path.push_back(center(c));
  std::reverse(out.path.begin(), out.path.end());
  // Drop points on a straight line (same step direction).
  std::vector<Vec2> simple;
  for (std::size_t i = 0; i < out.path.size(); ++i) {
    if (simple.size() >= 2) {
      Vec2 a = simple[simple.size() - 2], b = simple.back(), p = out.path[i];
      if (std::fabs(sim::cross(b - a, p - b)) < 1e-9 && sim::dot(b - a, p - b) > 0) simple.back() = p;
      else simple.push_back(p);
    } else {
      simple.push_back(out.path[i]);
    }
  }
  out.path.swap(simple);
  for (std::size_t i = 1; i < out.path.size(); ++i) out.length += sim::length(out.path[i] - out.path[i - 1]);
  out.found = true;
  return out;
}

}  // namespace norm::nav
