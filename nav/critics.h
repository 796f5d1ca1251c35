// The MPPI critics: each a small scorer that adds its cost to every sample
// of a block of rolled-out trajectories. These are the functions the
// controller runs (nav/mppi.cc calls each of them per block of samples);
// nav/critics_test.cc tests each alone against costs computed by hand.
//
// They are plain loops over float arrays, one time step of all samples at
// a time, so that the compiler vectorizes them for whatever instruction set
// the controller's kernel is compiled for (nav/mppi.cc compiles it twice
// and picks one at run time). Distances in metres, speeds in m/s, time in s.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "sim/geometry.h"
#include "sim/world.h"

#if defined(__GNUC__)
#define NORM_CRITIC inline __attribute__((always_inline))
#else
#define NORM_CRITIC inline
#endif

namespace norm::nav {

using sim::Vec2;

// The critics' weights and shapes. A cost is compared with the softmax
// temperature (MppiConfig::temperature): two samples whose costs differ by
// one temperature weigh e times apart.
struct CriticParams {
  // Goal: the target point ahead on the path (see carrot()).
  double goal = 6.0;             // per m from the target at the trajectory's end
  double lookahead_speed = 1.0;  // m/s: the target is this speed times the horizon ahead on the path
  // Path: the distance to the global plan.
  double path = 4.0;        // per m from the path, averaged over the trajectory
  int path_stride = 8;      // scored every this many steps (the path bends slowly)
  int path_points = 24;     // at most this many points of the plan near the robot
  // Walls (through the distance field).
  double obstacle = 16.0;        // per m inside `obstacle_margin`, averaged over the trajectory
  double obstacle_margin = 0.4;  // m beyond the robot's radius where walls start to cost
  int wall_stride = 2;           // scored every this many steps (0.1 s: 10 cm at 1 m/s)
  double collision = 1e4;        // a trajectory that touches a wall or a person
  // People: an asymmetric Gaussian of personal space around where each
  // person will be (constant velocity), stretched ahead of a walking one.
  double social = 8.0;        // at the centre of a person's personal space, averaged over the trajectory
  double social_front = 1.2;  // m: sigma ahead of a standing person ...
  double social_front_per_speed = 0.8;  // ... plus this many m per m/s they walk
  double social_rear = 0.5;   // m: sigma behind
  double social_side = 0.5;   // m: sigma to the sides
  double social_cutoff = 12;  // exponents beyond this cost nothing (e^-12 of the weight)
  int people_stride = 4;      // the Gaussian every this many steps (0.2 s: it is 0.5 m wide or more)
  int contact_stride = 2;     // contacts every this many steps (0.1 s: 10 cm at 1 m/s)
  double predict_for = 2.8;   // s: people are rolled forward this long at constant velocity, then held
  double contact_margin = 0.05;  // m: nearer a person than the two radii plus this is a collision
  // Motion.
  double forward = 4.0;       // per m/s of reversing, per second
  double speed_limit = 40.0;  // per (m/s)^2 above the admissible speed, per second
  // Acceleration (norm's own): the forward speed's mean acceleration over
  // each `accel_stride` steps, squared: a plan that changes speed gently
  // beats one that lurches (see acceleration_critic).
  double accel = 30.0;        // per (m/s^2)^2, per second
  int accel_stride = 8;       // steps (0.4 s) a change is measured over
  double path_angle = 1.6;    // per rad between the final heading and the way to the target ...
  double path_angle_from = 0.785;  // ... when the robot now faces more than this (rad) away from it
  double goal_angle = 1.2;         // per rad between the final heading and the goal's heading ...
  double goal_angle_within = 1.0;  // ... when the robot is this close (m) to the goal
};

// A block of rolled-out trajectories: `n` samples over `steps` steps, step
// t of sample k at [t * stride + k] (the batches are column-major), each
// point the pose after that step's control (time (t + 1) dt).
struct Trajectories {
  const float* x = nullptr;  // m
  const float* y = nullptr;  // m
  const float* v = nullptr;  // m/s, the speed the base reaches
  const float* end_c = nullptr;  // cos of the final heading, [k]
  const float* end_s = nullptr;  // sin of the final heading, [k]
  int n = 0, steps = 0;
  long stride = 0;   // of x and y
  float dt = 0.05f;  // s per step
  long vstride = 0;  // of v
  float v0 = 0;      // m/s, the base's speed at the start
  const float* X(int t) const { return x + t * stride; }
  const float* Y(int t) const { return y + t * stride; }
  const float* V(int t) const { return v + t * vstride; }
};

// A person as the critics see them.
struct PersonTrack {
  Vec2 pos, vel;  // m, m/s
  double radius = 0.25;  // m
};

namespace detail {
// e^-e for e in [0, 80] (and e^-80 beyond): 2^z = 2^k 2^f, k = z rounded
// (by adding and taking away 1.5 * 2^23), f in [-0.5, 0.5], 2^f by its
// Taylor polynomial of degree 6. Relative error under 1e-5 (the float
// product e * log2(e)); exact at e = 0. Written so that it vectorizes, as
// libm's expf does not; the cap keeps results clear of subnormal floats,
// whose arithmetic is a hundred times slower.
NORM_CRITIC float exp_neg(float e) {
  float z = std::min(e, 80.0f) * -1.44269504f;  // log2 of the result, in [-115.5, 0]
  float k = (z + 12582912.0f) - 12582912.0f;    // z rounded to an integer
  float f = z - k;
  float p = 1.5403530e-4f;
  p = p * f + 1.3333558e-3f;
  p = p * f + 9.6181291e-3f;
  p = p * f + 5.5504109e-2f;
  p = p * f + 2.4022651e-1f;
  p = p * f + 6.9314718e-1f;
  p = p * f + 1.0f;
  std::int32_t bits = (static_cast<std::int32_t>(k) + 127) << 23;  // 2^k
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

// acos(x) for x in [-1, 1]: sqrt(1 - |x|) times a polynomial of degree 7
// in |x| (Abramowitz and Stegun 4.4.46, absolute error under 2e-8 in exact
// arithmetic), reflected about pi/2 for x < 0. Written so that it
// vectorizes, as libm's acosf does not.
NORM_CRITIC float acos_f(float x) {
  float a = std::min(std::fabs(x), 1.0f);
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  float r = std::sqrt(1 - a) * p;
  return x < 0 ? 3.14159265f - r : r;
}

// Eight floats as one value (GCC's vector extension): each function that
// inlines it compiles it for its own instruction set (two SSE registers,
// or one AVX register). For the reductions below, which the compiler does
// not vectorize from plain loops: a float min, max or sum has an order.
#if defined(__GNUC__)
typedef float f8 __attribute__((vector_size(32)));
// (loaded through a reference: a vector returned by value would change the
// calling convention between the clones, which GCC warns of)
NORM_CRITIC void load8(f8& v, const float* p) { std::memcpy(&v, p, sizeof v); }
#endif

// The bounding box of n points: {x min, y min, x max, y max}, eight lanes
// at a time.
NORM_CRITIC void bounds(const float* X, const float* Y, int n, float* out) {
  float lo_x = X[0], lo_y = Y[0], hi_x = X[0], hi_y = Y[0];
  int k = 0;
#if defined(__GNUC__)
  if (n >= 8) {
    f8 lx, ly, x, y;
    load8(lx, X), load8(ly, Y);
    f8 hx = lx, hy = ly;
    for (k = 8; k + 8 <= n; k += 8) {
      load8(x, X + k), load8(y, Y + k);
      lx = x < lx ? x : lx, hx = x > hx ? x : hx, ly = y < ly ? y : ly, hy = y > hy ? y : hy;
    }
    for (int j = 0; j < 8; ++j)
      lo_x = std::min(lo_x, lx[j]), hi_x = std::max(hi_x, hx[j]), lo_y = std::min(lo_y, ly[j]), hi_y = std::max(hi_y, hy[j]);
  }
#endif
  for (; k < n; ++k)
    lo_x = std::min(lo_x, X[k]), hi_x = std::max(hi_x, X[k]), lo_y = std::min(lo_y, Y[k]), hi_y = std::max(hi_y, Y[k]);
  out[0] = lo_x, out[1] = lo_y, out[2] = hi_x, out[3] = hi_y;
}
// best[k] = min(best[k], the squared distance from point k to the segment
// from (ax, ay) along (dx, dy)); inv = 1 / |(dx, dy)|^2, or 0 for a point.
NORM_CRITIC void segment_dist2_min(const float* X, const float* Y, int n, float ax, float ay, float dx, float dy,
                                   float inv, float* best) {
  for (int k = 0; k < n; ++k) {
    float rx = X[k] - ax, ry = Y[k] - ay;
    float u = std::clamp((rx * dx + ry * dy) * inv, 0.0f, 1.0f);
    float ex = rx - u * dx, ey = ry - u * dy;
    best[k] = std::min(best[k], ex * ex + ey * ey);
  }
}
}  // namespace detail

// Goal: the distance from each trajectory's end to the target, times the weight.
NORM_CRITIC void goal_critic(const Trajectories& r, Vec2 target, const CriticParams& p, float* cost) {
  const float* X = r.X(r.steps - 1);
  const float* Y = r.Y(r.steps - 1);
  const float tx = static_cast<float>(target.x), ty = static_cast<float>(target.y), w = static_cast<float>(p.goal);
  for (int k = 0; k < r.n; ++k) {
    float dx = X[k] - tx, dy = Y[k] - ty;
    cost[k] += w * std::sqrt(dx * dx + dy * dy);
  }
}

// Path: the mean distance to the plan's segments (`local`, a few points),
// sampled every `path_stride` steps (each sample stands for that many).
NORM_CRITIC void path_critic(const Trajectories& r, const std::vector<Vec2>& local, const CriticParams& p,
                             float* cost, float* scratch) {
  if (local.empty()) return;
  const int stride = std::max(1, p.path_stride);
  const float w = static_cast<float>(p.path) * static_cast<float>(stride) / static_cast<float>(r.steps);
  for (int t = stride - 1; t < r.steps; t += stride) {
    const float* X = r.X(t);
    const float* Y = r.Y(t);
    float* best = scratch;
    for (int k = 0; k < r.n; ++k) best[k] = std::numeric_limits<float>::max();
    if (local.size() == 1) {
      float ax = static_cast<float>(local[0].x), ay = static_cast<float>(local[0].y);
      for (int k = 0; k < r.n; ++k) best[k] = (X[k] - ax) * (X[k] - ax) + (Y[k] - ay) * (Y[k] - ay);
    }
    for (std::size_t j = 1; j < local.size(); ++j) {
      float ax = static_cast<float>(local[j - 1].x), ay = static_cast<float>(local[j - 1].y);
      float dx = static_cast<float>(local[j].x) - ax, dy = static_cast<float>(local[j].y) - ay;
      float len2 = dx * dx + dy * dy, inv = len2 > 0 ? 1 / len2 : 0;
      detail::segment_dist2_min(X, Y, r.n, ax, ay, dx, dy, inv, best);
    }
    for (int k = 0; k < r.n; ++k) cost[k] += w * std::sqrt(best[k]);
  }
}

// The distance field at n points (bilinear, clearance_f's arithmetic).
// When every point is on the grid (the usual case) the loop has no call
// in it and vectorizes with gathers; otherwise the points off the grid
// take the exact distance.
NORM_CRITIC void clearance_at(const sim::DistanceField& field, const float* X, const float* Y, int n, float* out) {
  const sim::DistanceField::Grid g = field.grid();
  float b[4];
  detail::bounds(X, Y, n, b);
  bool inside = (b[0] - g.ox) * g.inv_res >= 0 && (b[1] - g.oy) * g.inv_res >= 0 &&
                (b[2] - g.ox) * g.inv_res < g.max_fx && (b[3] - g.oy) * g.inv_res < g.max_fy;
  const int nx = static_cast<int>(g.nx);
  if (inside) {
    for (int k = 0; k < n; ++k) {
      float fx = (X[k] - g.ox) * g.inv_res, fy = (Y[k] - g.oy) * g.inv_res;
      int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
      float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
      int i = iy * nx + ix;
      out[k] = (g.d[i] * (1 - tx) + g.d[i + 1] * tx) * (1 - ty) + (g.d[i + nx] * (1 - tx) + g.d[i + nx + 1] * tx) * ty;
    }
    return;
  }
  for (int k = 0; k < n; ++k) out[k] = field.clearance_f(X[k], Y[k]);
}

// The walls near the robot, as the obstacle critic measures them: every
// wall that a trajectory can come within reach of this cycle, as float
// segments with their bounding boxes. On a cluttered map (more than
// `kMost` such walls) the critic reads the distance field instead.
struct NearWalls {
  static constexpr std::size_t kMost = 32;
  std::vector<float> ax, ay, dx, dy, inv;  // a, b - a, 1 / |b - a|^2 (0 for a point)
  std::vector<float> lo_x, lo_y, hi_x, hi_y;
  bool field = false;  // too many near walls: the distance field

