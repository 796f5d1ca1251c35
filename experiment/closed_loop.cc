#include "experiment/closed_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "experiment/binding.h"
#include "nav/mppi.h"
#include "nav/planner.h"
#include "nav/velocity_smoother.h"
#include "nav/waypoint.h"
#include "runtime/network.h"
#include "sim/crowd.h"
#include "sim/robot.h"

namespace norm::exp {
namespace {

// One seed per part of the run, from the run's seed, so that adding a
// random draw to one part does not shift the others.
std::uint64_t sub_seed(std::uint64_t seed, std::uint64_t part) {
  sim::Random r(seed * 0x100000001b3ull + part);
  return r.next() | 1;
}

}  // namespace

std::string check_norms(const rt::NetworkPtr& norms, const std::string& name) {
  rt::Agent agent(norms);
  PerceptionBinding b;
  std::vector<std::string> errors;
  b.bind(agent, name, errors);
  std::string out;
  for (const std::string& e : errors) out += e + "\n";
  return out;
}

RunResult run_closed_loop(const RunSpec& spec) {
  auto t0 = std::chrono::steady_clock::now();
  const sim::Scenario& sc = *spec.scenario;
  const LoopConfig& cfg = spec.config;
  RunResult r;
  r.scenario = spec.scenario_name.empty() ? sc.name : spec.scenario_name;
  r.system = system_name(spec.system);
  r.norms = spec.norms_name;
  r.seed = spec.seed;

  rt::AgentOptions ao;
  ao.seed = sub_seed(spec.seed, 1);
  ao.timing = false;
  ao.jit = cfg.jit;
  rt::Agent agent(spec.norms, ao);
  PerceptionBinding binding;
  std::vector<std::string> errors;
  if (!binding.bind(agent, spec.norms_name, errors)) {
    for (const std::string& e : errors) r.error += e + "\n";
    return r;
  }
  // The reference norms, when they are not the driving ones.
  std::optional<rt::Agent> reference;
  PerceptionBinding reference_binding;
  NavSettings reference_settings;
  if (spec.reference) {
    reference.emplace(spec.reference, ao);
    if (!reference_binding.bind(*reference, spec.reference_name, errors)) {
      for (const std::string& e : errors) r.error += e + "\n";
      return r;
    }
    r.norms += " (violations against " + spec.reference_name + ")";
  }
  const rt::Network& net = agent.network();
  for (std::uint32_t op = 0; op < net.operators.size(); ++op)
    r.trace.operators.emplace_back(agent.operator_name(op));
  for (int k = 0; k <= static_cast<int>(rt::OutcomeKind::None); ++k)
    r.trace.outcomes.emplace_back(rt::outcome_text(static_cast<rt::OutcomeKind>(k)));

  sim::Crowd crowd(sc, {}, sub_seed(spec.seed ^ sc.seed, 2));
  sim::PerceptionConfig pc = cfg.perception;
  pc.seed = sub_seed(spec.seed, 3);
  sim::Perception perception(pc);
  // The robot's geometry and limits, from the scenario, for the base, the
  // controller, the smoother and the planner alike.
  const sim::RobotLimits& lim = sc.robot.limits;
  sim::RobotPlant robot({sc.robot.start, sc.robot.heading, 0, 0}, lim);
  nav::PlannerConfig plc;
  plc.robot_radius = lim.radius;
  nav::GlobalPlanner planner(sc.world, plc);
  nav::MppiConfig mc = cfg.mppi;
  mc.robot = lim;
  mc.samples = cfg.samples;
  mc.steps = cfg.steps;
  mc.dt = cfg.control_period;
  mc.threads = cfg.threads;
  mc.seed = sub_seed(spec.seed, 4);
  nav::SpeedLimitConfig lc;
  lc.mode = spec.system == System::NormsSmooth ? nav::LimitMode::Smooth : nav::LimitMode::Immediate;
  nav::Mppi mppi(sc.world, mc, lc);
  nav::SmootherConfig smc = cfg.smoother;
  smc.dt = cfg.control_period;
  smc.accel = std::min(smc.accel, lim.accel);
  smc.decel = std::min(smc.decel, lim.decel);
  smc.emergency_decel = lim.decel;
  smc.omega_accel = std::min(smc.omega_accel, lim.alpha);
  nav::VelocitySmoother smoother(smc);

  const double dt = sc.time_step;
  const long sub = std::max(1L, std::lround(cfg.control_period / dt));
  const long max_cycles =
      static_cast<long>(std::ceil(sc.duration / (dt * static_cast<double>(sub))));
  const long snap_every =
      cfg.snapshot_every > 0
          ? std::max(1L, std::lround(cfg.snapshot_every / (dt * static_cast<double>(sub))))
          : 0;
  const std::size_t followed = crowd.followed();
  r.trace.followed = followed;
  const bool has_person = followed < crowd.people().size();
  nav::PersonPose pose;
  if (has_person) {
    pose.pos = crowd.people()[followed].body.pos;
    sim::Vec2 d = sc.person.path[1] - sc.person.path[0];
    double l = sim::length(d);
    pose.heading = l > 0 ? d * (1 / l) : sim::Vec2{1, 0};
  }
  std::vector<sim::Body> bodies, near;
  sim::Percept percept;  // the latest, of the norms (and, sharing it, of the navigator)
  std::vector<sim::Body> others(1);
  NavSettings settings;
  nav::Plan plan;
  sim::Vec2 planned_for;
  long next_plan = 0;
  double limit = -1, still_since = -1, t = 0;
  r.trace.samples.reserve(static_cast<std::size_t>(max_cycles) + 1);

  // One decision of an agent on the latest perception at time t; null: the
  // frame was refused (r.error says why).
  auto decide = [&](rt::Agent& a, PerceptionBinding& b, const std::string& name) -> const rt::Decision* {
    if (rt::Status s = b.write(a, percept); !s.ok()) {
      r.error = fmt::format("{}: error: the perception frame at {:.2f} s: {}\n", name, t, s.error);
      return nullptr;
    }
    a.set_time(t);
    return &a.step();
  };
  for (long cycle = 0; cycle < max_cycles; ++cycle) {
    if (spec.cancel && spec.cancel->load(std::memory_order_relaxed)) {
      r.cancelled = true;
      return r;
    }
    const sim::RobotState& rs = robot.state();
    // Perceive and decide: the reference norms every `decision_every` cycles.
    if (cycle % std::max(1, cfg.decision_every) == 0) {
      percept = perception.perceive(sc.world, robot.body(), crowd);
      const rt::Decision* step = decide(agent, binding, spec.norms_name);
      if (!step) return r;
      ++r.decisions;
      if (!step->error.empty() && r.decision_errors++ == 0)
        r.first_decision_error = fmt::format("at {:.2f} s: {}", t, step->error);
      settings = binding.read(agent);
      if (reference) {
        if (!decide(*reference, reference_binding, spec.reference_name)) return r;
        reference_settings = reference_binding.read(*reference);
      }
    }
    const rt::Decision& d = agent.last();
    NavSettings use = settings;
    if (!norm_driven(spec.system)) {
      use.max_speed = spec.system == System::BaselineSlow ? cfg.slow_speed : cfg.fast_speed;
      use.follow_distance = cfg.follow_distance;
      use.waypoint = nav::WaypointMode::Behind;
    }
    if (use.max_speed != limit) {
      limit = use.max_speed;
      mppi.set_speed_limit(limit);  // <= 0 stops the robot: a norm may ask for that
    }
    // The waypoint from the followed person's pose.
    sim::Vec2 goal = rs.pos;
    if (has_person) {
      const sim::Pedestrian& person = crowd.people()[followed];
      pose.pos = person.body.pos;
      double s = sim::length(person.body.vel);
      // The way they walk; a person standing still (nudged by the crowd or
      // the robot) keeps the heading they had, so the waypoint stays put.
      // Once arrived they walk no more: the robot coming round to their
      // front pushes them aside, and a heading taken from that push would
      // put their front on the far side, for the robot to circle to.
      if (s > cfg.walking_speed && !person.arrived) pose.heading = person.body.vel * (1 / s);
      goal = nav::waypoint(planner, pose, use.waypoint, use.follow_distance);
    }
    near.clear();
    if (cfg.nav_shares_perception) {
      for (const sim::PerceivedAgent& a : percept.agents)
        if (!(a.target && a.interaction == sim::Interaction::Lost) && sim::length(a.pos - rs.pos) < cfg.people_range)
          near.push_back(sim::Body{a.pos, a.vel, sc.body_radius});
    } else {
      for (const sim::Pedestrian& p : crowd.people())
        if (sim::length(p.body.pos - rs.pos) < cfg.people_range) near.push_back(p.body);
    }
    // Replanned when the waypoint has moved, or once a second (people move):
    // Nav2's follow-a-moving-goal tree replans at about 1 Hz.
    if (cycle == next_plan || sim::length(goal - planned_for) > cfg.replan_distance) {
      plan = planner.plan(rs.pos, goal, near);
      planned_for = goal;
      next_plan = cycle + std::max(1L, std::lround(cfg.replan_period / cfg.control_period));
    }
    // At the waypoint, face the way the person walks (behind them) or face
    // them (in front): the goal-angle critic.
    double goal_heading = std::numeric_limits<double>::quiet_NaN();
    if (has_person) {
      sim::Vec2 face =
          use.waypoint == nav::WaypointMode::InFront ? pose.heading * -1.0 : pose.heading;
      goal_heading = std::atan2(face.y, face.x);
    }
    nav::Command cmd = mppi.compute(rs, plan.path, goal, near, goal_heading);
    // The same smoother after the controller in every system; a stop (an
    // error, or a limit of 0) is an emergency stop.
    nav::VelocitySmoother::Out out =
        smoother.step(cmd.v, cmd.w, rs.v, rs.omega, !cmd.ok || limit <= 0);
    // The world moves for one control period under that command.
    for (long k = 0; k < sub; ++k) {
      others[0] = robot.body();
      crowd.step(dt, others);
      bodies.clear();
      for (const sim::Pedestrian& p : crowd.people()) bodies.push_back(p.body);
      robot.step(out.v, out.w, dt, sc.world, bodies);
      t += dt;
    }
    const sim::RobotState& after = robot.state();
    Sample q;
    q.t = t;
    q.x = after.pos.x, q.y = after.pos.y, q.heading = after.heading, q.v = after.v,
    q.w = after.omega;
    q.limit = limit;
    q.cmd_v = cmd.v;
    q.ess = mppi.last_stats().ess;
    q.admissible = mppi.admissible_speed();
    q.norm_limit = reference ? reference_settings.max_speed : settings.max_speed;
    q.goal_x = goal.x, q.goal_y = goal.y;
    q.op = d.selected == rt::kNoId ? -1 : static_cast<std::int32_t>(d.selected);
    q.outcome = static_cast<std::uint8_t>(d.outcome);
    for (std::uint32_t o : d.involved)
      if (o < 64) q.involved |= std::uint64_t{1} << o;
    for (std::size_t i = 0; i < crowd.people().size(); ++i) {
      double dist = sim::length(crowd.people()[i].body.pos - after.pos);
      if (i == followed)
        q.target_distance = dist;
      else
        q.nearest = std::min(q.nearest, dist);
    }
    q.person_arrived = has_person && crowd.people()[followed].arrived;
    r.trace.samples.push_back(q);
    if (snap_every && cycle % snap_every == 0) {
      Snapshot sn;
      sn.t = t;
      for (const sim::Pedestrian& p : crowd.people()) sn.people.push_back(p.body.pos);
      std::size_t stride = std::max<std::size_t>(1, plan.path.size() / 24);
      for (std::size_t k = 0; k < plan.path.size(); k += stride) sn.path.push_back(plan.path[k]);
      if (!plan.path.empty() && !(sn.path.back() == plan.path.back()))
        sn.path.push_back(plan.path.back());
      r.trace.snapshots.push_back(std::move(sn));
    }
    // Settled: the person has arrived, the robot is at its waypoint and at rest.
    bool at_rest = q.person_arrived && std::fabs(after.v) < cfg.settle_speed &&
                   sim::length(after.pos - goal) < cfg.settle_radius;
    if (!at_rest)
      still_since = -1;
    else if (still_since < 0)
      still_since = t;
    if (still_since >= 0 && t - still_since >= cfg.settle_time - 1e-9) {
      r.settled = true;
      break;
    }
  }
  r.simulated = t;
  double duration = r.settled ? still_since : t;
  MetricParams mp = cfg.metrics;
  mp.robot_radius = lim.radius;
  mp.person_radius = sc.body_radius;
  r.metrics = compute_metrics(
      r.trace, duration, r.settled,
      static_cast<double>(robot.wall_collisions() + robot.people_collisions()), mp);
  r.metrics.contacts_robot_moving = robot.people_collisions_robot_moving();
  r.metrics.contacts_people_moving = robot.people_collisions() - robot.people_collisions_robot_moving();
  r.metrics.wall_contacts = robot.wall_collisions();
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace norm::exp
