// The static world: walls as segments, a distance field for fast clearance
// queries, and the named topology regions the thesis hard-codes (open,
// corridor, nearing-intersection, on-intersection).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/geometry.h"

namespace norm::sim {

// The values of the perception schema's `topology` enum (std.perception).
enum class Topology : std::uint8_t { Open, Corridor, NearingIntersection, OnIntersection };
const char* topology_name(Topology t);
std::optional<Topology> topology_from_name(std::string_view name);

struct Region {
  std::string name;
  Topology topology = Topology::Open;
  Polygon polygon;  // simple (checked when a scenario is read)
};

struct DistanceFieldConfig {
  double resolution = 0.05;   // m per cell
  double margin = 2.0;        // m added around the walls' bounding box
  double max_distance = 3.0;  // m: clearances beyond are reported as this
};

// Distance to the nearest wall, sampled on a grid and interpolated
// bilinearly. Exact at the cell corners (to float precision); off the grid
// the exact distance is computed from the segments.
class DistanceField {
 public:
  DistanceField() = default;
  DistanceField(const std::vector<Segment>& walls, const DistanceFieldConfig& cfg = {});

  double clearance(Vec2 p) const;  // m, at most cfg.max_distance
  // The same interpolation in float, inline: the controller's inner loop
  // calls it for every sample and step. Off the grid: clearance().
  float clearance_f(float x, float y) const {
    float fx = (x - fox_) * inv_res_, fy = (y - foy_) * inv_res_;
    if (!(fx >= 0 && fy >= 0 && fx < fnx_ && fy < fny_))
      return static_cast<float>(clearance({static_cast<double>(x), static_cast<double>(y)}));
    long ix = static_cast<long>(fx), iy = static_cast<long>(fy);
    float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
    const float* r = d_.data() + iy * nx_ + ix;
    return (r[0] * (1 - tx) + r[1] * tx) * (1 - ty) + (r[nx_] * (1 - tx) + r[nx_ + 1] * tx) * ty;
  }
  // The direction in which clearance grows fastest (unit length; zero far
  // from every wall or exactly on the ridge between two).
  Vec2 gradient(Vec2 p) const;
  // The grid itself, for a caller that interpolates many points at once
  // (the controller): clearance_f's arithmetic over `d`, row-major, `nx` wide.
  struct Grid {
    const float* d;
    float ox, oy, inv_res, max_fx, max_fy;  // a point is on the grid when 0 <= f < max_f
    long nx;
  };
  Grid grid() const { return {d_.data(), fox_, foy_, inv_res_, fnx_, fny_, nx_}; }
  const DistanceFieldConfig& config() const { return cfg_; }
  std::size_t cells() const { return d_.size(); }

 private:
  double at(long ix, long iy) const;
  DistanceFieldConfig cfg_;
  std::vector<Segment> walls_;
  Vec2 origin_;
  Vec2 lo_, hi_;  // the walls' bounding box
  long nx_ = 0, ny_ = 0;
  std::vector<float> d_;  // row-major, nx_ * ny_ corner samples
  // float copies for clearance_f (an empty field: everything off the grid)
  float fox_ = 0, foy_ = 0, inv_res_ = 0, fnx_ = -1, fny_ = -1;
};

struct World {
  std::vector<Segment> walls;
  std::vector<Region> regions;  // the first that contains a point wins
  DistanceField field;

  // Builds the distance field (call after the walls are set).
  void finish(const DistanceFieldConfig& cfg = {});
  const Region* region_at(Vec2 p) const;
  Topology topology_at(Vec2 p) const;  // Open outside every region
  // The same, and nearing-intersection within `nearing` metres of an
  // on-intersection region (when not in one): the thesis's "nearing" as a
  // distance instead of hand-drawn regions. nearing <= 0: regions only.
  Topology topology_at(Vec2 p, double nearing) const;
  // Whether the straight line from a to b crosses a wall. Through a grid
  // of the walls (built by finish()) when the line is short, so that a
  // step's check costs the walls nearby, not all of a large map's.
  bool blocked(Vec2 a, Vec2 b) const;

 private:
  // Walls by grid cell (cell_wall_ ranges per cell, CSR), over the walls'
  // bounding box; a wall is listed in every cell its bounding box touches.
  double cell_ = 1.0;  // m
  Vec2 grid_origin_;
  long grid_nx_ = 0, grid_ny_ = 0;
  std::size_t indexed_ = 0;  // walls.size() when built: a changed list falls back to the plain scan
  std::vector<std::uint32_t> cell_start_, cell_wall_;
  void index_walls();
};

}  // namespace norm::sim
