// MPPI, as named steps over batches held as Eigen arrays (samples x time).
#include "nav/mppi.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "nav/worker_pool.h"
#include "sim/random.h"

namespace norm::nav {

double distance_to_path(Vec2 q, const std::vector<Vec2>& path) {
  if (path.empty()) return 0;
  if (path.size() == 1) return sim::length(q - path[0]);
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 1; i < path.size(); ++i) best = std::min(best, sim::distance(sim::Segment{path[i - 1], path[i]}, q));
  return best;
}

// samples x time, column-major: one time step of every sample is contiguous,
// so each step is computed for all samples at once (vectorized).
using Batch = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic>;
// The working vectors of one block of samples: on the stack (no allocation
// in the loop, and none shared between threads).
constexpr int kBlock = 256;
using Vec = Eigen::Array<float, Eigen::Dynamic, 1, Eigen::ColMajor, kBlock, 1>;

struct Mppi::Impl {
  const sim::World& world;
  MppiConfig cfg;
  SpeedLimitConfig lim;
  double limit = 1.0, admissible = 1.0, admissible_rate = 0;  // m/s, m/s, m/s^2
  Eigen::ArrayXf u_v, u_w;       // the optimal sequence (time)
  Batch v, w, x, y;              // sampled controls and rolled-out positions
  Batch eps_v, eps_w;            // their noise
  Eigen::ArrayXf cost, weight;   // per sample
  std::vector<float> noise;      // a table of N(0, 1) draws, indexed at random each cycle
  sim::Random rng;

  Impl(const sim::World& wld, MppiConfig c, SpeedLimitConfig l) : world(wld), cfg(c), lim(l), rng(c.seed) {
    int K = cfg.samples, T = cfg.steps;
    u_v = Eigen::ArrayXf::Zero(T);
    u_w = Eigen::ArrayXf::Zero(T);
    for (Batch* b : {&v, &w, &x, &y, &eps_v, &eps_w}) b->resize(K, T);
    cost.resize(K);
    weight.resize(K);
    std::size_t table = 1 << 16;  // draws; at least four times the samples
    while (table < 4 * static_cast<std::size_t>(K)) table *= 2;
    noise.resize(table);
    for (float& n : noise) n = static_cast<float>(rng.gaussian());
  }

  // 1. The admissible speed moves toward the limit: at once (Immediate), or
  // on an S-curve (Smooth): its rate of change is bounded by `accel` going
  // up and `brake` going down, and that rate itself changes at most by
  // `jerk`; it eases off before reaching the limit and never passes it.
  void update_admissible() {
    if (lim.mode == LimitMode::Immediate) {
      admissible = limit;
      admissible_rate = 0;
      return;
    }
    double diff = limit - admissible, r = admissible_rate;
    if (std::fabs(diff) < 1e-9) {
      admissible_rate = 0;
      return;
    }
    double dir = diff > 0 ? 1 : -1, rmax = diff > 0 ? lim.accel : lim.brake;
    double jz = diff > 0 ? lim.jerk : lim.brake_jerk, J = jz * cfg.dt;
    double ease = r * r / (2 * jz);  // what the rate still covers while it goes back to 0
    double target = dir * r > 0 && std::fabs(diff) <= ease ? 0 : dir * rmax;
    r += std::clamp(target - r, -J, J);
    admissible += r * cfg.dt;
    if ((dir > 0 && admissible > limit) || (dir < 0 && admissible < limit) || dir * r <= 0) {
      if (dir * r <= 0 && std::fabs(limit - admissible) > 1e-3) {
        admissible_rate = r;  // still turning the rate around
        return;
      }
      admissible = limit;
      r = 0;
    }
    admissible_rate = r;
  }

