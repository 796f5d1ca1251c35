// norm's thesis cycle against Soar 9.6 in the same run (issue 21, item 5).
//
// One process, one perception sequence (bench/thesis_frames.h, the one
// `norm_runtime_bench`'s cycle/thesis uses): norms/social-speed.norm runs in
// norm's runtime, and the same base, exported by `norm export soar`'s own
// code, runs in Soar embedded through SML (the kernel in this thread, the
// client's direct calls). Each cycle sets the six input values that change
// (the environment's ^topology and ^density, the followed person's
// ^distance and ^interaction, two other people's ^distance), runs one
// decision and reads the three outputs; the two runtimes' outputs are
// compared cycle by cycle. They run in alternate blocks of the sequence, so
// each runs with its own data in cache and drift of the machine falls on
// both. `--base FILE.norm` runs another base of the same perception (the
// corrected and the chatter-free ones); when its productions read ^time,
// each cycle is 0.1 s after the last, on both sides.
//
// By default Soar is given its fastest settings: trace off, its timers off,
// the six updates sent in one commit, and updates to an unchanged value
// ignored (SetBlinkIfNoChange(false)), as norm ignores them;
// `--soar-defaults` runs it as it comes (trace off only). Built only when CMake is given NORM_SOAR_HOME (a Soar
// build's out/ folder, with include/ and libSoar.so); nothing else depends
// on it (docs/runtime.md, section 7, says how to build it).
#include <sml_Client.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench/thesis_cycle.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "compiler/soar/export.h"
#include "norm/agent.h"
#include "runtime/network.h"

namespace {

using namespace norm;
using Clock = std::chrono::steady_clock;

using bench::ThesisInputs;

// One cycle's outputs, as text: numbers as Soar writes floats.
struct Outputs {
  std::string max_speed, follow_distance, waypoint;
  bool operator==(const Outputs& o) const {
    return max_speed == o.max_speed && follow_distance == o.follow_distance && waypoint == o.waypoint;
  }
};

struct Stats {
  std::vector<double> ns;
  double pct(double q) const {
    return ns[std::min(ns.size() - 1, static_cast<std::size_t>(q * static_cast<double>(ns.size())))];
  }
  double mean() const {
    double s = 0;
    for (double x : ns) s += x;
    return s / static_cast<double>(ns.size());
  }
};

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "norm_soar_bench: %s\n", why.c_str());
  std::exit(1);
}

// The norm side: the thesis base, its agent and the six inputs.
class NormSide {
 public:
  // `timed`: the base reads ^time; each cycle is then 0.1 s after the last.
  NormSide(const rt::NetworkPtr& net, bool jit, bool timed)
      : agent_(net, options(jit)), inputs_(agent_, 3, error_), timed_(timed) {
    if (!error_.empty()) die("norm: " + error_);
    max_speed_ = agent_.output("max-speed");
    follow_ = agent_.output("follow-distance");
    waypoint_ = agent_.output("waypoint");
    if (max_speed_ == rt::kNoId || follow_ == rt::kNoId || waypoint_ == rt::kNoId) die("the thesis outputs are missing");
  }
  // The cycle the benchmark times: six updates and a decision.
  void cycle(const bench::ThesisFrame& f) {
    if (timed_) agent_.set_time(0.1 * static_cast<double>(++cycles_));
    inputs_.set(f);
    agent_.step();
  }
  Outputs outputs() const {
    const std::vector<rt::Val>& o = agent_.outputs();
    return {soar::soar_float(o[max_speed_].real), soar::soar_float(o[follow_].real), agent_.symbol_text(o[waypoint_])};
  }

 private:
  static rt::AgentOptions options(bool jit) {
    rt::AgentOptions ao;
    ao.timing = false;  // the benchmark reads the clock itself
    ao.jit = jit;
    return ao;
  }
  std::string error_;
  rt::Agent agent_;
  bench::ThesisInputs inputs_;
  std::uint32_t max_speed_ = 0, follow_ = 0, waypoint_ = 0;
  bool timed_;
  std::int64_t cycles_ = 0;
};

