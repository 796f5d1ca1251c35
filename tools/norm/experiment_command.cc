#include "tools/norm/experiment_command.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <sstream>
#include <thread>

#include "experiment/closed_loop.h"
#include "experiment/merge.h"
#include "experiment/provenance.h"
#include "experiment/thesis.h"
#include "experiment/report.h"
#include "experiment/sweep.h"
#include "experiment/table.h"
#include "nav/nav2_params.h"
#include "norm/compile.h"
#include "runtime/jit/jit.h"
#include "sim/pedsim.h"
#include "sim/scenario.h"
#include "sim/text_file.h"
#include "tools/norm/data_dir.h"
#include "tools/norm/interrupt.h"
#include "tools/norm/json.h"
#include "tools/norm/paths.h"
#include "tools/norm/records.h"

namespace norm::cli {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string calibration_note(const std::vector<exp::RunRecord>& records) {
  if (records.empty()) return "";
  std::string out = records[0].calibration == "thesis"
                        ? "; calibration `thesis`: the followed person at 0.3 m/s, not waiting, as the thesis states"
                        : "; calibration `brisk`: the followed person at 0.8 m/s, waiting while the robot is over "
                          "6 m behind (the thesis: 0.3 m/s, never waiting)";
  if (records[0].nav_perception == "shared")
    out += "; the navigator sees people only through the norms' perception";
  return out;
}

std::string print_tables(const std::vector<exp::RunRecord>& records, exp::TableFormat f,
                         const std::vector<exp::ThesisRow>& thesis) {
  std::vector<exp::TableRow> rows = exp::aggregate(records);
  std::string out;
  if (f == exp::TableFormat::Csv) {  // one table: a row a scenario and system, every metric (docs/metrics.md)
    std::vector<std::string> all = exp::table3_columns();
    for (const auto* more : {&exp::social_columns(), &exp::decision_columns()})
      all.insert(all.end(), more->begin(), more->end());
    return exp::render_table(rows, all, f, true, "");
  }
  if (f == exp::TableFormat::Json) {
    out += "{\"table3\":" + exp::render_table(rows, exp::table3_columns(), f, true, "");
    out += ",\"social\":" + exp::render_table(rows, exp::social_columns(), f, true, "");
    out += ",\"decisions\":" + exp::render_table(rows, exp::decision_columns(), f, true, "") + "}\n";
    return out;
  }
  // The runs each row averages, as they are (a merge of unequal shards
  // may give rows of different counts).
  std::size_t lo = rows.empty() ? 0 : rows[0].runs, hi = lo;
  for (const exp::TableRow& r : rows) lo = std::min(lo, r.runs), hi = std::max(hi, r.runs);
  std::string seeds = lo == hi ? fmt::format("{} seed{}", lo, lo == 1 ? "" : "s")
                               : fmt::format("{} to {} seeds (the `runs` column)", lo, hi);
  std::string of = fmt::format(" (mean over {}, {} runs in all{})", seeds, records.size(), calibration_note(records));
  out += exp::render_table(rows, exp::table3_columns(), f, false,
                           "Table III: performance results" + of);
  out += "\n";
  out += exp::render_table(rows, exp::table3_columns(), f, true,
                           "Table III, mean ± standard deviation over seeds");
  out += "\n";
  out += exp::render_table(rows, exp::social_columns(), f, true,
                           "Social navigation metrics, mean ± standard deviation over seeds");
  out += "\n";
  out += exp::render_table(rows, exp::decision_columns(), f, true,
                           "Decisions and reconfiguration, mean ± standard deviation over seeds");
  if (f == exp::TableFormat::Text || f == exp::TableFormat::Markdown) {
    if (std::string s = exp::render_summary(rows, f); !s.empty()) out += "\n" + s;
    if (!thesis.empty()) {
      std::string title = "Beside the thesis's Table III" + calibration_note(records);
      out += "\n" + (f == exp::TableFormat::Markdown ? "### " + title + "\n\n" : title + "\n\n");
      out += exp::render_thesis_comparison(records, thesis, f);
    }
  }
  return out;
}

class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(isatty(2) != 0) {}
  void done(const exp::RunResult& r) {
    ++count_;
    simulated_ += r.simulated;
    if (quiet_) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (tty_) {
      std::size_t width = 30, filled = width * count_ / std::max<std::size_t>(1, total_);
      double eta =
          count_ ? elapsed / static_cast<double>(count_) * static_cast<double>(total_ - count_) : 0;
      fmt::print(stderr, "\r[{}{}] {}/{} runs  {:.0f} s  ETA {:.0f} s  {:.0f}x real time ",
                 std::string(filled, '#'), std::string(width - filled, '.'), count_, total_,
                 elapsed, eta, simulated_ / std::max(elapsed, 1e-9));
      if (count_ == total_) fmt::print(stderr, "\n");
    } else {
      fmt::print(stderr, "norm: run {}/{}: {} {} seed {}: {:.1f} s simulated in {:.2f} s{}\n",
                 count_, total_, r.scenario, r.system, r.seed, r.simulated, r.wall,
                 r.settled ? "" : " (did not settle)");
    }
  }

