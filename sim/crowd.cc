#include "sim/crowd.h"

#include "sim/random.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace norm::sim {

Crowd::Crowd(const Scenario& sc, SocialForceParams params, std::uint64_t seed)
    : sc_(sc), p_(params), specs_(sc.pedestrians) {
  Random rng(seed ? seed : sc.seed);  // people differ: each desired speed is drawn around the scenario's
  queues_.resize(sc.queues.size());
  followed_ = specs_.size();
  if (sc.person.path.size() >= 2) {
    PedestrianSpec f;
    f.start = sc.person.path[0];
    for (std::size_t k = 1; k < sc.person.path.size(); ++k) f.waypoints.push_back({sc.person.path[k], 0.3});
    f.speed = sc.person.speed;
    f.queue = sc.person.queue;
    f.queue_after = sc.person.queue_after < 0 ? -1 : sc.person.queue_after - 1;  // path point k is waypoint k-1
    f.loop = false;
    specs_.push_back(f);
  }
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const PedestrianSpec& s = specs_[i];
    Pedestrian p;
    p.body.pos = s.start;
    p.body.radius = sc.body_radius;
    p.speed = s.speed * (1 + p_.speed_spread * rng.gaussian());
    p.standing = s.standing;
    for (std::size_t q = 0; q < sc.queues.size(); ++q)
      if (sc.queues[q].name == s.queue) p.queue = static_cast<int>(q);
    p.followed = i == followed_;
    people_.push_back(p);
  }
  // People with a queue and no waypoints join at once, in index order.
  for (std::size_t i = 0; i < people_.size(); ++i)
    if (people_[i].queue >= 0 && specs_[i].waypoints.empty())
      queues_[static_cast<std::size_t>(people_[i].queue)].push_back(i);
  force_.resize(people_.size());
}

bool Crowd::in_queue(std::size_t i) const {
  int q = people_[i].queue;
  if (q < 0) return false;
  const auto& m = queues_[static_cast<std::size_t>(q)];
  return std::find(m.begin(), m.end(), i) != m.end();
}

Vec2 Crowd::queue_slot(std::size_t q, std::size_t k) const {
  const QueueSpec& qs = sc_.queues[q];
  Vec2 dir{std::cos(qs.direction), std::sin(qs.direction)};
  return qs.head + dir * (qs.spacing * static_cast<double>(k));
}

namespace {
Vec2 toward(Vec2 from, Vec2 to, double speed, double slow_within) {
  Vec2 d = to - from;
  double len = length(d);
  if (len < 1e-9) return {};
  double v = slow_within > 0 ? speed * std::min(1.0, len / slow_within) : speed;
  return d * (v / len);
}
std::size_t position_in(const std::vector<std::size_t>& v, std::size_t x) {
  return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
}
}  // namespace

Vec2 Crowd::desired_velocity(std::size_t i, const std::vector<Body>& others) const {
  const Pedestrian& p = people_[i];
  const PedestrianSpec& s = specs_[i];
  // The reactive person (an option; the thesis's person keeps its pace and
  // names that as a limitation) waits while the robot is too far behind.
  if (p.followed && sc_.person.wait_for_robot > 0 && !others.empty() && !in_queue(i) &&
      length(others[0].pos - p.body.pos) > sc_.person.wait_for_robot)
    return {};
  if (p.standing) return toward(p.body.pos, s.start, p.speed > 0 ? p.speed : 0.5, p_.arrival_slowdown);
  if (p.queue >= 0 && !p.done_queue) {
    const auto& members = queues_[static_cast<std::size_t>(p.queue)];
    std::size_t k = position_in(members, i);
    // Moving up in a queue is a step or two at a normal pace, however slowly
    // the person strolls otherwise (a 0.3 m/s walker would be held off its
    // place by its neighbours and never be served).
    if (k < members.size())
      return toward(p.body.pos, queue_slot(static_cast<std::size_t>(p.queue), k), std::max(p.speed, p_.queue_step_speed),
                    p_.arrival_slowdown);
  }
  if (p.arrived) return toward(p.body.pos, s.waypoints.back().at, p.speed, p_.arrival_slowdown);
  if (!s.waypoints.empty()) return toward(p.body.pos, s.waypoints[p.next].at, p.speed, 0);
  return toward(p.body.pos, s.start, p.speed, p_.arrival_slowdown);
}

void Crowd::build_grid(const std::vector<Body>& others) {
  all_.clear();
  for (const Pedestrian& p : people_) all_.push_back(p.body);
  all_.insert(all_.end(), others.begin(), others.end());
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Body& b : all_) x0 = std::min(x0, b.pos.x), y0 = std::min(y0, b.pos.y), x1 = std::max(x1, b.pos.x), y1 = std::max(y1, b.pos.y);
  if (all_.empty()) return;
  // Cells of the neighbour range; people spread over a huge area get
  // coarser cells instead of a grid of billions (more candidates per cell,
  // the same forces).
  double cs = p_.neighbour_range;
  double cells = ((x1 - x0) / cs + 1) * ((y1 - y0) / cs + 1), budget = 4.0 * static_cast<double>(all_.size()) + 1024;
  if (cells > budget) cs *= std::sqrt(cells / budget);
  grid_cell_ = cs;
  grid_origin_ = {x0, y0};
  grid_nx_ = static_cast<long>((x1 - x0) / cs) + 1;
  grid_ny_ = static_cast<long>((y1 - y0) / cs) + 1;
  cell_start_.assign(static_cast<std::size_t>(grid_nx_ * grid_ny_ + 1), 0);
  auto cell = [&](Vec2 p) {
    long cx = static_cast<long>((p.x - x0) / cs), cy = static_cast<long>((p.y - y0) / cs);
    return static_cast<std::size_t>(cy * grid_nx_ + cx);
  };
  for (const Body& b : all_) ++cell_start_[cell(b.pos) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.assign(all_.size(), 0);
  std::vector<std::uint32_t>& fill = cell_fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < all_.size(); ++i) cell_items_[fill[cell(all_[i].pos)]++] = i;  // stable: index order
}

