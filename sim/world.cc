#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace norm::sim {

const char* topology_name(Topology t) {
  switch (t) {
    case Topology::Open: return "open";
    case Topology::Corridor: return "corridor";
    case Topology::NearingIntersection: return "nearing-intersection";
    case Topology::OnIntersection: return "on-intersection";
  }
  return "?";
}

std::optional<Topology> topology_from_name(std::string_view name) {
  for (Topology t : {Topology::Open, Topology::Corridor, Topology::NearingIntersection, Topology::OnIntersection})
    if (name == topology_name(t)) return t;
  return std::nullopt;
}

DistanceField::DistanceField(const std::vector<Segment>& walls, const DistanceFieldConfig& cfg)
    : cfg_(cfg), walls_(walls) {
  if (walls.empty()) return;
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Segment& s : walls)
    for (Vec2 p : {s.a, s.b}) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  origin_ = {x0 - cfg.margin, y0 - cfg.margin};
  lo_ = {x0, y0}, hi_ = {x1, y1};
  // A huge map gets coarser cells rather than gigabytes: at most 16 M cells.
  double w = x1 - x0 + 2 * cfg.margin, h = y1 - y0 + 2 * cfg.margin;
  const double max_cells = 16e6;
  if (!(w / cfg_.resolution * (h / cfg_.resolution) <= max_cells)) cfg_.resolution = std::sqrt(w * h / max_cells);
  // Building updates every cell within max_distance of each wall: a map of
  // very many walls gets coarser cells too, so that the build stays near
  // max_updates cell updates (seconds, not minutes, for 100 k walls). The
  // maps of the scenarios (tens to thousands of walls) keep their 5 cm.
  const double max_updates = 4e8;
  auto updates = [&](double res) {
    double n = 0;
    for (const Segment& s : walls)
      n += ((std::fabs(s.a.x - s.b.x) + 2 * cfg.max_distance) / res + 2) *
           ((std::fabs(s.a.y - s.b.y) + 2 * cfg.max_distance) / res + 2);
    return n;
  };
  for (int k = 0; k < 8; ++k) {
    double u = updates(cfg_.resolution);
    if (!(u > max_updates)) break;
    cfg_.resolution *= 1.05 * std::sqrt(u / max_updates);
  }
  nx_ = static_cast<long>(std::ceil(w / cfg_.resolution)) + 1;
  ny_ = static_cast<long>(std::ceil(h / cfg_.resolution)) + 1;
  d_.assign(static_cast<std::size_t>(nx_ * ny_), static_cast<float>(cfg.max_distance));
  // Each segment updates only the cells within max_distance of it.
  for (const Segment& s : walls) {
    double sx0 = std::min(s.a.x, s.b.x) - cfg.max_distance, sx1 = std::max(s.a.x, s.b.x) + cfg.max_distance;
    double sy0 = std::min(s.a.y, s.b.y) - cfg.max_distance, sy1 = std::max(s.a.y, s.b.y) + cfg.max_distance;
    long ix0 = std::max(0L, static_cast<long>(std::floor((sx0 - origin_.x) / cfg_.resolution)));
    long ix1 = std::min(nx_ - 1, static_cast<long>(std::ceil((sx1 - origin_.x) / cfg_.resolution)));
    long iy0 = std::max(0L, static_cast<long>(std::floor((sy0 - origin_.y) / cfg_.resolution)));
    long iy1 = std::min(ny_ - 1, static_cast<long>(std::ceil((sy1 - origin_.y) / cfg_.resolution)));
    for (long iy = iy0; iy <= iy1; ++iy)
      for (long ix = ix0; ix <= ix1; ++ix) {
        Vec2 p{origin_.x + static_cast<double>(ix) * cfg_.resolution, origin_.y + static_cast<double>(iy) * cfg_.resolution};
        float& cell = d_[static_cast<std::size_t>(iy * nx_ + ix)];
        cell = std::min(cell, static_cast<float>(std::min(distance(s, p), cfg.max_distance)));
      }
  }
  fox_ = static_cast<float>(origin_.x);
  foy_ = static_cast<float>(origin_.y);
  inv_res_ = static_cast<float>(1 / cfg_.resolution);
  fnx_ = static_cast<float>(nx_ - 1);
  fny_ = static_cast<float>(ny_ - 1);
}

double DistanceField::at(long ix, long iy) const { return d_[static_cast<std::size_t>(iy * nx_ + ix)]; }

double DistanceField::clearance(Vec2 p) const {
  if (walls_.empty()) return cfg_.max_distance;
  double fx = (p.x - origin_.x) / cfg_.resolution, fy = (p.y - origin_.y) / cfg_.resolution;
  if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(nx_ - 1) && fy < static_cast<double>(ny_ - 1))) {
    // Off the grid (or NaN): exact. Farther than max_distance from the
    // walls' bounding box, no wall can be nearer; so only the band just
    // off the grid scans the walls.
    double dx = std::max({lo_.x - p.x, 0.0, p.x - hi_.x}), dy = std::max({lo_.y - p.y, 0.0, p.y - hi_.y});
    if (dx * dx + dy * dy >= cfg_.max_distance * cfg_.max_distance) return cfg_.max_distance;
    double best = cfg_.max_distance;
    for (const Segment& s : walls_) best = std::min(best, distance(s, p));
    return best;
  }
  long ix = static_cast<long>(fx), iy = static_cast<long>(fy);
  double tx = fx - static_cast<double>(ix), ty = fy - static_cast<double>(iy);
  double a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

