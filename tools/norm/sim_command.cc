#include "tools/norm/sim_command.h"

#include <cstring>
#include <cerrno>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "sim/crowd.h"
#include "sim/pedsim.h"
#include "sim/perception.h"
#include "sim/scenario.h"
#include "tools/norm/paths.h"

namespace norm::cli {

int run_sim(const SimArgs& args) {
  std::vector<std::string> errors, warnings;
  bool xml = args.scenario.size() > 4 && args.scenario.compare(args.scenario.size() - 4, 4, ".xml") == 0;
  if (!(std::isfinite(args.duration) && args.duration <= 1e7) || !(std::isfinite(args.every) && args.every > 0))
    return fmt::print(stderr, "norm: error: --duration must be a finite number of seconds up to 1e7, and --every "
                              "a positive finite number of seconds\n"),
           2;
  std::optional<sim::Scenario> sc =
      xml ? sim::load_pedsim(args.scenario, errors, warnings) : sim::load_scenario(args.scenario, errors);
  for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);
  for (const std::string& e : errors) fmt::print(stderr, "{}\n", e);
  if (!sc) {
    fmt::print(stderr, "norm: {} error{} in the scenario\n", errors.size(), errors.size() == 1 ? "" : "s");
    return 1;
  }
  std::vector<std::string> inputs = sc->sources;
  inputs.push_back(args.scenario);
  for (const auto& [out, option] : {std::pair{args.record, "--record"}, std::pair{args.frames, "--frames"}})
    if (std::string e = refuse_overwrite(out, option, inputs); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  std::ofstream record, frames;
  if (!args.record.empty()) {
    errno = 0;
    record.open(args.record);
    if (!record) return fmt::print(stderr, "norm: error: cannot write `{}`: {}\n", args.record, std::strerror(errno)), 1;
  }
  if (!args.frames.empty()) {
    errno = 0;
    frames.open(args.frames);
    if (!frames) return fmt::print(stderr, "norm: error: cannot write `{}`: {}\n", args.frames, std::strerror(errno)), 1;
  }
  sim::Crowd crowd(*sc);
  sim::PerceptionConfig pc;
  pc.seed = sc->seed;
  sim::Perception perception(pc);
  sim::Body robot{sc->robot.start, {}, sc->robot.limits.radius};
  std::vector<sim::Body> others;
  if (!args.no_robot) others.push_back(robot);  // it stands at its start: the navigator is to come
  double duration = args.duration > 0 ? args.duration : sc->duration, dt = sc->time_step;
  long steps = static_cast<long>(std::llround(duration / dt));
  long every = std::max(1L, static_cast<long>(std::llround(args.every / dt)));
  auto t0 = std::chrono::steady_clock::now();
  double arrived = -1;
  for (long k = 1; k <= steps; ++k) {
    crowd.step(dt, others);
    double t = static_cast<double>(k) * dt;
    const auto& people = crowd.people();
    if (crowd.followed() < people.size() && people[crowd.followed()].arrived && arrived < 0) arrived = t;
    if (k % every != 0) continue;
    if (record.is_open()) {
      std::string line = fmt::format("{{\"t\":{:.3f},\"people\":[", t);
      for (std::size_t i = 0; i < people.size(); ++i)
        line += fmt::format("{}{{\"id\":{},\"x\":{:.4f},\"y\":{:.4f},\"vx\":{:.4f},\"vy\":{:.4f}{}}}", i ? "," : "", i + 1,
                            people[i].body.pos.x, people[i].body.pos.y, people[i].body.vel.x, people[i].body.vel.y,
                            people[i].followed ? ",\"followed\":true" : "");
      line += "]";
      if (!args.no_robot)  // it stands at its start: `norm sim` has no navigator
        line += fmt::format(",\"robot\":{{\"x\":{:.4f},\"y\":{:.4f},\"heading\":{:.4f},\"vx\":0,\"vy\":0,"
                            "\"radius\":{:.3f}}}",
                            robot.pos.x, robot.pos.y, sc->robot.heading, robot.radius);
      record << line << "}\n";
    }
    if (frames.is_open() && !args.no_robot) {
      sim::Percept p = perception.perceive(sc->world, robot, crowd);
      std::string line = fmt::format("{{\"time\":{:.3f},\"environment\":{{\"topology\":\"{}\",\"density\":\"{}\"}},\"agent\":[",
                                     t, sim::topology_name(p.topology), p.crowded ? "crowded" : "sparse");
      for (std::size_t i = 0; i < p.agents.size(); ++i) {
        const sim::PerceivedAgent& a = p.agents[i];
        line += fmt::format("{}{{\"id\":{},\"target\":{},\"interaction\":\"{}\",\"distance\":{:.4f}}}", i ? "," : "", a.id,
                            a.target, sim::interaction_name(a.interaction), a.distance);
      }
      frames << line << "]}\n";
    }
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(stderr, "{}: {} people, {} steps of {} s ({} s simulated)\n", sc->name, crowd.people().size(), steps, dt,
             duration);
  // The hash is the same for the same seed on one build; libm's exp may
  // round differently on another machine, so it is printed on request.
  if (args.hash) fmt::print(stderr, "{}: final state hash {:016x}\n", sc->name, crowd.hash());
  if (args.timing)
    fmt::print(stderr, "{}: {:.3f} s of computing: {:.4f} ms per step\n", sc->name, secs,
               1000 * secs / static_cast<double>(steps));
  if (crowd.followed() < crowd.people().size())
    fmt::print(stderr, "{}: the followed person {}\n", sc->name,
               arrived >= 0 ? fmt::format("arrived after {:.1f} s", arrived)
               : !args.no_robot && sc->person.wait_for_robot > 0
                   ? fmt::format("did not arrive: in `norm sim` the robot stands at its start (no navigator), and "
                                 "the person waits while it is over {} m behind (`norm experiment` drives the robot; "
                                 "--no-robot leaves it out)",
                                 sc->person.wait_for_robot)
                   : std::string("did not arrive"));
  return 0;
}

}  // namespace norm::cli
