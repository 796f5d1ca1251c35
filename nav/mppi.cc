// MPPI, as named steps (nav/mppi.h): the sampling, rollout, critics and
// the softmax's sums as one vectorized kernel over blocks of samples, one
// time step of a block's samples at a time.
#include "nav/mppi.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "nav/worker_pool.h"
#include "sim/random.h"

namespace norm::nav {

namespace {

// The kernel works on blocks of this many samples: it samples, rolls out,
// scores and weighs a block from start to end, with the block's speeds
// and positions in a scratch of its own (about 115 KB at 56 steps: it stays
// in the core's cache, where batches of every sample would not),
// allocated once per call, so nothing is shared between threads. What
// leaves a block is its share of the softmax: its best cost and its
// weighted sums (BlockSums), so no batch of every sample's controls is
// ever written.
constexpr int kBlock = 128;

// The kernel is compiled three times, for AVX-512, AVX2 and the portable
// baseline, and the loader picks one by the processor's features (GCC's
// function multi-versioning; an "arch=" clone would match the processor's
// model only). The AVX2 and AVX-512 versions fuse multiply-adds (GCC
// contracts a * b + c where the instruction set has FMA), which the
// portable one cannot: on a processor without AVX2 the commands differ in
// the last bits (the same on every run there). -ffp-contract=off would
// make all three agree, at 10-15 % of the cycle.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define NORM_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define NORM_KERNEL
#endif

struct KernelArgs {
  // 3. sampling: AR(1) noise from the table at each step's offsets
  const float* noise = nullptr;
  const std::uint32_t *off_v = nullptr, *off_w = nullptr;  // per step
  float rho = 0, fresh = 1, sv = 0.2f, sw = 0.4f, vmin = 0, vmax = 1, wmax = 1;
  const float *u_v = nullptr, *u_w = nullptr;  // the optimal sequence
  // 4. the rollout
  sim::RobotState s;
  sim::RobotLimits robot;
  float dt = 0.05f;
  int steps = 0;
  // 5. scoring
  const sim::World* world = nullptr;
  const NearWalls* walls = nullptr;
  const CriticParams* p = nullptr;
  const PeopleLooks* people = nullptr;
  const std::vector<Vec2>* local = nullptr;
  Vec2 target;
  double radius = 0.3, admissible = 1, goal_heading = 0;
  bool path_angle = false, goal_angle = false;
  float iv = 1, iw = 1, gamma = 0;  // the control cost: gamma sum_t (u_v eps_v iv + u_w eps_w iw)
  // 6. the softmax's share of each block (out): see BlockSums
  float inv_temperature = 1;
  float* sums = nullptr;
};

// A block's share of the softmax, relative to its own best cost c0: with
// e_k = exp(-(c_k - c0) / lambda) (0 below e^-80, which would be a
// subnormal float), S = sum e_k, Q = sum e_k^2, and the e-weighted sums of
// the speeds the base reaches at each step. update() scales the blocks to
// the best of all and divides, which gives the softmax average of every
// sample whatever the blocks are (an online softmax).
struct BlockSums {
  float* f;  // [c0, S, Q, sum e v (steps), sum e w (steps)]
  int steps;
  float& best() { return f[0]; }
  float& S() { return f[1]; }
  float& Q() { return f[2]; }
  float* v() { return f + 3; }
  float* w() { return f + 3 + steps; }
  static std::size_t size(int steps) { return static_cast<std::size_t>(3 + 2 * steps); }
};

struct Scratch {
  std::vector<float> mem;
  float *x, *y, *v, *w, *end_c, *end_s, *control, *cost;
  explicit Scratch(int steps) : mem(static_cast<std::size_t>((4 * steps + 4) * kBlock)) {
    float* m = mem.data();
    std::size_t block = static_cast<std::size_t>(steps * kBlock);
    x = m, y = m + block, v = m + 2 * block, w = m + 3 * block;
    end_c = m + 4 * block, end_s = end_c + kBlock, control = end_s + kBlock, cost = control + kBlock;
  }
};

// 3. and 4., one time step of samples [k0, k0 + n) at a time: step t's
// noise (AR(1) from step t - 1's), the controls within the limits and
// their control cost; then the differential drive rolled forward with the
// base's acceleration limits, the sampled controls replaced by the speeds
// the base would reach. Sample 0 is the optimum itself. One pass, so that
// the noise and the state stay in registers and the first cache level.
NORM_CRITIC void sample_and_roll(const KernelArgs& a, Scratch& b, int k0, int n) {
  const float gv = a.sv * a.fresh, gw = a.sw * a.fresh;
  const float dt = a.dt, up = static_cast<float>(a.robot.accel) * dt, down = static_cast<float>(a.robot.decel) * dt,
              turn = static_cast<float>(a.robot.alpha) * dt;
  // the state in arrays of the function's own; the step's speeds and
  // positions go to the scratch, which aliases none of them (ivdep: the
  // compiler cannot know, and would not vectorize the step)
  float ev[kBlock], ew[kBlock], pv[kBlock], pw[kBlock], px[kBlock], py[kBlock], c[kBlock], sn[kBlock], ctrl[kBlock];
  const float v0 = static_cast<float>(a.s.v), w0 = static_cast<float>(a.s.omega), x0 = static_cast<float>(a.s.pos.x),
              y0 = static_cast<float>(a.s.pos.y), c0 = std::cos(static_cast<float>(a.s.heading)),
              s0 = std::sin(static_cast<float>(a.s.heading));
  for (int k = 0; k < n; ++k)
    pv[k] = v0, pw[k] = w0, px[k] = x0, py[k] = y0, c[k] = c0, sn[k] = s0, ev[k] = ew[k] = ctrl[k] = 0;
  for (int t = 0; t < a.steps; ++t) {
    const float* nv = a.noise + a.off_v[t] + k0;
    const float* nw = a.noise + a.off_w[t] + k0;
    // the first step from the optimum itself: near steps vary least, as the base can follow
    const float rho = t == 0 ? 0.0f : a.rho;
    for (int k = 0; k < n; ++k) ev[k] = ev[k] * rho + nv[k] * gv, ew[k] = ew[k] * rho + nw[k] * gw;
    if (k0 == 0) ev[0] = ew[0] = 0;
    const float uv = a.u_v[t], uw = a.u_w[t];
    const float cv = a.gamma * uv * a.iv, cw = a.gamma * uw * a.iw;
    float *vt = b.v + t * n, *wt = b.w + t * n, *xt = b.x + t * n, *yt = b.y + t * n;
#pragma GCC ivdep
    for (int k = 0; k < n; ++k) {
      ctrl[k] += ev[k] * cv + ew[k] * cw;
      float sv = std::clamp(ev[k] + uv, a.vmin, a.vmax), sw = std::clamp(ew[k] + uw, -a.wmax, a.wmax);
      // speeding up (|sv| > |pv|) is bounded by `up`, slowing by `down`
      float step = std::fabs(sv) > std::fabs(pv[k]) ? up : down;
      pv[k] += std::clamp(sv - pv[k], -step, step);
      pw[k] += std::clamp(sw - pw[k], -turn, turn);
      // the heading turns by pw dt (small angle: a short series)
      float an = pw[k] * dt, a2 = an * an;
      float ca = 1 - a2 * 0.5f, sa = an * (1 - a2 * (1.0f / 6));
      float nc = c[k] * ca - sn[k] * sa;
      sn[k] = sn[k] * ca + c[k] * sa;
      c[k] = nc;
      px[k] += pv[k] * c[k] * dt;
      py[k] += pv[k] * sn[k] * dt;
      vt[k] = pv[k], wt[k] = pw[k], xt[k] = px[k], yt[k] = py[k];
    }
  }
  for (int k = 0; k < n; ++k) b.end_c[k] = c[k], b.end_s[k] = sn[k], b.control[k] = ctrl[k];
}

// 5. Every critic, and the control cost, for the block.
NORM_CRITIC void score_block(const KernelArgs& a, Scratch& b, int n) {
  Trajectories r{b.x, b.y, b.v, b.end_c, b.end_s, n, a.steps, n, a.dt, n, static_cast<float>(a.s.v)};
  float cost[kBlock], collided[kBlock] = {}, scratch[kBlock];
  for (int k = 0; k < n; ++k) cost[k] = b.control[k];
  const CriticParams& p = *a.p;
  goal_critic(r, a.target, p, cost);
  path_critic(r, *a.local, p, cost, scratch);
  obstacle_critic(r, *a.walls, *a.world, a.radius, p, cost, collided, scratch);
  social_critic(r, *a.people, p, cost, collided);
  collision_critic(n, collided, p, cost);
  motion_critic(r, a.admissible, p, cost);
  acceleration_critic(r, p, cost);
  if (a.path_angle) path_angle_critic(r, a.target, p, cost);
  if (a.goal_angle) goal_angle_critic(r, a.goal_heading, p, cost);
  for (int k = 0; k < n; ++k) b.cost[k] = cost[k];
}

// sum a_k b_k over n, eight lanes at a time (a plain float sum does not
// vectorize: its order is fixed); the same order for every block of n.
NORM_CRITIC float dot(const float* a, const float* b, int n) {
  float sum = 0;
  int k = 0;
#if defined(__GNUC__)
  if (n >= 8) {
    detail::f8 acc, x, y;
    detail::load8(acc, a), detail::load8(y, b);
    acc *= y;
    for (k = 8; k + 8 <= n; k += 8) detail::load8(x, a + k), detail::load8(y, b + k), acc += x * y;
    sum = ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]));
  }