  // The command's speed in Smooth mode: it tracks the wanted speed on an
  // S-curve too (acceleration bounded by the base's limits, its change by
  // `jerk`, easing off so as not to overshoot what it tracks).
  double smooth_command(double v_want, double v_now) {
    double dt = cfg.dt, a = command_accel;
    double diff = v_want - v_now;
    double dir = diff > 0 ? 1 : -1, amax = diff > 0 ? cfg.accel : std::min(cfg.decel, lim.brake);
    // The brake's jerk only while a lower limit is being met: the sampling's
    // small ups and downs are smoothed with the gentler one.
    bool slowing = v_now > admissible + 1e-3 || admissible_rate < 0;
    double jz = slowing ? lim.brake_jerk : lim.jerk, J = jz * dt;
    double ease = a * a / (2 * jz);
    double target = std::fabs(diff) < 1e-6 ? 0 : (dir * a > 0 && std::fabs(diff) <= ease ? 0 : dir * amax);
    a += std::clamp(target - a, -J, J);
    double next = v_now + a * dt;
    if (a > 0 && next > v_want && v_now <= v_want) next = v_want;  // rising: never past what is wanted
    command_accel = (next - v_now) / dt;
    return next;
  }
  double command_accel = 0;

  // 2. Shift the optimal sequence by one step.
  void shift() {
    int T = cfg.steps;
    for (int t = 0; t + 1 < T; ++t) u_v[t] = u_v[t + 1], u_w[t] = u_w[t + 1];
  }

  // 3. Sample noisy controls around it, within the limits.
  void sample() {
    int K = cfg.samples, T = cfg.steps;
    // a limit of 0 means stop: no reversing either
    float vmax = static_cast<float>(admissible), vmin = limit > 0 ? static_cast<float>(std::min(cfg.v_min, 0.0)) : 0.0f;
    float wmax = static_cast<float>(cfg.w_max);
    float sv = static_cast<float>(cfg.v_std), sw = static_cast<float>(cfg.w_std);
    const std::uint64_t span = noise.size() - static_cast<std::size_t>(K) + 1;
    for (int t = 0; t < T; ++t) {
      // Each time step reads K consecutive draws of the table from a random
      // place (a copy the compiler vectorizes, not a gather): sample k's
      // noise over time comes from T independent places.
      const float* nv = noise.data() + rng.next() % span;
      const float* nw = noise.data() + rng.next() % span;
      eps_v.col(t) = Eigen::Map<const Eigen::ArrayXf>(nv, K) * sv;
      eps_w.col(t) = Eigen::Map<const Eigen::ArrayXf>(nw, K) * sw;
      float* ev = &eps_v(0, t);
      float* ew = &eps_w(0, t);
      ev[0] = ew[0] = 0;  // one sample is the current optimum itself
      v.col(t) = (eps_v.col(t) + u_v[t]).max(vmin).min(vmax);
      w.col(t) = (eps_w.col(t) + u_w[t]).max(-wmax).min(wmax);
    }
  }

  // 4. Roll out through the differential drive with acceleration limits,
  // one time step at a time for samples [k0, k1).
  void rollout(const sim::RobotState& s, int k0, int k1) {
    for (int b = k0; b < k1; b += kBlock) rollout_block(s, b, std::min(k1, b + kBlock));
  }
  void rollout_block(const sim::RobotState& s, int k0, int k1) {
    int T = cfg.steps, n = k1 - k0;
    if (n <= 0) return;
    float dt = static_cast<float>(cfg.dt), up = static_cast<float>(cfg.accel * cfg.dt),
          down = static_cast<float>(cfg.decel * cfg.dt), turn = static_cast<float>(cfg.alpha * cfg.dt);
    Vec pv = Vec::Constant(n, static_cast<float>(s.v));
    Vec pw = Vec::Constant(n, static_cast<float>(s.omega));
    Vec px = Vec::Constant(n, static_cast<float>(s.pos.x));
    Vec py = Vec::Constant(n, static_cast<float>(s.pos.y));
    Vec c = Vec::Constant(n, std::cos(static_cast<float>(s.heading)));
    Vec sn = Vec::Constant(n, std::sin(static_cast<float>(s.heading)));
    for (int t = 0; t < T; ++t) {
      auto vt = v.col(t).segment(k0, n);
      auto wt = w.col(t).segment(k0, n);
      // speeding up (|vt| > |pv|) is bounded by `up`, slowing by `down`: a
      // 0/1 step from max/min rather than a select, which Eigen does not vectorize
      Vec faster = ((vt.abs() - pv.abs()) * 1e30f).max(0.0f).min(1.0f);
      Vec step = down + (up - down) * faster;
      pv += (vt - pv).max(-step).min(step);
      pw += (wt - pw).max(-turn).min(turn);
      vt = pv;  // the speeds the base would really reach
      wt = pw;
      // rotate the heading by pw dt (small angle: a short series)
      Vec a = pw * dt, a2 = a.square();
      Vec ca = 1 - a2 * 0.5f, sa = a * (1 - a2 * (1.0f / 6));
      Vec nc = c * ca - sn * sa;
      sn = sn * ca + c * sa;
      c = nc;
      px += pv * c * dt;
      py += pv * sn * dt;
      x.col(t).segment(k0, n) = px;
      y.col(t).segment(k0, n) = py;
    }
    end_c.segment(k0, n) = c;
    end_s.segment(k0, n) = sn;
  }