  // The walls within `reach` metres of `at` (a trajectory's whole reach:
  // its top speed over the horizon, plus the robot's radius and the margin).
  void select(const std::vector<sim::Segment>& walls, Vec2 at, double reach) {
    for (auto* v : {&ax, &ay, &dx, &dy, &inv, &lo_x, &lo_y, &hi_x, &hi_y}) v->clear();
    field = false;
    for (const sim::Segment& w : walls) {
      if (!(sim::distance(w, at) <= reach)) continue;
      if (ax.size() == kMost) {
        field = true;
        return;
      }
      float x0 = static_cast<float>(w.a.x), y0 = static_cast<float>(w.a.y);
      float ex = static_cast<float>(w.b.x) - x0, ey = static_cast<float>(w.b.y) - y0, len2 = ex * ex + ey * ey;
      ax.push_back(x0), ay.push_back(y0), dx.push_back(ex), dy.push_back(ey), inv.push_back(len2 > 0 ? 1 / len2 : 0);
      lo_x.push_back(std::min(x0, x0 + ex)), hi_x.push_back(std::max(x0, x0 + ex));
      lo_y.push_back(std::min(y0, y0 + ey)), hi_y.push_back(std::max(y0, y0 + ey));
    }
  }
};

// The exact distance from n points to the nearest of the walls whose
// bounding box comes within `within` of the points' box (the others are
// farther than that from every point); at least `within` when none does.
// Returns whether any wall came that near.
NORM_CRITIC bool wall_distance(const NearWalls& walls, const float* X, const float* Y, int n, float within,
                               float* out) {
  float b[4];
  detail::bounds(X, Y, n, b);
  bool any = false;
  for (int k = 0; k < n; ++k) out[k] = within * within;
  for (std::size_t j = 0; j < walls.ax.size(); ++j) {
    if (walls.lo_x[j] > b[2] + within || walls.hi_x[j] < b[0] - within || walls.lo_y[j] > b[3] + within ||
        walls.hi_y[j] < b[1] - within)
      continue;
    any = true;
    detail::segment_dist2_min(X, Y, n, walls.ax[j], walls.ay[j], walls.dx[j], walls.dy[j], walls.inv[j], out);
  }
  if (any)
    for (int k = 0; k < n; ++k) out[k] = std::sqrt(out[k]);
  return any;
}

// Walls: every `wall_stride` steps, the depth inside the margin beyond the
// robot's radius, times the weight, averaged over the trajectory (each
// look stands for `wall_stride` steps); a clearance below the radius marks
// the trajectory as colliding. Between two looks the clearance changes by
// at most the distance moved (10 cm at 1 m/s), which the margin covers.
// The clearance is the exact distance to the near walls (NearWalls), and
// a look whose points are all beyond the margin of every wall costs
// nothing and is skipped; on a cluttered map it is the distance field's.
NORM_CRITIC void obstacle_critic(const Trajectories& r, const NearWalls& near, const sim::World& world, double radius,
                                 const CriticParams& p, float* cost, float* collided, float* scratch) {
  if (world.walls.empty() || (near.ax.empty() && !near.field)) return;
  const int stride = std::max(1, p.wall_stride);
  const float rad = static_cast<float>(radius), margin = static_cast<float>(p.obstacle_margin);
  const float w = static_cast<float>(p.obstacle) * static_cast<float>(stride) / static_cast<float>(r.steps);
  for (int t = stride - 1; t < r.steps; t += stride) {
    if (near.field)
      clearance_at(world.field, r.X(t), r.Y(t), r.n, scratch);
    else if (!wall_distance(near, r.X(t), r.Y(t), r.n, rad + margin, scratch))
      continue;
    for (int k = 0; k < r.n; ++k) {
      cost[k] += w * std::max(0.0f, margin - (scratch[k] - rad));
      collided[k] = std::max(collided[k], scratch[k] < rad ? 1.0f : 0.0f);
    }
  }
}

// The people as the social critic scores them, prepared once a cycle
// (the same for every block of samples): each person's frame and reach,
// the looks (steps that score the Gaussian, contacts or both) and where
// each person will be at each look (rolled forward at their velocity for
// at most `predict_for` seconds, then held).
struct PeopleLooks {
  struct Person {
    float ax, ay;           // unit vector of their walk (+x when standing)
    float fax, fay;         // |ax|, |ay|
    float inv_front, rr;    // 1 / (2 sigma_front^2); (the two radii + the margin)^2
  };
  struct Look {
    int t;
    bool gauss, touch;
  };
  std::vector<Person> people;
  std::vector<Look> looks;
  std::vector<float> bx, by;  // [person * looks.size() + look]

