// The closed loop of an experiment: each control cycle, perception ->
// working-memory frame -> decision (the runtime) -> speed limit, follow
// distance and waypoint -> global plan and MPPI -> the robot's base; the
// crowd moves; repeat, until the followed person has arrived and the robot
// has settled at its waypoint, or the scenario's time runs out.
//
// The reference norms run in every system, the baselines included: their
// ^max-speed is the "ideal social speed" the violations are measured
// against (thesis, Table III), while only the norm-driven systems obey it.
#pragma once

#include <atomic>

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/metrics.h"
#include "experiment/system.h"
#include "experiment/trace.h"
#include "nav/mppi.h"
#include "nav/velocity_smoother.h"
#include "norm/agent.h"
#include "sim/perception.h"
#include "sim/scenario.h"

namespace norm::exp {

struct LoopConfig {
  double control_period = 0.05;   // s: MPPI and the base's command (Nav2's controller at 20 Hz)
  int decision_every = 1;         // control cycles per decision (1: every cycle, as in the thesis)
  int samples = 1000;             // MPPI samples (Nav2's default)
  int steps = 56;                 // MPPI time steps of control_period (Nav2's default)
  int threads = 1;                // MPPI threads (the same result for any number)
  double slow_speed = 0.4;        // m/s: baseline-slow's fixed limit
  double fast_speed = 1.0;        // m/s: baseline-fast's fixed limit
  double follow_distance = 1.2;   // m: the baselines' waypoint behind the person
  double settle_radius = 0.8;     // m: settled when this close to the waypoint ...
  double settle_speed = 0.05;     // m/s: ... slower than this ...
  double settle_time = 1.0;       // s: ... for this long, after the person arrived
  double walking_speed = 0.2;     // m/s: the person's heading is updated only while faster
  double replan_period = 1.0;     // s between global plans ...
  double replan_distance = 0.25;  // m: ... or sooner, when the waypoint moved this far
  double people_range = 8.0;      // m: people farther away are not given to the navigator
  // The navigator sees people through the norms' perception (line of sight,
  // the same distance noise and misses) instead of the simulator's truth.
  bool nav_shares_perception = false;
  double snapshot_every = 0;      // s between the replay's snapshots (0: none)
  nav::SmootherConfig smoother;  // the velocity smoother, the same in every system
  // MPPI's tuning: temperature, gamma, the noise and the critics (a Nav2
  // parameter file's; the run sets the robot, samples, steps, period,
  // threads and seed from the fields above and the scenario).
  nav::MppiConfig mppi;
  bool jit = false;  // the norms' network in native code (runtime/jit; the same decisions)
  sim::PerceptionConfig perception;  // its seed is drawn from the run's seed
  MetricParams metrics;
};

struct RunSpec {
  const sim::Scenario* scenario = nullptr;
  std::string scenario_name;  // for the tables ("office-1")
  System system = System::Norms;
  std::uint64_t seed = 1;  // the run's seed: crowd, perception, MPPI and selection draw from it
  rt::NetworkPtr norms;    // drives the norm systems; the reference for every system
  std::string norms_name;  // the norm file, for messages
  // When set: the norms whose ^max-speed the violations are measured
  // against instead (run beside `norms` on the same perception), so that
  // two norm bases are compared on one reference.
  rt::NetworkPtr reference;
  std::string reference_name;
  LoopConfig config;
  // When set and true, the run stops at its next control cycle with
  // `cancelled` (an interrupted sweep: SIGINT, SIGTERM, SIGHUP).
  const std::atomic<bool>* cancel = nullptr;
};

struct RunResult {
  std::string scenario, system, norms;
  std::uint64_t seed = 0;
  Metrics metrics;
  Trace trace;
  bool settled = false;
  double simulated = 0;  // s
  double wall = 0;       // s of computing
  std::uint64_t decisions = 0;
  std::uint64_t decision_errors =
      0;                             // cycles whose decision reported an error (runaway rules, ...)
  std::string first_decision_error;  // "at 12.35 s: ..."
  std::string error;  // set when the run could not start (the metrics are then empty)
  bool cancelled = false;  // stopped by RunSpec::cancel: its metrics are of no use
};

// Checks the norms against perception (errors before the run starts) and
// runs. Deterministic: the same spec gives the same result, bit for bit.
RunResult run_closed_loop(const RunSpec& spec);

// Only the schema check: "" or the errors, one per line.
std::string check_norms(const rt::NetworkPtr& norms, const std::string& name);

}  // namespace norm::exp