  // What every sample's scoring shares: the people and path near the start.
  std::vector<const sim::Body*> near;
  std::vector<Vec2> local;
  Eigen::ArrayXf end_c, end_s;  // each sample's final heading (cos, sin)
  bool facing_away = false;     // the robot faces away from the target: the path-angle critic is on
  std::unique_ptr<WorkerPool> pool;  // threads > 1: started at the first cycle
  bool goal_angle_on = false;   // the robot is near the goal: the goal-angle critic is on ...
  float goal_c = 1, goal_s = 0;  // ... with the goal's heading (cos, sin)
  void prepare(const std::vector<Vec2>& path, const std::vector<sim::Body>& people, Vec2 start) {
    int T = cfg.steps;
    double dt = cfg.dt;
    // Only people within reach of a trajectory matter.
    double reach = std::max(1.0, std::fabs(admissible) * dt * T) + 3.0;
    near.clear();
    local.clear();
    for (const sim::Body& b : people)
      if (sim::length(b.pos - start) < reach) near.push_back(&b);
    // The path's segments that come within reach of the start (a plan is
    // a few corner points: its segments, not its points, are what to follow).
    for (std::size_t i = 0; i < path.size(); ++i) {
      bool near_seg = i + 1 < path.size() && sim::distance(sim::Segment{path[i], path[i + 1]}, start) < reach + 1;
      bool near_prev = i > 0 && sim::distance(sim::Segment{path[i - 1], path[i]}, start) < reach + 1;
      if (near_seg || near_prev || path.size() == 1) local.push_back(path[i]);
    }
    // A plan bends at every cell where it turns: keep at most 24 points of it.
    if (local.size() > 24) {
      std::vector<Vec2> fewer;
      for (std::size_t i = 0; i < local.size(); i += (local.size() + 23) / 24) fewer.push_back(local[i]);
      if (!(fewer.back() == local.back())) fewer.push_back(local.back());
      local.swap(fewer);
    }
  }

  // 5. Every critic adds to each sample's cost, one time step for all
  // samples [k0, k1) at a time.
  // The distance field at n points: the cell indices and weights as vectors,
  // the four corner loads per point scalar (a gather); clearance_f's formula.
  template <class XS, class YS>
  void clearance(const XS& X, const YS& Y, Vec& out, int n) const {
    sim::DistanceField::Grid g = world.field.grid();
    Vec fx = (X - g.ox) * g.inv_res, fy = (Y - g.oy) * g.inv_res;
    if (!(fx.minCoeff() >= 0 && fy.minCoeff() >= 0 && fx.maxCoeff() < g.max_fx &&
          fy.maxCoeff() < g.max_fy)) {
      for (int i = 0; i < n; ++i)
        out[i] = world.field.clearance_f(X[i], Y[i]);  // some are off the grid
      return;
    }
    Vec ix = fx.floor(), iy = fy.floor(), tx = fx - ix, ty = fy - iy;
    Vec c00(n), c10(n), c01(n), c11(n);
    for (int i = 0; i < n; ++i) {
      const float* r = g.d + static_cast<long>(iy[i]) * g.nx + static_cast<long>(ix[i]);
      c00[i] = r[0], c10[i] = r[1], c01[i] = r[g.nx], c11[i] = r[g.nx + 1];
    }
    out = (c00 * (1 - tx) + c10 * tx) * (1 - ty) + (c01 * (1 - tx) + c11 * tx) * ty;
  }