Vec2 DistanceField::gradient(Vec2 p) const {
  double h = cfg_.resolution;
  Vec2 g{(clearance({p.x + h, p.y}) - clearance({p.x - h, p.y})) / (2 * h),
         (clearance({p.x, p.y + h}) - clearance({p.x, p.y - h})) / (2 * h)};
  double len = length(g);
  return len > 1e-9 ? g * (1 / len) : Vec2{};
}

void World::finish(const DistanceFieldConfig& cfg) {
  field = DistanceField(walls, cfg);
  index_walls();
}

void World::index_walls() {
  indexed_ = 0;
  cell_start_.clear(), cell_wall_.clear();
  if (walls.empty()) return;
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Segment& s : walls)
    for (Vec2 p : {s.a, s.b}) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return;
  // about as many cells as walls, at least 1 m, so that the grid stays small on any map
  cell_ = std::max(1.0, std::sqrt((x1 - x0 + 1) * (y1 - y0 + 1) / static_cast<double>(walls.size())));
  grid_origin_ = {x0, y0};
  grid_nx_ = static_cast<long>((x1 - x0) / cell_) + 1;
  grid_ny_ = static_cast<long>((y1 - y0) / cell_) + 1;
  auto range = [&](const Segment& s, long& cx0, long& cy0, long& cx1, long& cy1) {
    cx0 = static_cast<long>((std::min(s.a.x, s.b.x) - x0) / cell_), cx1 = static_cast<long>((std::max(s.a.x, s.b.x) - x0) / cell_);
    cy0 = static_cast<long>((std::min(s.a.y, s.b.y) - y0) / cell_), cy1 = static_cast<long>((std::max(s.a.y, s.b.y) - y0) / cell_);
  };
  cell_start_.assign(static_cast<std::size_t>(grid_nx_ * grid_ny_ + 1), 0);
  for (const Segment& s : walls) {
    long cx0, cy0, cx1, cy1;
    range(s, cx0, cy0, cx1, cy1);
    for (long y = cy0; y <= cy1; ++y)
      for (long x = cx0; x <= cx1; ++x) ++cell_start_[static_cast<std::size_t>(y * grid_nx_ + x) + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_wall_.assign(cell_start_.back(), 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < walls.size(); ++i) {
    long cx0, cy0, cx1, cy1;
    range(walls[i], cx0, cy0, cx1, cy1);
    for (long y = cy0; y <= cy1; ++y)
      for (long x = cx0; x <= cx1; ++x) cell_wall_[fill[static_cast<std::size_t>(y * grid_nx_ + x)]++] = i;
  }
  indexed_ = walls.size();
}

const Region* World::region_at(Vec2 p) const {
  for (const Region& r : regions)
    if (contains(r.polygon, p)) return &r;
  return nullptr;
}

Topology World::topology_at(Vec2 p) const {
  const Region* r = region_at(p);
  return r ? r->topology : Topology::Open;
}

Topology World::topology_at(Vec2 p, double nearing) const {
  Topology t = topology_at(p);
  if (nearing <= 0 || t == Topology::OnIntersection) return t;
  for (const Region& r : regions) {
    if (r.topology != Topology::OnIntersection) continue;
    for (std::size_t i = 0; i < r.polygon.size(); ++i)
      if (distance(Segment{r.polygon[i], r.polygon[(i + 1) % r.polygon.size()]}, p) <= nearing)
        return Topology::NearingIntersection;
  }
  return t;
}

bool World::blocked(Vec2 a, Vec2 b) const {
  const Segment ab{a, b};
  if (indexed_ == walls.size() && indexed_ > 0 && std::isfinite(a.x + a.y + b.x + b.y)) {
    // The cells of the line's bounding box, clipped to the grid (no wall lies outside it).
    double fx0 = (std::min(a.x, b.x) - grid_origin_.x) / cell_, fx1 = (std::max(a.x, b.x) - grid_origin_.x) / cell_;
    double fy0 = (std::min(a.y, b.y) - grid_origin_.y) / cell_, fy1 = (std::max(a.y, b.y) - grid_origin_.y) / cell_;
    if (fx1 < 0 || fy1 < 0 || fx0 >= static_cast<double>(grid_nx_) || fy0 >= static_cast<double>(grid_ny_)) return false;
    long cx0 = std::max(0L, static_cast<long>(fx0)), cx1 = std::min(grid_nx_ - 1, static_cast<long>(fx1));
    long cy0 = std::max(0L, static_cast<long>(fy0)), cy1 = std::min(grid_ny_ - 1, static_cast<long>(fy1));
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) <= static_cast<long>(walls.size())) {
      for (long y = cy0; y <= cy1; ++y)
        for (long x = cx0; x <= cx1; ++x) {
          std::size_t c = static_cast<std::size_t>(y * grid_nx_ + x);
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
            if (intersects(walls[cell_wall_[k]], ab)) return true;
        }
      return false;
    }
  }
  for (const Segment& s : walls)
    if (intersects(s, ab)) return true;
  return false;
}

}  // namespace norm::sim