#endif
  for (; k < n; ++k) sum += a[k] * b[k];
  return sum;
}

// 6. (the block's part) Its share of the softmax: BlockSums.
NORM_CRITIC void weigh_block(const KernelArgs& a, Scratch& b, int n, BlockSums out) {
  float lanes[16];
  for (int j = 0; j < 16; ++j) lanes[j] = b.cost[0];
  int k = 0;
  for (; k + 16 <= n; k += 16)
    for (int j = 0; j < 16; ++j) lanes[j] = std::min(lanes[j], b.cost[k + j]);
  for (; k < n; ++k) lanes[0] = std::min(lanes[0], b.cost[k]);
  const float best = *std::min_element(lanes, lanes + 16);
  float e[kBlock], one[kBlock];
  for (k = 0; k < n; ++k) {
    float z = (b.cost[k] - best) * a.inv_temperature;
    e[k] = z > 80 ? 0.0f : detail::exp_neg(z);
    one[k] = 1;
  }
  out.best() = best, out.S() = dot(e, one, n), out.Q() = dot(e, e, n);
  for (int t = 0; t < a.steps; ++t) out.v()[t] = dot(e, b.v + t * n, n), out.w()[t] = dot(e, b.w + t * n, n);
}

// Samples [k0, k1): 3. sample and 4. roll out, 5. score, a block at a time.
NORM_KERNEL void run_samples(const KernelArgs& a, int k0, int k1) {
  Scratch b(a.steps);
  for (int k = k0; k < k1; k += kBlock) {
    int n = std::min(kBlock, k1 - k);
    sample_and_roll(a, b, k, n);
    score_block(a, b, n);
    weigh_block(a, b, n, BlockSums{a.sums + static_cast<std::size_t>(k / kBlock) * BlockSums::size(a.steps), a.steps});
  }
}

}  // namespace