 private:
  std::size_t total_, count_ = 0;
  bool quiet_, tty_;
  double simulated_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The thesis's followed person: 0.3 m/s (section IV: "the human is already
// walking at a relatively slow speed of 0.3 m/s"), at a constant pace that
// does not wait for the robot (its stated limitation). Only the time limit
// changes with it, by the same factor as the walk, so that runs can end.
void thesis_calibration(sim::Scenario& sc) {
  const double speed = 0.3;
  if (sc.person.speed > speed) sc.duration *= sc.person.speed / speed;
  sc.person.speed = speed;
  sc.person.wait_for_robot = 0;
}

// A whole decimal number, nothing else.
bool whole(const char* s, long long& out) {
  if (!s || !*s) return false;
  const char* end = s + std::strlen(s);
  auto [p, ec] = std::from_chars(s, end, out);
  return ec == std::errc() && p == end;
}

// K/N of a Slurm job array task: SLURM_ARRAY_TASK_ID runs over
// MIN, MIN + STEP, ..., MAX (COUNT tasks), as `sbatch --array=MIN-MAX:STEP` makes it.
bool shard_from_slurm(std::size_t& k, std::size_t& n, std::string& error) {
  long long id, count, min, max, step = 1;
  const char* s_step = std::getenv("SLURM_ARRAY_TASK_STEP");
  if (!whole(std::getenv("SLURM_ARRAY_TASK_ID"), id) || !whole(std::getenv("SLURM_ARRAY_TASK_COUNT"), count) ||
      !whole(std::getenv("SLURM_ARRAY_TASK_MIN"), min) || !whole(std::getenv("SLURM_ARRAY_TASK_MAX"), max) ||
      (s_step && !whole(s_step, step))) {
    error = "the Slurm job array's SLURM_ARRAY_TASK_ID, _COUNT, _MIN, _MAX (and _STEP) are not all whole numbers";
    return false;
  }
  if (step < 1 || count < 1 || id < min || id > max || (id - min) % step != 0 || (max - min) / step + 1 != count) {
    error = fmt::format(
        "the Slurm job array's task ids are not a range MIN-MAX:STEP (id {}, min {}, max {}, step {}, count {}): "
        "submit with --array=1-N, or give --shard K/N",
        id, min, max, step, count);
    return false;
  }
  k = static_cast<std::size_t>((id - min) / step + 1);
  n = static_cast<std::size_t>(count);
  return true;
}

// --shard K/N; `auto` or nothing: the Slurm job array task's, if any;
// `auto/N`: K is the array task's id, N given (a rerun of some tasks of a
// sweep, in an array whose own count is not the sweep's).
bool parse_shard(const std::string& flag, std::size_t& k, std::size_t& n, std::string& error) {
  k = n = 1;
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (flag.rfind("auto/", 0) == 0) {
    long long nn, kk;
    if (!whole(flag.c_str() + 5, nn) || nn < 1)
      return error = fmt::format("--shard auto/N needs a whole N >= 1, not `{}`", flag), false;
    if (!whole(id, kk) || kk < 1 || kk > nn)
      return error = fmt::format("--shard {}: SLURM_ARRAY_TASK_ID must be a shard number from 1 to {}, not `{}`",
                                 flag, nn, id ? id : "(unset)"),
             false;
    k = static_cast<std::size_t>(kk), n = static_cast<std::size_t>(nn);
    fmt::print(stderr, "norm: shard {}/{} from the Slurm job array (SLURM_ARRAY_TASK_ID={})\n", k, n, id);
    return true;
  }
  if (flag.empty() || flag == "auto") {
    if (id) {
      if (!shard_from_slurm(k, n, error)) return false;
      if (n == 1)  // `sbatch --array=4`: most likely a rerun of task 4, whose sweep had more
        return error = fmt::format(
                   "this job array has one task (SLURM_ARRAY_TASK_ID={}): to rerun shard {} of a sweep of N "
                   "shards give --shard auto/N (tools/slurm/sweep.sbatch: SHARDS=N), or --shard 1/1 for the "
                   "whole sweep",
                   id, id),
               false;
      fmt::print(stderr, "norm: shard {}/{} from the Slurm job array (SLURM_ARRAY_TASK_ID={})\n", k, n, id);
      return true;
    }
    if (flag == "auto")
      return error = "--shard auto: SLURM_ARRAY_TASK_ID is not set (this is not a Slurm job array task); "
                     "give --shard K/N",
             false;
    return true;
  }
  char slash = 0;
  std::istringstream in(flag);
  if (!(in >> k >> slash >> n) || slash != '/' || !in.eof() || n < 1 || k < 1 || k > n)
    return error = fmt::format("--shard must be K/N with 1 <= K <= N, auto or auto/N, not `{}`", flag), false;
  return true;
}

// The results file of a sweep or shard. Records go to PATH.partial as runs
// finish, each a whole line written by one write(2), so a killed sweep
// keeps what it finished (and --resume goes on from it); PATH itself
// appears only when the sweep ends, with every record in the sweep's
// order, renamed over the old one in one step. So a reader (merge) never
// sees half a shard under the shard's name, and a rerun replaces only its
// own file.
class RecordFile {
 public:
  ~RecordFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  // `kept`: the records a resumed sweep already has. They are written to
  // PATH.partial.tmp, which then replaces PATH.partial in one step: a kill
  // while they are written loses none of the old ones.
  bool open(const std::string& path, const std::vector<std::string>& kept, std::string& error) {
    path_ = path;
    std::string text;
    for (const std::string& l : kept) text += l + '\n';
    if (std::string e = write_atomically(path + ".partial", text); !e.empty()) return error = e, false;
    fd_ = ::open((path + ".partial").c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) return error = fmt::format("cannot write `{}.partial`: {}", path, std::strerror(errno)), false;
    return true;
  }
  // One whole line. After a failed write nothing more is appended, so that
  // a line the failure cut is the file's last (and --resume reruns it).
  bool add(const std::string& line, std::string& error) {
    if (!failed_.empty()) return error = failed_, false;
    std::string text = line + '\n';
    for (std::size_t done = 0; done < text.size();) {
      ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return error = failed_ = fmt::format("cannot write `{}.partial`: {}", path_, std::strerror(errno)), false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  bool finish(const std::vector<std::string>& lines, std::string& error) {
    std::string text;
    for (const std::string& l : lines) text += l + '\n';
    if (std::string e = write_atomically(path_, text); !e.empty()) return error = e, false;
    ::close(fd_), fd_ = -1;
    std::error_code ec;
    std::filesystem::remove(path_ + ".partial", ec);
    return true;
  }

 private:
  std::string path_, failed_;
  int fd_ = -1;
};

using Scenarios = std::vector<std::unique_ptr<sim::Scenario>>;

// The scenarios (the calibration applied) and the norms, every problem
// reported before the first run starts; 0, or 1 when any input is bad.
// The norms' file: as named, or the default found from any directory.
std::string norms_file(const ExperimentArgs& a, std::string& error) {
  return a.norms_default ? find_data(a.norms, error) : a.norms;
}

int load_inputs(const ExperimentArgs& a, Scenarios& scenarios, rt::NetworkPtr& net, rt::NetworkPtr& reference) {
  std::vector<std::string> files = a.scenarios;
  int bad = 0;
  std::string error;
  if (files.empty())
    for (int k = 0; k <= 5; ++k) {
      std::string f = find_data(fmt::format("examples/office/scenario-{}.yaml", k), error);
      if (f.empty()) return fmt::print(stderr, "{}", error), 1;
      files.push_back(f);
    }
  std::string norms = norms_file(a, error);
  if (norms.empty()) return fmt::print(stderr, "{}", error), 1;

  for (const std::string& f : files) {
    std::vector<std::string> errors, warnings;
    bool xml = f.size() > 4 && f.compare(f.size() - 4, 4, ".xml") == 0;
    std::optional<sim::Scenario> sc = xml ? sim::load_pedsim(f, errors, warnings) : sim::load_scenario(f, errors);
    for (const std::string& e : errors) fmt::print(stderr, "{}\n", e);
    for (const std::string& w : warnings) fmt::print(stderr, "{}\n", w);
    if (!sc) {
      ++bad;
      continue;
    }
    if (sc->person.path.size() < 2) {
      fmt::print(stderr, "{}\n",
                 xml ? f + ": error: the pedsim scenario names no person to follow: mark one <agent n=\"1\" "
                           "followed=\"true\"> with its <addwaypoint>s (docs/scenarios.md); `norm sim` runs it as "
                           "it is"
                     : f + ": error: the scenario has no followed person (`person:`): nothing to follow");
      ++bad;
      continue;
    }
    if (a.calibration == "thesis") thesis_calibration(*sc);
    scenarios.push_back(std::make_unique<sim::Scenario>(std::move(*sc)));
  }
  // A norm file compiled and checked against what perception provides.
  auto load_norms = [&](const std::string& file, rt::NetworkPtr& out) {
    out = rt::compile_norm(file, error);
    std::string e = out ? exp::check_norms(out, file) : error;
    if (!e.empty()) fmt::print(stderr, "{}", e), ++bad;
  };
  load_norms(norms, net);
  if (!a.reference_norms.empty()) load_norms(a.reference_norms, reference);
  if (bad) return fmt::print(stderr, "norm: the experiment did not start\n"), 1;
  return 0;
}

// The loop's settings from the options; 0 or the exit code.
// "FILE:LINE:COL: ..." messages of one file, errors and warnings together,
// in the order of the file.
void print_by_position(const std::string& file, std::vector<std::string> errors,
                       const std::vector<std::string>& warnings) {
  errors.insert(errors.end(), warnings.begin(), warnings.end());
  auto where = [&](const std::string& m) {
    long line = 0, col = 0;
    if (m.compare(0, file.size() + 1, file + ":") == 0)
      std::sscanf(m.c_str() + file.size() + 1, "%ld:%ld", &line, &col);
    return std::pair{line, col};
  };
  std::stable_sort(errors.begin(), errors.end(),
                   [&](const std::string& x, const std::string& y) { return where(x) < where(y); });
  for (const std::string& m : errors) fmt::print(stderr, "{}\n", m);
}

// The navigator's parameters: the Nav2 parameter file, then the flags given
// over it. `text` gets the file's text, for the sweep's digest.
int nav_config(const ExperimentArgs& a, exp::LoopConfig& cfg, std::string& text) {
  std::string error;
  std::string path = a.nav_params_default ? find_data(a.nav_params, error) : a.nav_params;
  if (path.empty()) return fmt::print(stderr, "{}", error), 1;
  std::vector<std::string> errors, warnings;
  nav::NavParams p;  // the defaults, which the file then sets
  bool ok = nav::load_nav2_params(path, p, errors, warnings);
  print_by_position(path, errors, warnings);
  if (!ok) return 1;
  if (std::string e = sim::read_text_file(path, text); !e.empty()) return fmt::print(stderr, "{}: {}\n", path, e), 1;
  cfg.mppi = p.mppi;
  cfg.samples = a.samples_given ? a.samples : p.mppi.samples;
  cfg.steps = p.mppi.steps;
  cfg.control_period = 1.0 / (a.control_rate_given ? a.control_rate : p.control_rate);
  bool enabled = cfg.smoother.enabled;
  cfg.smoother = p.smoother;
  cfg.smoother.enabled = enabled;
  return 0;
}

int make_config(const ExperimentArgs& a, exp::LoopConfig& cfg, std::string& nav_text) {
  if (int rc = nav_config(a, cfg, nav_text)) return rc;
  cfg.decision_every = a.decision_every;
  if (!(a.control_rate >= 1 && a.control_rate <= 1000))
    return fmt::print(stderr, "norm: error: --control-rate must be between 1 and 1000 Hz, not {}\n", a.control_rate), 2;
  if (a.decision_every < 1) return fmt::print(stderr, "norm: error: --decision-every must be at least 1\n"), 2;
  if (a.samples < 16 || a.samples > 100000)
    return fmt::print(stderr, "norm: error: --samples must be between 16 and 100000, not {}\n", a.samples), 2;
  if (!(a.noise >= 0 && a.noise <= 10) || !(a.miss >= 0 && a.miss <= 1))
    return fmt::print(stderr, "norm: error: --noise must be in [0, 10] m and --miss in [0, 1]\n"), 2;
  cfg.jit = a.jit;
  if (a.jit && !rt::jit_available())
    return fmt::print(
               stderr,
               "norm: error: --jit: this build has no JIT (configure with -DNORM_ENABLE_JIT=ON)\n"),
           2;
  cfg.nav_shares_perception = a.nav_perception == "shared";
  cfg.perception.distance_noise = a.noise;
  cfg.perception.miss_rate = a.miss;
  if (a.report) cfg.snapshot_every = 0.25;
  if (a.trace_people) cfg.snapshot_every = cfg.control_period;  // everyone, every cycle
  if (a.report && !exp::report_available())
    return fmt::print(
               stderr,
               "norm: error: this build has no report (uPlot was not installed when it was built: "
               "tools/install-deps.sh installs it); run with --no-report\n"),
           1;
  return 0;
}

// The runs of this shard, each with its provenance; 0 or the exit code.
struct RunPlan {
  std::vector<exp::RunSpec> specs;
  std::vector<exp::Provenance> origins;  // by spec
};
int plan_runs(const ExperimentArgs& a, const Scenarios& scenarios, const std::vector<exp::System>& systems,
              const rt::NetworkPtr& net, const rt::NetworkPtr& reference, const exp::LoopConfig& cfg,
              const std::string& nav_text, std::size_t shard_k, std::size_t shard_n, RunPlan& plan) {
  // Where every record comes from (experiment/provenance.h).
  exp::Provenance from;
  from.build = exp::build_digest();
  from.norms = exp::norms_digest(*net);
  if (reference) from.norms += "+" + exp::norms_digest(*reference);  // the reference is an input too
  from.runs = scenarios.size() * systems.size() * static_cast<std::size_t>(a.seeds);
  from.shard = shard_k, from.shards = shard_n;
  std::vector<std::string> scenario_digests;
  exp::Digest sweep;
  sweep.add(from.norms).add(static_cast<std::uint64_t>(a.seeds)).add(static_cast<std::uint64_t>(cfg.samples));
  sweep.add(nav_text);  // the navigator's parameter file
  sweep.add(static_cast<std::uint64_t>(a.decision_every)).add(cfg.control_period).add(a.noise).add(a.miss);
  sweep.add(static_cast<std::uint64_t>(a.jit)).add(a.calibration).add(a.nav_perception);
  for (exp::System s : systems) sweep.add(exp::system_name(s));
  for (const auto& sc : scenarios) {
    std::string e, d = exp::scenario_digest(*sc, e);
    if (!e.empty()) return fmt::print(stderr, "norm: error: {}\n", e), 1;
    scenario_digests.push_back(d);
    sweep.add(sc->name).add(d);
  }
  from.sweep = sweep.hex();
  std::size_t index = 0;
  for (std::size_t n = 0; n < scenarios.size(); ++n)
    for (exp::System s : systems)
      for (int seed = 1; seed <= a.seeds; ++seed, ++index) {
        if (index % shard_n != shard_k - 1) continue;
        const auto& sc = scenarios[n];
        plan.origins.push_back(from);
        plan.origins.back().run = index;
        plan.origins.back().scenario = scenario_digests[n];
        exp::RunSpec spec;
        spec.scenario = sc.get();
        spec.system = s;
        spec.seed = static_cast<std::uint64_t>(seed);
        spec.norms = net;
        spec.norms_name = a.norms;
        spec.reference = reference;
        spec.reference_name = a.reference_norms;
        spec.config = cfg;
        plan.specs.push_back(spec);
      }
  return 0;
}

// OUT-DIR/traces/SCENARIO-SYSTEM-SEED.csv of one run, written as the run
// ends (so an interrupted sweep keeps the traces of its finished runs);
// "" or the error.
std::string write_trace(const std::string& out_dir, const exp::RunResult& r, bool people) {
  // the scenario's name is input data: one safe file name, inside traces/
  std::string path = fmt::format("{}/traces/{}.csv", out_dir,
                                 safe_file_name(fmt::format("{}-{}-{}", r.scenario, r.system, r.seed)));
  std::string text =
      "t,x,y,heading,v,w,cmd_v,ess,limit,admissible,norm_limit,target_distance,nearest,"
      "goal_x,goal_y,operator,outcome\n";
  for (const exp::Sample& q : r.trace.samples)
    text += fmt::format(
        "{:.2f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.1f},{:.3f},{:.4f},{:.3f},{:.4f},"
        "{:.4f},{:.3f},{:.3f},{},{}\n",
        q.t, q.x, q.y, q.heading, q.v, q.w, q.cmd_v, q.ess, q.limit, q.admissible, q.norm_limit, q.target_distance,
        std::min(q.nearest, 99.0), q.goal_x, q.goal_y,
        q.op < 0 ? std::string() : r.trace.operators[static_cast<std::size_t>(q.op)], r.trace.outcomes[q.outcome]);
  if (std::string e = write_atomically(path, text); !e.empty() || r.trace.snapshots.empty() || !people) return e;
  // --trace-people: everyone's position each control cycle, JSON Lines
  // (the robot from the cycle's sample, the people from the snapshot).
  std::string jsonl;
  std::size_t k = 0;
  for (const exp::Snapshot& sn : r.trace.snapshots) {
    while (k + 1 < r.trace.samples.size() && r.trace.samples[k].t + 1e-9 < sn.t) ++k;
    const exp::Sample& q = r.trace.samples[k];
    jsonl += fmt::format("{{\"t\":{:.2f},\"robot\":{{\"x\":{:.4f},\"y\":{:.4f},\"heading\":{:.4f},\"v\":{:.4f}}},"
                         "\"people\":[",
                         sn.t, q.x, q.y, q.heading, q.v);
    for (std::size_t i = 0; i < sn.people.size(); ++i)
      jsonl += fmt::format("{}{{\"id\":{},\"x\":{:.4f},\"y\":{:.4f}{}}}", i ? "," : "", i + 1, sn.people[i].x,
                           sn.people[i].y, i == r.trace.followed ? ",\"followed\":true" : "");
    jsonl += "]}\n";
  }
  return write_atomically(path.substr(0, path.size() - 4) + "-people.jsonl", jsonl);
}

std::string report_path(const ExperimentArgs& a, std::size_t shard_k, std::size_t shard_n) {
  return a.out_dir + "/" + (shard_n > 1 ? fmt::format("report-{}-of-{}.html", shard_k, shard_n) : "report.html");
}

// The report and the Markdown tables, when asked for; 0 or the exit code.
int write_documents(const ExperimentArgs& a, const Scenarios& scenarios, const std::vector<exp::RunResult>& results,
                    const std::vector<exp::RunRecord>& records, const std::vector<exp::ThesisRow>& thesis,
                    std::size_t shard_k, std::size_t shard_n, const std::string& command_line) {
  if (a.report) {
    std::vector<const sim::Scenario*> list;
    std::vector<std::string> names;
    for (const auto& sc : scenarios) list.push_back(sc.get()), names.push_back(sc->name);
    std::string report = report_path(a, shard_k, shard_n);
    // written beside it, then renamed: a reader sees the old report or the new one
    if (std::string err = exp::write_report(report + ".tmp", results, records, list, names, command_line);
        !err.empty())
      return fmt::print(stderr, "norm: error: {}\n", err), 1;
    if (std::error_code ec; std::filesystem::rename(report + ".tmp", report, ec), ec)
      return fmt::print(stderr, "norm: error: cannot rename `{}.tmp` to `{}`: {}\n", report, report, ec.message()), 1;
    fmt::print(stderr, "norm: report in {}\n", report);
  }
  // One CSV per table, snake_case keys (docs/metrics.md), for plotting.
  std::vector<exp::TableRow> rows = exp::aggregate(records);
  std::string suffix = shard_n > 1 ? fmt::format("-{}-of-{}", shard_k, shard_n) : "";
  for (const auto& [name, cols] : {std::pair{"table3", &exp::table3_columns()}, std::pair{"social", &exp::social_columns()},
                                   std::pair{"decisions", &exp::decision_columns()}})
    if (std::string e = write_atomically(fmt::format("{}/{}{}.csv", a.out_dir, name, suffix),
                                         exp::render_table(rows, *cols, exp::TableFormat::Csv, true, ""));
        !e.empty())
      return fmt::print(stderr, "norm: error: {}\n", e), 1;
  if (!a.results_md.empty()) {
    std::string md = "<!-- Generated by `" + command_line + "`; do not edit by hand. -->\n\n" +
                     print_tables(records, exp::TableFormat::Markdown, thesis);
    if (std::string e = write_atomically(a.results_md, md); !e.empty())
      return fmt::print(stderr, "norm: error: {}\n", e), 1;
  }
  return 0;
}

// One run's record: its result, the sweep's settings and its provenance.
exp::RunRecord record_of(const ExperimentArgs& a, const RunPlan& plan, std::size_t i, const exp::RunResult& r) {
  exp::RunRecord rec;
  rec.scenario = r.scenario, rec.system = r.system, rec.norms = r.norms, rec.calibration = a.calibration;
  rec.nav_perception = a.nav_perception;
  rec.seed = r.seed, rec.metrics = r.metrics, rec.simulated = r.simulated, rec.wall = r.wall;
  rec.from = plan.origins[i];
  return rec;
}

// --resume: the records that an earlier attempt at this very sweep (the
// same build, norms, scenarios and options: the same sweep digest) left in
// PATH.partial (killed or interrupted) or PATH (finished), by run index.
// Records of another sweep in PATH.partial are refused: mixing them would
// make a table of two experiments. 0 or the exit code.
int resume_from(const std::string& path, const RunPlan& plan, std::map<std::size_t, exp::RunRecord>& kept) {
  if (plan.origins.empty()) return 0;
  const exp::Provenance& now = plan.origins[0];
  std::map<std::size_t, std::size_t> mine;  // run index -> spec
  for (std::size_t i = 0; i < plan.origins.size(); ++i) mine[plan.origins[i].run] = i;
  for (const std::string& file : {path + ".partial", path}) {
    if (std::error_code ec; !std::filesystem::exists(file, ec)) continue;
    bool partial = file != path;
    std::vector<exp::RunRecord> records;
    std::size_t torn = 0;
    if (std::string e = read_records(file, records, {}, &torn); !e.empty()) {
      if (!partial) {  // a finished file of another kind (an older norm's): not this sweep's, so not needed
        fmt::print(stderr, "{}norm: --resume: `{}` is not read (the runs it may hold are run again)\n", e, file);
        continue;
      }
      return fmt::print(stderr, "{}norm: error: --resume: `{}` cannot be read; move it away to start afresh\n", e,
                        file),
             1;
    }
    if (torn)
      fmt::print(stderr, "norm: --resume: the last line of `{}` is a record cut short (the sweep was killed while "
                         "writing it): that run is run again\n", file);
    std::set<std::size_t> seen;
    for (exp::RunRecord& r : records) {
      bool same = r.from.sweep == now.sweep && r.from.build == now.build;
      if (!same && partial)
        return fmt::print(stderr,
                          "{}: error: --resume: this record is of another sweep (another build of norm, norm base, "
                          "scenario or option); move `{}` away or run without --resume\n",
                          r.where, file),
               1;
      if (!same) continue;
      if (partial && !seen.insert(r.from.run).second)
        return fmt::print(stderr, "{}: error: --resume: run {} of the sweep is recorded twice in `{}`\n", r.where,
                          r.from.run, file),
               1;
      auto spec = mine.find(r.from.run);
      if (spec == mine.end()) continue;  // another shard's run
      const exp::RunSpec& s = plan.specs[spec->second];
      if (r.scenario != s.scenario->name || r.system != exp::system_name(s.system) || r.seed != s.seed)
        return fmt::print(stderr,
                          "{}: error: --resume: the record of run {} is of {} {} seed {}, but this sweep's run {} is "
                          "{} {} seed {}\n",
                          r.where, r.from.run, r.scenario, r.system, r.seed, r.from.run, s.scenario->name,
                          exp::system_name(s.system), s.seed),
               1;
      kept.emplace(r.from.run, std::move(r));
    }
  }
  if (!kept.empty())
    fmt::print(stderr, "norm: --resume: {} of this sweep's {} runs are done already\n", kept.size(),
               plan.specs.size());
  return 0;
}

struct SweepOutcome {
  RecordFile file;
  std::vector<exp::RunResult> results;  // by spec (empty for the resumed ones)
  double wall = 0;                      // s
  int jobs = 1;
};

// Runs the specs not in `kept`, each record and trace written as its run
// ends; a signal stops the sweep and leaves the finished records in
// PATH.partial. 0 or the exit code.
int run_plan(const ExperimentArgs& a, const RunPlan& plan, const std::map<std::size_t, exp::RunRecord>& kept,
             const std::string& results_path, SweepOutcome& out) {
  std::vector<std::string> kept_lines;
  for (const auto& [run, rec] : kept) kept_lines.push_back(exp::run_json(rec));
  if (std::string e; !out.file.open(results_path, kept_lines, e)) return fmt::print(stderr, "norm: error: {}\n", e), 1;
  Interrupts interrupts;
  std::vector<exp::RunSpec> specs;
  std::vector<std::size_t> index;  // spec -> plan index
  for (std::size_t i = 0; i < plan.specs.size(); ++i)
    if (!kept.count(plan.origins[i].run)) {
      specs.push_back(plan.specs[i]);
      specs.back().cancel = &interrupts.flag();
      index.push_back(i);
    }
  out.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  out.results.assign(plan.specs.size(), {});
  auto t0 = std::chrono::steady_clock::now();
  Progress progress(specs.size(), a.quiet);
  std::string run_error;
  std::size_t finished = 0;
  exp::run_sweep(
      specs, out.jobs,
      [&](std::size_t j, exp::RunResult&& r) {
        if (r.cancelled) return;
        progress.done(r);
        std::string e = r.error;
        if (e.empty() && !out.file.add(exp::run_json(record_of(a, plan, index[j], r)), e)) e = "norm: error: " + e + "\n";
        if (e.empty() && a.traces && !(e = write_trace(a.out_dir, r, a.trace_people)).empty()) e = "norm: error: " + e + "\n";
        if (!e.empty() && run_error.empty()) run_error = e;
        if (e.empty()) ++finished;
        if (!a.report) r.trace = {};  // the report is their only reader now
        out.results[index[j]] = std::move(r);
      },
      &interrupts.flag());
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (interrupts.raised()) {
    int sig = interrupts.signal();
    fmt::print(stderr,
               "\nnorm: interrupted by {} after {} of {} runs: their records are in `{}.partial`; the same command "
               "with --resume runs the rest\n",
               sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP", finished + kept.size(),
               plan.specs.size(), results_path);
    return 128 + sig;
  }
  if (!run_error.empty()) return fmt::print(stderr, "{}", run_error), 1;
  return 0;
}

}  // namespace

int run_experiment(const ExperimentArgs& a, const std::string& command_line) {
  exp::TableFormat format;
  if (!exp::parse_table_format(a.format, format))
    return fmt::print(stderr, "norm: error: --format must be text, markdown, csv or json\n"), 2;
  std::vector<exp::System> systems;
  for (const std::string& s : split(a.systems, ',')) {
    exp::System sys;
    if (!exp::parse_system(s, sys))
      return fmt::print(stderr,
                        "norm: error: unknown system `{}` (baseline-slow, baseline-fast, norms, "
                        "norms-smooth)\n",
                        s),
             2;
    systems.push_back(sys);
  }
  if (systems.empty()) return fmt::print(stderr, "norm: error: --systems names no system\n"), 2;
  if (a.seeds < 1) return fmt::print(stderr, "norm: error: --seeds must be at least 1\n"), 2;
  std::vector<exp::ThesisRow> thesis;
  if (!a.thesis.empty())
    if (std::string e = exp::read_thesis_table(a.thesis, thesis); !e.empty())
      return fmt::print(stderr, "{}\n", e), 1;
  std::size_t shard_k = 1, shard_n = 1;
  if (std::string e; !parse_shard(a.shard, shard_k, shard_n, e))
    return fmt::print(stderr, "norm: error: {}\n", e), 2;
  Scenarios scenarios;
  rt::NetworkPtr net, reference;
  if (int rc = load_inputs(a, scenarios, net, reference)) return rc;
  exp::LoopConfig cfg;
  std::string nav_text;
  if (int rc = make_config(a, cfg, nav_text)) return rc;
  RunPlan plan;
  if (int rc = plan_runs(a, scenarios, systems, net, reference, cfg, nav_text, shard_k, shard_n, plan)) return rc;

  std::string results_path =
      a.out_dir + "/" + (shard_n > 1 ? fmt::format("results-{}-of-{}.jsonl", shard_k, shard_n) : "results.jsonl");
  // No output may overwrite an input: the norms, the scenarios and their maps, the thesis's table.
  std::string unused;
  std::vector<std::string> inputs = {norms_file(a, unused), a.reference_norms, a.thesis,
                                     a.nav_params_default ? find_data(a.nav_params, unused) : a.nav_params};
  for (const auto& sc : scenarios) inputs.insert(inputs.end(), sc->sources.begin(), sc->sources.end());
  for (const auto& [path, option] : {std::pair{results_path, "-o (results)"}, std::pair{a.results_md, "--results-md"},
                                     std::pair{report_path(a, shard_k, shard_n), "-o (report)"}})
    if (std::string e = refuse_overwrite(path, option, inputs); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  std::map<std::size_t, exp::RunRecord> kept;  // by run index: records of an earlier attempt (--resume)
  if (a.resume) {
    if (int rc = resume_from(results_path, plan, kept)) return rc;
  } else if (std::error_code e; std::filesystem::file_size(results_path + ".partial", e) > 0 && !e) {
    fmt::print(stderr, "norm: note: `{}.partial` of an earlier, unfinished attempt is replaced (--resume would "
                       "have kept its runs)\n", results_path);
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out_dir, ec);
  if (a.traces) std::filesystem::create_directories(a.out_dir + "/traces", ec);
  // This sweep's results replace the folder's: an earlier report would
  // describe other runs, so it goes now, and the new one (if any) comes
  // when the sweep ends.
  std::filesystem::remove(report_path(a, shard_k, shard_n), ec);
  SweepOutcome done;
  if (int rc = run_plan(a, plan, kept, results_path, done)) return rc;

  std::vector<exp::RunRecord> records;
  std::vector<std::string> lines;
  double simulated = 0, computing = 0;
  for (std::size_t i = 0; i < plan.specs.size(); ++i) {
    if (auto k = kept.find(plan.origins[i].run); k != kept.end()) {
      records.push_back(k->second);
    } else {
      const exp::RunResult& r = done.results[i];
      if (r.decision_errors)
        fmt::print(stderr, "norm: warning: {} {} seed {}: {} decision{} reported an error; the first {}\n",
                   r.scenario, r.system, r.seed, r.decision_errors, r.decision_errors == 1 ? "" : "s",
                   r.first_decision_error);
      records.push_back(record_of(a, plan, i, r));
      simulated += r.simulated;
      computing += r.wall;
    }
    lines.push_back(exp::run_json(records.back()));
  }
  if (std::string e; !done.file.finish(lines, e)) return fmt::print(stderr, "norm: error: {}\n", e), 1;
  fmt::print("{}", print_tables(records, format, thesis));
  std::size_t ran = plan.specs.size() - kept.size();
  fmt::print(stderr,
             "norm: {} runs{}, {:.0f} s simulated in {:.1f} s on {} job{}: {:.0f} simulated seconds per wall second "
             "({:.0f} per core-second)\n",
             ran, kept.empty() ? "" : fmt::format(" ({} more from the earlier attempt)", kept.size()), simulated,
             done.wall, done.jobs, done.jobs == 1 ? "" : "s", simulated / std::max(done.wall, 1e-9),
             simulated / std::max(computing, 1e-9));
  fmt::print(stderr, "norm: results in {}\n", results_path);
  ExperimentArgs docs = a;
  if (a.report && !kept.empty()) {
    // the report replays every run's trace, and the resumed ones have none here
    docs.report = false;
    fmt::print(stderr,
               "norm: no report: {} of the runs were resumed from an earlier attempt, whose traces this one does "
               "not have; run without --resume for a report\n",
               kept.size());
  }
  return write_documents(docs, scenarios, done.results, records, thesis, shard_k, shard_n, command_line);
}

int run_merge(const MergeArgs& a) {
  exp::TableFormat format;
  if (!exp::parse_table_format(a.format, format))
    return fmt::print(stderr, "norm: error: --format must be text, markdown, csv or json\n"), 2;
  std::vector<exp::ThesisRow> thesis;
  if (!a.thesis.empty())
    if (std::string e = exp::read_thesis_table(a.thesis, thesis); !e.empty())
      return fmt::print(stderr, "{}\n", e), 1;
  std::vector<exp::RunRecord> records;
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    std::error_code ec;
    for (std::size_t j = 0; j < i; ++j)
      if (a.files[i] == a.files[j] || std::filesystem::equivalent(a.files[i], a.files[j], ec))
        return fmt::print(stderr, "norm: error: `{}` is given twice\n", a.files[i]), 1;
    if (std::string e = read_records(a.files[i], records); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  }
  // One sweep's shards, each whole and once (a run given twice would weigh double).
  if (std::string e = exp::join_shards(records); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  if (!a.output.empty()) {
    std::string text;
    for (const exp::RunRecord& r : records) text += exp::run_json(r) + '\n';
    if (std::string e = write_atomically(a.output, text); !e.empty())
      return fmt::print(stderr, "norm: error: {}\n", e), 1;
  }
  fmt::print("{}", print_tables(records, format, thesis));
  return 0;
}

}  // namespace norm::cli