void Crowd::step(double dt, const std::vector<Body>& others) {
  // Goals first (in index order: who joins a queue first stands first).
  for (std::size_t i = 0; i < people_.size(); ++i) {
    Pedestrian& p = people_[i];
    const PedestrianSpec& s = specs_[i];
    if (p.standing || p.arrived || s.waypoints.empty() || in_queue(i)) continue;
    if (length(p.body.pos - s.waypoints[p.next].at) >= s.waypoints[p.next].radius) continue;
    std::size_t reached = p.next, last = s.waypoints.size() - 1;
    std::size_t join_at = s.queue_after < 0 ? last : static_cast<std::size_t>(s.queue_after);
    if (p.queue >= 0 && !p.done_queue && reached == join_at) queues_[static_cast<std::size_t>(p.queue)].push_back(i);
    if (reached < last) p.next = reached + 1;
    else if (s.loop) p.next = 0, p.done_queue = false;  // a new round: it may queue again
    else p.arrived = true;
  }
  build_grid(others);
  double cs = grid_cell_;
  // others[0], when given, is the robot (see step()'s comment in crowd.h)
  const std::size_t robot = others.empty() ? all_.size() : people_.size();
  clear_.resize(people_.size());
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const Body& me = people_[i].body;
    Vec2 f = driving_force(desired_velocity(i, others), me.vel, p_);
    if (!sc_.world.walls.empty()) {
      double c = clear_[i] = sc_.world.field.clearance(me.pos);
      if (c <= me.radius + 6 * p_.wall_range) f = f + wall_force(c, sc_.world.field.gradient(me.pos), me.radius, p_);
    }
    long cx = static_cast<long>((me.pos.x - grid_origin_.x) / cs), cy = static_cast<long>((me.pos.y - grid_origin_.y) / cs);
    for (long y = std::max(0L, cy - 1); y <= std::min(grid_ny_ - 1, cy + 1); ++y)
      for (long x = std::max(0L, cx - 1); x <= std::min(grid_nx_ - 1, cx + 1); ++x) {
        std::size_t c = static_cast<std::size_t>(y * grid_nx_ + x);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          std::uint32_t j = cell_items_[k];
          if (j == i) continue;
          f = f + agent_force(me, all_[j], p_);
          if (j == robot) f = f + robot_force(me, all_[j], p_);
        }
      }
    force_[i] = f;
  }
  // Everyone moves from the same frozen state.
  for (std::size_t i = 0; i < people_.size(); ++i) {
    Body& b = people_[i].body;
    b.vel = b.vel + force_[i] * dt;
    double cap = p_.max_speed_factor * std::max(people_[i].speed, 0.5);
    double v = length(b.vel);
    if (v > cap) b.vel = b.vel * (cap / v);
    Vec2 next = b.pos + b.vel * dt;
    if (!sc_.world.walls.empty()) {
      // Walls are hard: a crowd pushing harder than the wall force still
      // does not get through. Near a wall, a step that would cross one is
      // not taken, and a body is kept a little off the wall's line.
      const DistanceField& f = sc_.world.field;
      // (the frozen step's position: its clearance is known)
      if (clear_[i] < b.radius + length(b.vel) * dt + 0.1 && sc_.world.blocked(b.pos, next)) {
        next = b.pos;
        b.vel = {};
      }
      double c = f.clearance(next), keep = 0.5 * b.radius;
      if (c < keep) {
        Vec2 g = f.gradient(next);
        next = next + g * (keep - c);
        double into = -dot(b.vel, g);
        if (into > 0) b.vel = b.vel + g * into;
      }
    }
    b.pos = next;
  }
  advance_queues(dt);
}

void Crowd::advance_queues(double dt) {
  for (std::size_t q = 0; q < queues_.size(); ++q) {
    auto& members = queues_[q];
    if (members.empty()) continue;
    Pedestrian& first = people_[members.front()];
    // At the counter: within half a metre of the head (a robot waiting close
    // behind may keep the person from standing exactly on it).
    if (length(first.body.pos - queue_slot(q, 0)) > p_.at_queue_head) continue;
    first.served += dt;
    if (first.served < sc_.queues[q].service_time) continue;
    // Served: it leaves, the others move up.
    first.done_queue = true;
    first.served = 0;
    members.erase(members.begin());
  }
}

std::uint64_t Crowd::hash() const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const Pedestrian& p : people_)
    for (double v : {p.body.pos.x, p.body.pos.y, p.body.vel.x, p.body.vel.y}) {
      unsigned char bytes[8];
      std::memcpy(bytes, &v, 8);
      for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    }
  return h;
}

}  // namespace norm::sim