struct Mppi::Impl {
  const sim::World& world;
  MppiConfig cfg;
  SpeedLimitConfig lim;
  double limit = 1.0, admissible = 1.0, admissible_rate = 0;  // m/s, m/s, m/s^2
  Eigen::ArrayXf u_v, u_w;       // the optimal sequence (time)
  std::vector<float> sums;       // each block's BlockSums
  std::vector<float> noise;      // a table of N(0, 1) draws, indexed at random each cycle
  std::vector<std::uint32_t> off_v, off_w;  // this cycle's place in the table, per step
  sim::Random rng;
  float hist_v[4] = {}, hist_w[4] = {};  // the last four commands, oldest first (the filter's past)
  CycleStats stats;

  Impl(const sim::World& wld, MppiConfig c, SpeedLimitConfig l) : world(wld), cfg(c), lim(l), rng(c.seed) {
    int K = cfg.samples, T = cfg.steps;
    u_v = Eigen::ArrayXf::Zero(T);
    u_w = Eigen::ArrayXf::Zero(T);
    sums.resize(static_cast<std::size_t>((K + kBlock - 1) / kBlock) * BlockSums::size(T));
    off_v.resize(static_cast<std::size_t>(T));
    off_w.resize(static_cast<std::size_t>(T));
    std::size_t table = 1 << 16;  // draws; at least four times the samples
    while (table < 4 * static_cast<std::size_t>(K)) table *= 2;
    noise.resize(table);
    for (float& n : noise) n = static_cast<float>(rng.gaussian());
  }