// The Soar side: the exported productions in an embedded agent, the
// input-link in the export's layout (docs/soar.md, section 1).
class SoarSide {
 public:
  // `tuned`: trace and timers off, one commit a cycle, unchanged values not
  // re-sent; else Soar as it comes (trace off only).
  // `timed`: ^time and ^cycle on the input-link, as norm's cycle counts them.
  SoarSide(const std::string& productions_file, const Outputs& defaults, bool tuned, bool timed)
      : defaults_(defaults), tuned_(tuned) {
    kernel_ = sml::Kernel::CreateKernelInCurrentThread(true, sml::Kernel::kSuppressListener);
    if (kernel_->HadError()) die(std::string("Soar: ") + kernel_->GetLastErrorDescription());
    kernel_->SetAutoCommit(!tuned);  // tuned: the six updates go over in one commit
    agent_ = kernel_->CreateAgent("norm-bench");
    if (!agent_) die(std::string("Soar: ") + kernel_->GetLastErrorDescription());
    command("watch 0");
    if (tuned) command("soar timers off");
    // A run of one decision is then input, proposal, decision, apply and
    // output: the outputs read after it answer this cycle's input, as
    // norm's step() does (Soar's default stops before apply, a cycle behind).
    command("soar stop-phase input");
    command("srand 1");  // Soar's draws among indifferent operators, the same every run
    if (!agent_->LoadProductions(productions_file.c_str(), false))
      die("Soar does not load the exported productions: " + std::string(agent_->GetLastErrorDescription()));
    agent_->SetBlinkIfNoChange(!tuned);
    sml::Identifier* in = agent_->GetInputLink();
    if (timed) {
      time_ = agent_->CreateFloatWME(in, "time", 0.0);
      cycle_ = agent_->CreateIntWME(in, "cycle", 0);
    }
    sml::Identifier* env = agent_->CreateIdWME(in, "environment");
    topo_ = agent_->CreateStringWME(env, "topology", ThesisInputs::kTopologies[0]);
    dens_ = agent_->CreateStringWME(env, "density", ThesisInputs::kDensities[0]);
    for (int k = 0; k < 3; ++k) {
      sml::Identifier* a = agent_->CreateIdWME(in, "agent");
      agent_->CreateIntWME(a, "id", k + 1);
      agent_->CreateStringWME(a, "target", k == 0 ? "true" : "false");
      sml::StringElement* inter = agent_->CreateStringWME(a, "interaction", ThesisInputs::kInteractions[k == 0 ? 0 : 2]);
      sml::FloatElement* dist = agent_->CreateFloatWME(a, "distance", 1.0 + k);
      dist_[k] = dist;
      if (k == 0) inter_ = inter;
    }
    if (!agent_->Commit()) die("Soar: the input-link was not committed");
  }
  ~SoarSide() {
    kernel_->Shutdown();
    delete kernel_;
  }
  SoarSide(const SoarSide&) = delete;
  SoarSide& operator=(const SoarSide&) = delete;

  void cycle(const bench::ThesisFrame& f) {
    if (time_) {
      ++cycles_;
      agent_->Update(time_, 0.1 * static_cast<double>(cycles_));
      agent_->Update(cycle_, cycles_);
    }
    agent_->Update(topo_, ThesisInputs::kTopologies[f.topology]);
    agent_->Update(dens_, ThesisInputs::kDensities[f.density]);
    agent_->Update(dist_[0], f.target_distance);
    agent_->Update(inter_, ThesisInputs::kInteractions[f.interaction]);
    agent_->Update(dist_[1], f.d2);
    agent_->Update(dist_[2], f.d3);
    if (tuned_) agent_->Commit();
    agent_->RunSelf(1);
  }
  // Until an operator is applied the output-link is empty: the defaults.
  Outputs outputs() {
    Outputs o = defaults_;
    sml::Identifier* ol = agent_->GetOutputLink();
    if (!ol) return o;
    auto read = [&](const char* attr, std::string& into) {
      if (sml::WMElement* w = ol->FindByAttribute(attr, 0)) into = text(w);
    };
    read("max-speed", o.max_speed);
    read("follow-distance", o.follow_distance);
    read("waypoint", o.waypoint);
    return o;
  }
  std::string version() { return kernel_->GetSoarKernelVersion(); }

 private:
  static std::string text(sml::WMElement* w) {
    if (sml::FloatElement* f = w->ConvertToFloatElement()) return soar::soar_float(f->GetValue());
    return w->GetValueAsString();
  }
  void command(const char* line) {
    agent_->ExecuteCommandLine(line);
    if (!agent_->GetLastCommandLineResult()) die(std::string("Soar refuses `") + line + "`");
  }
  sml::Kernel* kernel_ = nullptr;
  sml::Agent* agent_ = nullptr;
  sml::StringElement *topo_ = nullptr, *dens_ = nullptr, *inter_ = nullptr;
  sml::FloatElement* dist_[3] = {nullptr, nullptr, nullptr};
  sml::FloatElement* time_ = nullptr;
  sml::IntElement* cycle_ = nullptr;
  std::int64_t cycles_ = 0;
  Outputs defaults_;
  bool tuned_;
};

// Times `run(frame)` on frames [from, to) of `fs`; each cycle's outputs
// are kept in `out`.
template <class Side>
void run_block(Side& side, const std::vector<bench::ThesisFrame>& fs, std::size_t from, std::size_t to,
               Stats& st, std::vector<Outputs>& out) {
  out.clear();
  for (std::size_t i = from; i < to; ++i) {
    auto t0 = Clock::now();
    side.cycle(fs[i]);
    auto t1 = Clock::now();
    st.ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    out.push_back(side.outputs());
  }
}