  void prepare(const std::vector<PersonTrack>& tracks, double radius, const CriticParams& p, int steps, float dt) {
    people.clear(), looks.clear(), bx.clear(), by.clear();
    const int stride = std::max(1, p.people_stride), cstride = std::max(1, p.contact_stride);
    for (int t = std::min(stride, cstride) - 1; t < steps; t += std::min(stride, cstride)) {
      bool gauss = (t + 1) % stride == 0, touch = (t + 1) % cstride == 0;
      if (gauss || touch) looks.push_back({t, gauss, touch});
    }
    for (const PersonTrack& b : tracks) {
      double speed = sim::length(b.vel);
      bool walking = speed > 0.05;
      float ax = walking ? static_cast<float>(b.vel.x / speed) : 1.0f, ay = walking ? static_cast<float>(b.vel.y / speed) : 0.0f;
      double front = walking ? p.social_front + p.social_front_per_speed * speed : p.social_rear;
      double reach = radius + b.radius + p.contact_margin;
      people.push_back({ax, ay, std::fabs(ax), std::fabs(ay), static_cast<float>(1 / (2 * front * front)),
                        static_cast<float>(reach * reach)});
      for (const Look& l : looks) {
        double ahead = std::min((l.t + 1) * static_cast<double>(dt), p.predict_for);
        bx.push_back(static_cast<float>(b.pos.x + b.vel.x * ahead));
        by.push_back(static_cast<float>(b.pos.y + b.vel.y * ahead));
      }
    }
  }
};

// People: at each look, each person's personal space where they will be
// then (PeopleLooks): an asymmetric Gaussian, sigma `social_front` (+
// `social_front_per_speed` per m/s) ahead of a walking person and
// `social_rear` behind and to a standing one's front, `social_side` to the
// sides; times the weight, averaged over the trajectory (a Gaussian every
// `people_stride` steps). Every `contact_stride` steps, nearer than the
// two radii plus `contact_margin` marks the trajectory as colliding. A
// look at a block of samples all of whose points lie where the Gaussian
// is cut off and no contact is possible (a bounding-box test in the
// person's frame) is skipped: it would add exactly nothing.
NORM_CRITIC void social_critic(const Trajectories& r, const PeopleLooks& pl, const CriticParams& p, float* cost,
                               float* collided) {
  if (pl.people.empty()) return;
  const int stride = std::max(1, p.people_stride);
  const float w = static_cast<float>(p.social) * static_cast<float>(stride) / static_cast<float>(r.steps);
  const float cut = static_cast<float>(p.social_cutoff);
  const float inv_side = static_cast<float>(1 / (2 * p.social_side * p.social_side));
  const float inv_rear = static_cast<float>(1 / (2 * p.social_rear * p.social_rear));
  // The block's bounding box at each look, as centre and half extents (1 mm
  // of slack covers the rounding of its projection below); on the stack
  // unless the horizon is very long.
  std::size_t nl = pl.looks.size();
  while (nl > 0 && pl.looks[nl - 1].t >= r.steps) --nl;  // prepared for a longer horizon: its looks beyond this one's
  constexpr std::size_t kStack = 64;
  float stack[4 * kStack];
  std::vector<float> heap;
  float* box = stack;
  if (nl > kStack) heap.resize(4 * nl), box = heap.data();
  for (std::size_t i = 0; i < nl; ++i) {
    float bb[4];
    detail::bounds(r.X(pl.looks[i].t), r.Y(pl.looks[i].t), r.n, bb);
    box[4 * i] = (bb[0] + bb[2]) * 0.5f, box[4 * i + 1] = (bb[1] + bb[3]) * 0.5f;
    box[4 * i + 2] = (bb[2] - bb[0]) * 0.5f + 1e-3f, box[4 * i + 3] = (bb[3] - bb[1]) * 0.5f + 1e-3f;
  }
  for (std::size_t j = 0; j < pl.people.size(); ++j) {
    const PeopleLooks::Person& q = pl.people[j];
    const float ax = q.ax, ay = q.ay, inv_front = q.inv_front, rr = q.rr;
    for (std::size_t i = 0; i < nl; ++i) {
      const float bx = pl.bx[j * pl.looks.size() + i], by = pl.by[j * pl.looks.size() + i];
      const float* c = box + 4 * i;
      // the block's box in the person's frame: its centre's coordinates
      // plus and minus the half extents projected on each axis
      float dxc = c[0] - bx, dyc = c[1] - by;
      float along = dxc * ax + dyc * ay, side = dyc * ax - dxc * ay;
      float ha = c[2] * q.fax + c[3] * q.fay, hs = c[2] * q.fay + c[3] * q.fax;
      float a0 = along - ha, a1 = along + ha, s0 = side - hs, s1 = side + hs;
      float an = a0 > 0 ? a0 : (a1 < 0 ? a1 : 0.0f), sn = s0 > 0 ? s0 : (s1 < 0 ? s1 : 0.0f);
      float e_low = (an > 0 ? an * an * inv_front : an * an * inv_rear) + sn * sn * inv_side;
      float d_low = an * an + sn * sn;  // a lower bound of the squared distance
      bool gauss = pl.looks[i].gauss && e_low <= cut, touch = pl.looks[i].touch && d_low < rr;
      if (!gauss && !touch) continue;
      const float* X = r.X(pl.looks[i].t);
      const float* Y = r.Y(pl.looks[i].t);
      auto gaussian = [&](int k, float dx, float dy) {
        float al = dx * ax + dy * ay, sd = dy * ax - dx * ay;
        float fa = std::max(al, 0.0f), ba = std::min(al, 0.0f);
        float e = fa * fa * inv_front + ba * ba * inv_rear + sd * sd * inv_side;
        cost[k] += e > cut ? 0.0f : w * detail::exp_neg(e);
      };
      if (gauss && touch)  // one pass for both
        for (int k = 0; k < r.n; ++k) {
          float dx = X[k] - bx, dy = Y[k] - by;
          gaussian(k, dx, dy);
          collided[k] = std::max(collided[k], dx * dx + dy * dy < rr ? 1.0f : 0.0f);
        }
      else if (gauss)
        for (int k = 0; k < r.n; ++k) gaussian(k, X[k] - bx, Y[k] - by);
      else
        for (int k = 0; k < r.n; ++k) {
          float dx = X[k] - bx, dy = Y[k] - by;
          collided[k] = std::max(collided[k], dx * dx + dy * dy < rr ? 1.0f : 0.0f);
        }
    }
  }
}

// A colliding trajectory (walls or people) costs `collision`.
NORM_CRITIC void collision_critic(int n, const float* collided, const CriticParams& p, float* cost) {
  const float w = static_cast<float>(p.collision);
  for (int k = 0; k < n; ++k) cost[k] += w * collided[k];
}

// Reversing costs `forward` per m/s, per second of it; going faster than
// the admissible speed costs `speed_limit` per (m/s)^2, per second.
NORM_CRITIC void motion_critic(const Trajectories& r, double admissible, const CriticParams& p, float* cost) {
  const float back = static_cast<float>(p.forward) * r.dt, over = static_cast<float>(p.speed_limit) * r.dt;
  const float adm = static_cast<float>(admissible);
  for (int t = 0; t < r.steps; ++t) {
    const float* V = r.V(t);
    for (int k = 0; k < r.n; ++k) {
      float excess = std::max(V[k] - adm, 0.0f);
      cost[k] += std::max(-V[k], 0.0f) * back + excess * excess * over;
    }
  }
}

// Acceleration: the forward speed's change over each `accel_stride` steps
// (from the base's speed now, `v0`, at the first), as a mean acceleration
// a over that time T, costs `accel` a^2 T: over a maneuver, the integral
// of the acceleration squared that the thesis's energy sums. Measured
// over 0.4 s and not every step because each sample's noise makes its
// speed a random walk: the squared steps of that walk would add a cost
// that differs from sample to sample by chance (and so shrinks the
// effective sample size), where the change over 0.4 s is mostly the plan.
NORM_CRITIC void acceleration_critic(const Trajectories& r, const CriticParams& p, float* cost) {
  const int stride = std::max(1, p.accel_stride);
  if (p.accel <= 0 || stride > r.steps) return;
  const float w = static_cast<float>(p.accel) / (r.dt * static_cast<float>(stride));  // (dv / T)^2 T = dv^2 / T
  const float* V = r.V(stride - 1);
  for (int k = 0; k < r.n; ++k) cost[k] += (V[k] - r.v0) * (V[k] - r.v0) * w;
  for (int t = 2 * stride - 1; t < r.steps; t += stride) {
    const float* P = r.V(t - stride);
    V = r.V(t);
    for (int k = 0; k < r.n; ++k) cost[k] += (V[k] - P[k]) * (V[k] - P[k]) * w;
  }
}

// Facing the way to go (Nav2's path-angle critic; the controller runs it
// while the robot faces more than `path_angle_from` away from the target):
// the angle between each final heading and the way from its end to the
// target, so turning round beats creeping backwards.
NORM_CRITIC void path_angle_critic(const Trajectories& r, Vec2 target, const CriticParams& p, float* cost) {
  const float* X = r.X(r.steps - 1);
  const float* Y = r.Y(r.steps - 1);
  const float tx = static_cast<float>(target.x), ty = static_cast<float>(target.y), w = static_cast<float>(p.path_angle);
  for (int k = 0; k < r.n; ++k) {
    float gx = tx - X[k], gy = ty - Y[k], d = std::sqrt(gx * gx + gy * gy);
    float c = std::clamp((r.end_c[k] * gx + r.end_s[k] * gy) / std::max(d, 1e-6f), -1.0f, 1.0f);
    cost[k] += d < 1e-6f ? 0.0f : w * detail::acos_f(c);
  }
}

// Arriving facing the right way (Nav2's goal-angle critic; the controller
// runs it within `goal_angle_within` of the goal when a heading is asked
// for): the angle between each final heading and the goal's.
NORM_CRITIC void goal_angle_critic(const Trajectories& r, double goal_heading, const CriticParams& p, float* cost) {
  const float gc = static_cast<float>(std::cos(goal_heading)), gs = static_cast<float>(std::sin(goal_heading));
  const float w = static_cast<float>(p.goal_angle);
  for (int k = 0; k < r.n; ++k)
    cost[k] += w * detail::acos_f(std::clamp(r.end_c[k] * gc + r.end_s[k] * gs, -1.0f, 1.0f));
}

}  // namespace norm::nav