  double v_min() const { return -cfg.robot.max_reverse; }
  double w_max() const { return cfg.robot.max_omega; }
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


  // 2. Shift the optimal sequence by one step.
  void shift() {
    int T = cfg.steps;
    for (int t = 0; t + 1 < T; ++t) u_v[t] = u_v[t + 1], u_w[t] = u_w[t + 1];
  }

  // 3. Sample noisy controls around it, within the limits: here the
  // places in the noise table and the bounds; the kernel draws.
  void sample(KernelArgs& a, double gentle) {
    int K = cfg.samples, T = cfg.steps;
    const std::uint64_t span = noise.size() - static_cast<std::size_t>(K) + 1;
    // Each time step reads K consecutive draws of the table from a random
    // place (a copy, not a gather): sample k's draws over time come from
    // T independent places.
    for (std::size_t t = 0; t < static_cast<std::size_t>(T); ++t) {
      off_v[t] = static_cast<std::uint32_t>(rng.next() % span);
      off_w[t] = static_cast<std::uint32_t>(rng.next() % span);
    }
    a.noise = noise.data();
    a.off_v = off_v.data();
    a.off_w = off_w.data();
    // Each sample's noise is correlated in time (AR(1), `noise_correlation`
    // per step, growing from sigma sqrt(1 - rho^2) at the first step to
    // sigma): the base can follow it, where white noise of sigma 0.2 m/s
    // against 0.05 m/s of acceleration per step makes every rolled-out
    // speed a random walk pinned at the acceleration bounds, whose mean
    // sits below the sampled one and jitters each cycle.
    a.rho = static_cast<float>(std::clamp(cfg.noise_correlation, 0.0, 0.999));
    a.fresh = std::sqrt(1 - a.rho * a.rho);
    const double v_std = cfg.v_std * gentle;
    a.sv = static_cast<float>(v_std);
    a.sw = static_cast<float>(cfg.w_std);
    // Samples may pass the admissible speed by half a sigma (never the
    // base's top speed): the speed-limit critic makes them pay for it, so
    // the weighted mean can sit at the limit instead of below it, where
    // clipping at the limit puts it. The command itself never passes it.
    // A limit of 0 means stop: no reversing either.
    a.vmax = static_cast<float>(admissible > 0 ? std::min(cfg.robot.max_speed, admissible + 0.5 * v_std) : 0.0);
    a.vmin = limit > 0 ? static_cast<float>(std::min(v_min(), 0.0)) : 0.0f;
    a.wmax = static_cast<float>(w_max());
    a.u_v = u_v.data();
    a.u_w = u_w.data();
  }

  // 4. Roll out, 5. score: over the samples split among the threads. Each
  // sample's work is its own, so the result does not depend on the split.
  std::vector<PersonTrack> near;
  PeopleLooks looks;  // the near people at each look of the social critic
  std::vector<Vec2> local;
  NearWalls walls;
  std::unique_ptr<WorkerPool> pool;  // threads > 1: started at the first cycle
  void prepare(const std::vector<Vec2>& path, const std::vector<sim::Body>& people, Vec2 start) {
    // Only people within reach of a trajectory matter: the robot's reach
    // over the horizon, theirs over the prediction, and 3 m of personal space.
    double horizon = cfg.dt * cfg.steps;
    double reach = std::max(1.0, std::fabs(admissible) * horizon) + 3.0;
    near.clear();
    local.clear();
    // A trajectory goes at most the base's top speed (either way) for the
    // horizon; a wall farther than that plus the radius and the margin
    // can cost nothing.
    double top = std::max(cfg.robot.max_speed, cfg.robot.max_reverse) * horizon;
    walls.select(world.walls, start, top + cfg.robot.radius + cfg.critics.obstacle_margin + 0.1);
    for (const sim::Body& b : people)
      if (sim::length(b.pos - start) < reach + sim::length(b.vel) * std::min(horizon, cfg.critics.predict_for))
        near.push_back({b.pos, b.vel, b.radius});
    // The path's segments that come within reach of the start (a plan is
    // a few corner points: its segments, not its points, are what to follow).
    for (std::size_t i = 0; i < path.size(); ++i) {
      bool near_seg = i + 1 < path.size() && sim::distance(sim::Segment{path[i], path[i + 1]}, start) < reach + 1;
      bool near_prev = i > 0 && sim::distance(sim::Segment{path[i - 1], path[i]}, start) < reach + 1;
      if (near_seg || near_prev || path.size() == 1) local.push_back(path[i]);
    }
    // A plan bends at every cell where it turns: keep at most `path_points` of it.
    std::size_t most = static_cast<std::size_t>(std::max(2, cfg.critics.path_points));
    if (local.size() > most) {
      std::vector<Vec2> fewer;
      for (std::size_t i = 0; i < local.size(); i += (local.size() + most - 1) / most) fewer.push_back(local[i]);
      if (!(fewer.back() == local.back())) fewer.push_back(local.back());
      local.swap(fewer);
    }
  }