struct Args {
  std::size_t cycles = 200000, block = 4096;
  bool jit = false;
  bool soar_defaults = false;
  std::string base = std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm";
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto number = [&](std::size_t& into) {
      if (i + 1 >= argc) die(s + " needs a number");
      char* end = nullptr;
      unsigned long long v = std::strtoull(argv[++i], &end, 10);
      if (*end || v == 0) die(s + " needs a positive number, not `" + argv[i] + "`");
      into = v;
    };
    if (s == "--cycles") number(a.cycles);
    else if (s == "--block") number(a.block);
    else if (s == "--jit") a.jit = true;
    else if (s == "--soar-defaults") a.soar_defaults = true;
    else if (s == "--base" && i + 1 < argc) a.base = argv[++i];
    else die("unknown argument `" + s + "` (--cycles N, --block N, --jit, --soar-defaults, --base FILE.norm)");
  }
  return a;
}

// The export of `p` in a temporary file; `timed`: its productions read ^time.
std::string write_productions(const Program& p, const std::string& source, bool& timed) {
  soar::Export ex;
  DiagnosticBag diags;
  std::string stem = source.substr(source.find_last_of('/') + 1);
  stem = stem.substr(0, stem.rfind(".norm"));
  if (!soar::export_soar(p, stem, source, ex, diags)) die("norm export soar refuses " + source);
  timed = ex.productions.find("^time") != std::string::npos;
  char path[] = "/tmp/norm-soar-bench-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) die("no temporary file");
  close(fd);
  std::ofstream(path) << ex.productions;
  return path;
}

void report(const char* name, Stats& s) {
  std::sort(s.ns.begin(), s.ns.end());
  std::printf("%-8s %10.0f %10.0f %10.0f %10.0f\n", name, s.pct(0.5), s.pct(0.99), s.pct(0.999), s.mean());
}

}  // namespace

int main(int argc, char** argv) {
  Args args = parse(argc, argv);
  const std::string& source = args.base;
  SourceManager sm;
  DiagnosticBag diags;
  std::optional<Program> program = compile_file(source, sm, diags);
  if (!program || diags.has_errors()) die(source + " does not compile");
  auto net = std::make_shared<const rt::Network>(lower(*program, &sm));
  bool timed = false;
  std::string file = write_productions(*program, source, timed);

  NormSide norm_side(net, args.jit, timed);
  SoarSide soar_side(file, norm_side.outputs(), !args.soar_defaults, timed);
  std::remove(file.c_str());
  std::vector<bench::ThesisFrame> fs = bench::thesis_frames(args.cycles);
  std::vector<bench::ThesisFrame> warm = bench::thesis_frames(4096);
  for (const auto& f : warm) norm_side.cycle(f), soar_side.cycle(f);

  Stats ns, ss;
  ns.ns.reserve(args.cycles);
  ss.ns.reserve(args.cycles);
  std::vector<Outputs> no, so;
  std::size_t agree = 0, first_diff = args.cycles;
  for (std::size_t from = 0; from < fs.size(); from += args.block) {
    std::size_t to = std::min(fs.size(), from + args.block);
    run_block(norm_side, fs, from, to, ns, no);
    run_block(soar_side, fs, from, to, ss, so);
    for (std::size_t k = 0; k < no.size(); ++k) {
      if (no[k] == so[k]) ++agree;
      else if (first_diff == args.cycles) first_diff = from + k;
    }
  }
  double timer = bench::timer_median_ns();
  std::printf("%s: %zu cycles (six input values set%s, one decision, three outputs read), blocks of %zu\n",
              source.substr(source.find_last_of('/') + 1).c_str(), fs.size(), timed ? " and ^time, ^cycle" : "",
              args.block);
  std::printf("norm (%s) against Soar %s embedded (SML, kernel in this thread; %s)\n", args.jit ? "JIT" : "interpreter",
              soar_side.version().c_str(),
              args.soar_defaults ? "Soar's defaults: timers on, each update sent, unchanged values re-sent"
                                 : "tuned: timers off, one commit a cycle, unchanged values not re-sent");
  std::printf("%-8s %10s %10s %10s %10s\n", "ns", "median", "p99", "p99.9", "mean");
  report("norm", ns);
  report("Soar", ss);
  std::printf("Soar / norm: %.1fx median, %.1fx p99, %.1fx p99.9, %.1fx mean\n", ss.pct(0.5) / ns.pct(0.5),
              ss.pct(0.99) / ns.pct(0.99), ss.pct(0.999) / ns.pct(0.999), ss.mean() / ns.mean());
  std::printf("the timer (two clock reads, in both figures): %.0f ns median\n", timer);
  std::printf("outputs agree in %zu of %zu cycles", agree, fs.size());
  if (first_diff < fs.size()) std::printf(" (first difference: cycle %zu)", first_diff);
  std::printf("\n");
  return 0;
}