  void score(Vec2 goal, double radius, int k0, int k1) {
    for (int b = k0; b < k1; b += kBlock) score_block(goal, radius, b, std::min(k1, b + kBlock));
  }
  void score_block(Vec2 goal, double radius, int k0, int k1) {
    int T = cfg.steps, n = k1 - k0;
    if (n <= 0) return;
    const CriticParams& p = cfg.critics;
    float dt = static_cast<float>(cfg.dt), inv_t = 1.0f / static_cast<float>(T);
    Vec path_sum = Vec::Zero(n), obstacle = Vec::Zero(n), social = Vec::Zero(n),
        other = Vec::Zero(n), control = Vec::Zero(n), collided = Vec::Zero(n),
        contact = Vec::Constant(n, 1.0f), clear(n), min_clear = Vec::Constant(n, 1e9f);
    const float rad = static_cast<float>(radius), margin = static_cast<float>(p.obstacle_margin);
    float adm = static_cast<float>(admissible), fwd = static_cast<float>(p.forward) * dt,
          over = static_cast<float>(p.speed_limit) * dt;
    float iv = static_cast<float>(1 / (cfg.v_std * cfg.v_std)), iw = static_cast<float>(1 / (cfg.w_std * cfg.w_std));
    float inv_ss = static_cast<float>(1 / (2 * p.social_side * p.social_side));
    for (int t = 0; t < T; ++t) {
      auto X = x.col(t).segment(k0, n);
      auto Y = y.col(t).segment(k0, n);
      auto V = v.col(t).segment(k0, n);
      // Walls every second step too (double weight): 10 cm apart at 1 m/s,
      // so a contact between two looks is at most 5 cm deep (the clearance
      // changes by at most the distance moved), and the margin's cost keeps
      // trajectories well away from that.
      if (!world.walls.empty() && t % 2 == 1) {
        clearance(X, Y, clear, n);
        Vec inside = (margin - (clear - rad)).max(0.0f);
        obstacle += inside * static_cast<float>(2 * p.obstacle);
        min_clear = min_clear.min(clear);
      }
      // People every second step (0.1 s, under 10 cm apart): the personal
      // space is a Gaussian of half a metre or more, so the cost is smooth
      // at that spacing; the step counts double.
      if (t % 2 == 1)
        for (const sim::Body* b : near) {
          float bx = static_cast<float>(b->pos.x), by = static_cast<float>(b->pos.y);
          double speed = sim::length(b->vel);
          float ax = speed > 0.05 ? static_cast<float>(b->vel.x / speed) : 1.0f,
                ay = speed > 0.05 ? static_cast<float>(b->vel.y / speed) : 0.0f;
          float front = static_cast<float>(
              speed > 0.05 ? p.social_front + p.social_front_per_speed * speed : p.social_rear);
          float rear = static_cast<float>(p.social_rear);
          float inv_front = 1 / (2 * front * front), inv_rear = 1 / (2 * rear * rear);
          Vec dx = X - bx, dy = Y - by;
          Vec along = dx * ax + dy * ay, side = dy * ax - dx * ay;
          // Ahead and behind as max/min, not a select, so that Eigen vectorizes
          // it; e is capped at 30 (e^-30: nothing) instead of cut at 12.
          Vec e = along.max(0.0f).square() * inv_front + along.min(0.0f).square() * inv_rear +
                  side.square() * inv_ss;
          social += (-(e.min(30.0f))).exp() * static_cast<float>(2 * p.social);
          float rr = static_cast<float>((radius + b->radius) * (radius + b->radius));
          contact = contact.min(dx.square() + dy.square() - rr);
        }
      other += (-V).max(0) * fwd + (V - adm).max(0).square() * over;
      control += eps_v.col(t).segment(k0, n) * (u_v[t] * iv) + eps_w.col(t).segment(k0, n) * (u_w[t] * iw);
      if (!local.empty() && t % 8 == 7) {
        // distance to the path: the nearest of its segments, for all samples at once
        Vec best = Vec::Constant(n, std::numeric_limits<float>::max());
        if (local.size() == 1) {
          best = ((X - static_cast<float>(local[0].x)).square() + (Y - static_cast<float>(local[0].y)).square());
        }
        for (std::size_t j = 1; j < local.size(); ++j) {
          float ax = static_cast<float>(local[j - 1].x), ay = static_cast<float>(local[j - 1].y);
          float dx = static_cast<float>(local[j].x) - ax, dy = static_cast<float>(local[j].y) - ay;
          float len2 = dx * dx + dy * dy;
          Vec rx = X - ax, ry = Y - ay;
          Vec u = Vec::Zero(n);
          if (len2 > 0) u = ((rx * dx + ry * dy) / len2).max(0.0f).min(1.0f);
          best = best.min((rx - u * dx).square() + (ry - u * dy).square());
        }
        path_sum += best.sqrt() * 8;
      }
    }
    collided = collided.max((contact < 0).cast<float>())
                   .max((min_clear < rad).cast<float>());  // a person, a wall
    Vec gx = x.col(T - 1).segment(k0, n) - static_cast<float>(goal.x);
    Vec gy = y.col(T - 1).segment(k0, n) - static_cast<float>(goal.y);
    Vec gd = (gx.square() + gy.square()).sqrt();
    if (facing_away) {  // path_angle_cost, for all samples: the angle from the final heading to -g
      Vec cosang = -(end_c.segment(k0, n) * gx + end_s.segment(k0, n) * gy) / gd.max(1e-6f);
      other +=
          (gd > 1e-6f)
              .select(cosang.max(-1.0f).min(1.0f).acos() * static_cast<float>(p.path_angle), 0.0f);
    }
    if (goal_angle_on) {  // goal_angle_cost, for all samples
      Vec cosg = end_c.segment(k0, n) * goal_c + end_s.segment(k0, n) * goal_s;
      other += cosg.max(-1.0f).min(1.0f).acos() * static_cast<float>(p.goal_angle);
    }
    cost.segment(k0, n) = gd * static_cast<float>(p.goal) +
                          (path_sum * static_cast<float>(p.path) + obstacle + social) * inv_t +
                          other + collided * static_cast<float>(p.collision) +
                          control * static_cast<float>(cfg.gamma);
  }