  void roll_and_score(const KernelArgs& a) {
    int K = cfg.samples, n = std::clamp(cfg.threads, 1, 64);
    if (n == 1) return run_samples(a, 0, K);
    // Chunks start at multiples of a block, so every block holds the same
    // samples as with one thread: the same result, bit for bit.
    if (!pool || pool->parts() != n) pool = std::make_unique<WorkerPool>(n);
    pool->run([&](int i) {
      int k0 = (K * i / n) / kBlock * kBlock, k1 = i + 1 == n ? K : (K * (i + 1) / n) / kBlock * kBlock;
      run_samples(a, k0, k1);
    });
  }

  // 6. Softmax weights (and their effective sample size), the weighted
  // average, and Savitzky-Golay smoothing.
  void update() {
    int T = cfg.steps, blocks = (cfg.samples + kBlock - 1) / kBlock;
    auto block = [&](int i) { return BlockSums{sums.data() + static_cast<std::size_t>(i) * BlockSums::size(T), T}; };
    float best = block(0).best();
    for (int i = 1; i < blocks; ++i) best = std::min(best, block(i).best());
    // each block's sums scaled from its best cost to the best of all, in
    // double (a block far behind scales by e^-100 and more)
    std::vector<double> scale(static_cast<std::size_t>(blocks));
    double S = 0, Q = 0;
    for (int i = 0; i < blocks; ++i) {
      double f = std::exp(-static_cast<double>(block(i).best() - best) / cfg.temperature);
      scale[static_cast<std::size_t>(i)] = f;
      S += f * static_cast<double>(block(i).S()), Q += f * f * static_cast<double>(block(i).Q());
    }
    stats.ess = S * S / Q;
    // The average of the sampled controls as the base would follow them.
    for (int t = 0; t < T; ++t) {
      double sv = 0, sw = 0;
      for (int i = 0; i < blocks; ++i) {
        double f = scale[static_cast<std::size_t>(i)];
        sv += f * static_cast<double>(block(i).v()[t]), sw += f * static_cast<double>(block(i).w()[t]);
      }
      u_v[t] = static_cast<float>(sv / S);
      u_w[t] = static_cast<float>(sw / S);
    }
    savitzky_golay(u_v, hist_v);
    savitzky_golay(u_w, hist_w);
  }

  // Quadratic, window 9 (Nav2's filter): the window reaches back over the
  // last four commands given out, so the first command continues what the
  // base was told, and at the end the sequence's last value repeats.
  void savitzky_golay(Eigen::ArrayXf& u, const float (&past)[4]) const {
    static const float c[9] = {-21, 14, 39, 54, 59, 54, 39, 14, -21};  // / 231
    const int T = static_cast<int>(u.size());
    const Eigen::ArrayXf raw = u;
    auto at = [&](int i) { return i < 0 ? past[4 + i] : raw[std::min(i, T - 1)]; };
    for (int t = 0; t < T; ++t) {
      float sum = 0;
      for (int j = -4; j <= 4; ++j) sum += c[j + 4] * at(t + j);
      u[t] = sum / 231;
    }
  }

