// `norm experiment`: scenarios x systems x seeds in closed loop, Table III
// printed, one JSON Lines record per run; `norm experiment merge` joins the
// records of shards into one table.
#pragma once

#include <string>
#include <vector>

namespace norm::cli {

struct ExperimentArgs {
  std::vector<std::string> scenarios;  // default: examples/office/scenario-0..5.yaml
  std::string systems = "baseline-slow,baseline-fast,norms,norms-smooth";
  int seeds = 3;
  std::string norms = "norms/social-speed.norm";
  bool norms_default = true;  // not named: looked for in the data folders too (data_dir.h)
  std::string reference_norms;  // the norms the violations are measured against ("": `norms`)
  int jobs = 0;                          // 0: one per core
  std::string shard;                     // "K/N": only runs K, K+N, ... (1-based); "auto" or "": Slurm's array task, if any
  std::string out_dir = "norm-results";  // results.jsonl, report.html (and traces/)
  std::string format = "text";           // text, markdown, csv, json
  bool report = true;           // write DIR/report.html
  bool traces = false;                   // write DIR/traces/SCENARIO-SYSTEM-SEED.csv
  bool trace_people = false;             // and ...-people.jsonl: everyone's position each cycle
  std::string nav_params = "examples/office/nav2_params.yaml";  // the navigator's Nav2 parameter file
  bool nav_params_default = true;  // not named: looked for in the data folders too
  int samples = 1000;                    // MPPI samples (when given: over the parameter file's batch_size)
  bool samples_given = false;
  int decision_every = 1;
  double control_rate = 20;     // Hz: MPPI and the base's commands (Nav2: 20-30); when given, over the file's
  bool control_rate_given = false;
  double noise = 0, miss = 0;  // perception: distance noise (m), miss rate
  bool quiet = false;
  bool jit = false;  // the norms in native code (the same results)
  bool resume = false;  // skip the runs whose records an earlier attempt left in OUT-DIR
  std::string stdlib_dir;
  std::string results_md;  // write docs/results.md-style Markdown here
  // "brisk": the scenario files as they are (the followed person at 0.8 m/s,
  // waiting while the robot is over 6 m behind); "thesis": the person at
  // 0.3 m/s and never waiting, as the seed states (the time limit scaled to match).
  std::string calibration = "brisk";
  std::string thesis;  // the thesis's Table III as CSV: print our rows beside it ("": not)
  std::string nav_perception = "truth";  // truth, or shared: the navigator sees people as the norms do
};
int run_experiment(const ExperimentArgs& args, const std::string& command_line);

struct MergeArgs {
  std::vector<std::string> files;
  std::string format = "text";
  std::string output;  // the joined records, in sweep order ("": none)
  std::string thesis;  // as ExperimentArgs::thesis
};
int run_merge(const MergeArgs& args);

}  // namespace norm::cli