  // 6. Softmax weights, the weighted average, Savitzky-Golay smoothing.
  void update() {
    int T = cfg.steps;
    float best = cost.minCoeff();
    weight = (-(cost - best) / static_cast<float>(cfg.temperature)).exp();
    weight /= weight.sum();
    // The average of the sampled controls as the base would follow them.
    for (int t = 0; t < T; ++t) {
      u_v[t] = (weight * v.col(t)).sum();
      u_w[t] = (weight * w.col(t)).sum();
    }
    static const float sg[9] = {-21, 14, 39, 54, 59, 54, 39, 14, -21};  // quadratic, window 9, / 231
    Eigen::ArrayXf sv = u_v, sw = u_w;
    for (int t = 0; t < T; ++t) {
      float av = 0, aw = 0;
      for (int j = -4; j <= 4; ++j) {
        int i = std::clamp(t + j, 0, T - 1);
        av += sg[j + 4] * sv[i];
        aw += sg[j + 4] * sw[i];
      }
      u_v[t] = av / 231;
      u_w[t] = aw / 231;
    }
  }
};

// The point the trajectories should reach: `ahead` metres along the path
// from where the robot is closest to it (Nav2's path-follow critic aims at
// a point ahead on the path the same way), or the goal when nearer.
Vec2 carrot(const std::vector<Vec2>& path, Vec2 robot, Vec2 goal, double ahead) {
  if (path.size() < 2) return goal;
  std::size_t seg = 0;
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d = sim::distance(sim::Segment{path[i - 1], path[i]}, robot);
    if (d < best) best = d, seg = i;
  }
  Vec2 at = sim::closest_point(sim::Segment{path[seg - 1], path[seg]}, robot);
  double left = ahead;
  for (std::size_t i = seg; i < path.size(); ++i) {
    double len = sim::length(path[i] - at);
    if (len >= left) return at + (path[i] - at) * (left / len);
    left -= len;
    at = path[i];
  }
  return path.back();
}

Mppi::Mppi(const sim::World& world, MppiConfig cfg, SpeedLimitConfig limit)
    : impl_(std::make_unique<Impl>(world, cfg, limit)) {}
Mppi::~Mppi() = default;
const MppiConfig& Mppi::config() const { return impl_->cfg; }
double Mppi::speed_limit() const { return impl_->limit; }
double Mppi::admissible_speed() const { return impl_->admissible; }