  void remember(const Command& c) {
    for (int i = 0; i < 3; ++i) hist_v[i] = hist_v[i + 1], hist_w[i] = hist_w[i + 1];
    hist_v[3] = static_cast<float>(c.v);
    hist_w[3] = static_cast<float>(c.w);
  }
  void reset() {
    u_v.setZero();
    u_w.setZero();
    std::fill(std::begin(hist_v), std::end(hist_v), 0.0f);
    std::fill(std::begin(hist_w), std::end(hist_w), 0.0f);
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
    m.reset();
    return Command{0, 0, false, "the robot's state is not a number: stopping"};
  }
  if (!finite(goal.x) || !finite(goal.y)) return Command{0, 0, false, "the goal is not a number: stopping"};
  // A slowdown starts from the speed the robot has, not from an admissible
  // speed above it that it never reached: the S-curve then ends sooner.
  if (m.lim.mode == LimitMode::Smooth && m.limit < m.admissible && s.v < m.admissible &&
      m.admissible_rate >= 0)
    m.admissible = std::max(m.limit, s.v), m.admissible_rate = 0;
  m.update_admissible();
  m.shift();
  // Below cfg.gentle_below, the noise on v and the acceleration critic
  // scale with the limit (mppi.h).
  const double gentle = m.cfg.gentle_below > 0 && m.limit > 0 && m.limit < m.cfg.gentle_below
                            ? m.limit / m.cfg.gentle_below
                            : 1.0;
  KernelArgs sa;
  m.sample(sa, gentle);
  CriticParams p = m.cfg.critics;
  p.accel /= gentle;
  Vec2 target = carrot(path, s.pos, goal, std::max(1.0, m.cfg.steps * m.cfg.dt * p.lookahead_speed));
  m.prepare(path, people, s.pos);
  sa.s = s;
  sa.robot = m.cfg.robot;
  sa.dt = static_cast<float>(m.cfg.dt);
  sa.steps = m.cfg.steps;
  sa.world = &m.world;
  sa.walls = &m.walls;
  sa.p = &p;
  m.looks.prepare(m.near, m.cfg.robot.radius, p, m.cfg.steps, static_cast<float>(m.cfg.dt));
  sa.people = &m.looks;
  sa.local = &m.local;
  sa.target = target;
  sa.radius = m.cfg.robot.radius;
  sa.admissible = m.admissible;
  // The path-angle critic while the robot faces away from the target; near
  // the goal, the goal-angle critic instead (its heading matters, the way
  // to it no longer does).
  Vec2 d = target - s.pos;
  double l = sim::length(d);
  sa.goal_angle = std::isfinite(goal_heading) && sim::length(goal - s.pos) <= p.goal_angle_within;
  sa.path_angle = !sa.goal_angle && l > 1e-9 &&
                  std::acos(std::clamp((std::cos(s.heading) * d.x + std::sin(s.heading) * d.y) / l, -1.0, 1.0)) >
                      p.path_angle_from;
  sa.goal_heading = sa.goal_angle ? goal_heading : 0;
  sa.iv = static_cast<float>(1 / (m.cfg.v_std * gentle * m.cfg.v_std * gentle));  // the noise sampled
  sa.iw = static_cast<float>(1 / (m.cfg.w_std * m.cfg.w_std));
  sa.gamma = static_cast<float>(m.cfg.gamma);
  sa.inv_temperature = static_cast<float>(1 / m.cfg.temperature);
  sa.sums = m.sums.data();
  m.roll_and_score(sa);
  m.update();
  m.stats.people_scored = static_cast<int>(m.near.size());
  m.stats.path_angle = sa.path_angle;
  m.stats.goal_angle = sa.goal_angle;
  m.stats.critics_active = 2 + (p.accel > 0 ? 1 : 0) + (m.local.empty() ? 0 : 1) + (m.world.walls.empty() ? 0 : 1) +
                           (m.near.empty() ? 0 : 1) + (sa.path_angle ? 1 : 0) + (sa.goal_angle ? 1 : 0);
  cmd.v = std::clamp(static_cast<double>(m.u_v[0]), m.limit > 0 ? std::min(m.v_min(), 0.0) : 0.0, m.admissible);
  cmd.w = std::clamp(static_cast<double>(m.u_w[0]), -m.w_max(), m.w_max());
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) {  // never a NaN command
    m.reset();
    return Command{0, 0, false, "the controller produced no finite command: stopping"};
  }
  m.remember(cmd);
  return cmd;
}

const CycleStats& Mppi::last_stats() const { return impl_->stats; }

const char* Mppi::kernel_isa() {
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
  return __builtin_cpu_supports("avx512f") ? "avx512f" : __builtin_cpu_supports("avx2") ? "avx2" : "sse2";
#else
  return "portable";
#endif
}

}  // namespace norm::nav