std::string Mppi::set_speed_limit(double v) {
  if (!std::isfinite(v) || v <= 0) {
    impl_->limit = 0;
    return std::isnan(v) ? "the speed limit is not a number: stopping" : "the speed limit is not positive: stopping";
  }
  impl_->limit = v;
  return "";
}

Command Mppi::compute(const sim::RobotState& s, const std::vector<Vec2>& path, Vec2 goal,
                      const std::vector<sim::Body>& people, double goal_heading) {
  Impl& m = *impl_;
  Command cmd;
  auto finite = [](double a) { return std::isfinite(a); };
  if (!finite(s.pos.x) || !finite(s.pos.y) || !finite(s.heading) || !finite(s.v) || !finite(s.omega)) {
    cmd.ok = false;
    cmd.error = "the robot's state is not a number: stopping";
    m.u_v.setZero();
    m.u_w.setZero();
    return cmd;
  }
  if (!finite(goal.x) || !finite(goal.y)) {
    cmd.ok = false;
    cmd.error = "the goal is not a number: stopping";
    return cmd;
  }
  // A slowdown starts from the speed the robot has, not from an admissible
  // speed above it that it never reached: the S-curve then ends sooner.
  if (m.lim.mode == LimitMode::Smooth && m.limit < m.admissible && s.v < m.admissible &&
      m.admissible_rate >= 0)
    m.admissible = std::max(m.limit, s.v), m.admissible_rate = 0;
  m.update_admissible();
  m.shift();
  if (m.end_c.size() != m.cfg.samples) m.end_c.resize(m.cfg.samples), m.end_s.resize(m.cfg.samples);
  m.sample();
  Vec2 target = carrot(path, s.pos, goal, std::max(1.0, m.cfg.steps * m.cfg.dt * m.cfg.critics.lookahead_speed));
  // Roll out and score, over the samples split among the threads: each
  // sample's work is its own, so the result does not depend on the split.
  int K = m.cfg.samples, n = std::clamp(m.cfg.threads, 1, 64);
  m.prepare(path, people, s.pos);
  {
    Vec2 d = target - s.pos;
    double l = sim::length(d);
    m.facing_away = l > 1e-9 && std::acos(std::clamp(
                                    (std::cos(s.heading) * d.x + std::sin(s.heading) * d.y) / l,
                                    -1.0, 1.0)) > m.cfg.critics.path_angle_from;
    // Near the goal, its heading matters and the way to it no longer does.
    m.goal_angle_on =
        std::isfinite(goal_heading) && sim::length(goal - s.pos) <= m.cfg.critics.goal_angle_within;
    if (m.goal_angle_on) {
      m.facing_away = false;
      m.goal_c = static_cast<float>(std::cos(goal_heading));
      m.goal_s = static_cast<float>(std::sin(goal_heading));
    }
  }
  if (n == 1) {
    m.rollout(s, 0, K);
    m.score(target, 0.27, 0, K);
  } else {
    // Chunks start at multiples of 16 samples, so every sample goes through
    // the same (vector or scalar) arithmetic as with one thread: the same
    // result, bit for bit.
    if (!m.pool || m.pool->parts() != n) m.pool = std::make_unique<WorkerPool>(n);
    m.pool->run([&](int i) {
      int k0 = (K * i / n) / 16 * 16, k1 = i + 1 == n ? K : (K * (i + 1) / n) / 16 * 16;
      m.rollout(s, k0, k1);
      m.score(target, 0.27, k0, k1);
    });
  }
  m.update();
  cmd.v = std::clamp(static_cast<double>(m.u_v[0]), m.limit > 0 ? std::min(m.cfg.v_min, 0.0) : 0.0, m.admissible);
  if (m.lim.mode == LimitMode::Smooth) cmd.v = m.smooth_command(cmd.v, s.v);
  cmd.w = std::clamp(static_cast<double>(m.u_w[0]), -m.cfg.w_max, m.cfg.w_max);
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) {  // never a NaN command
    cmd = Command{0, 0, false, "the controller produced no finite command: stopping"};
    m.u_v.setZero();
    m.u_w.setZero();
  }
  return cmd;
}

}  // namespace norm::nav
