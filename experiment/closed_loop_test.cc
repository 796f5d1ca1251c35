// The closed loop end to end on the office map's scenario 1 (the queue),
// with each system: the runs finish, the metrics are finite, and the
// orderings the thesis found hold (qualitative checks, not tuned numbers).
// Also: a schema that does not match perception is refused before a run,
// and the same seed gives the same run.
#include "experiment/closed_loop.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "norm/compile.h"
#include "runtime/jit/jit.h"

using namespace norm;
using namespace norm::exp;

namespace {
const sim::Scenario& scenario1() {
  static sim::Scenario s = [] {
    std::vector<std::string> errors;
    auto sc = sim::load_scenario(std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-1.yaml",
                                 errors);
    REQUIRE(sc.has_value());
    return *sc;
  }();
  return s;
}

rt::NetworkPtr social_speed() {
  static rt::NetworkPtr net = [] {
    std::string error;
    rt::NetworkPtr n =
        rt::compile_norm(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", error);
    REQUIRE_MESSAGE(n, error);
    return n;
  }();
  return net;
}

RunResult run(System s, std::uint64_t seed = 1, int samples = 1000) {
  RunSpec spec;
  spec.scenario = &scenario1();
  spec.system = s;
  spec.seed = seed;
  spec.norms = social_speed();
  spec.norms_name = "social-speed.norm";
  spec.config.samples = samples;
  return run_closed_loop(spec);
}

std::uint64_t hash_trace(const RunResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  for (const Sample& q : r.trace.samples)
    for (double d :
         {q.t, q.x, q.y, q.heading, q.v, q.w, q.limit, q.norm_limit, q.target_distance}) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      h = (h ^ b) * 1099511628211ull;
    }
  return h;
}
}  // namespace

TEST_CASE("scenario 1 with each system: the thesis's orderings hold") {
  // The means over ten seeds. (The thesis's table and `norm experiment`
  // take three, but in the queue a run's duration is mostly waiting, which
  // differs by 10 s from seed to seed: three seeds cannot order systems
  // whose durations are 2 s apart, ten can.)
  constexpr int kSeeds = 10;
  std::map<System, Metrics> m;
  for (System s : all_systems()) {
    Metrics mean;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      RunResult r = run(s, seed);
      CAPTURE(system_name(s));
      CAPTURE(seed);
      REQUIRE(r.error.empty());
      CHECK(r.settled);
      for (const MetricInfo& i : metric_infos()) {
        CHECK(std::isfinite(r.metrics.*i.field));
        mean.*i.field += r.metrics.*i.field / kSeeds;
      }
    }
    m[s] = mean;
    MESSAGE(std::string(system_name(s))
            << ": distance " << mean.distance << " m, duration " << mean.duration
            << " s, violation " << mean.violation_share << " %, jerk energy " << mean.jerk_energy
            << ", around switches " << mean.window_jerk);
  }
  const Metrics &slow = m[System::BaselineSlow], &fast = m[System::BaselineFast],
                &norms = m[System::Norms], &smooth = m[System::NormsSmooth];
  // baseline-slow: no violation, the longest run, the largest distance
  CHECK(slow.violation_share == 0);
  CHECK(slow.duration > fast.duration);
  CHECK(slow.duration > norms.duration);
  CHECK(slow.distance > fast.distance);
  CHECK(slow.distance > norms.distance);
  // baseline-fast: the fastest, violating far more than the norms
  CHECK(fast.duration <= norms.duration);
  CHECK(fast.violation_share > 20);
  CHECK(fast.violation_share > 5 * norms.violation_share);
  // norms: a small violation share, a duration between the baselines
  CHECK(norms.violation_share < 10);
  // norms-smooth: about the same violation, far less jerk where the limit
  // changes (the windows around its switches), less jerk over the run.
  // (Over the run it was under half of norms' too, until the acceleration
  // critic smoothed the immediate system's jumps as well: norms-smooth's
  // run is now at the jerk of a run with no switch at all, baseline-fast's.)
  CHECK(smooth.violation_share < norms.violation_share + 5);
  CHECK(smooth.window_jerk < 0.5 * norms.window_jerk);
  CHECK(smooth.jerk_energy < norms.jerk_energy);
  CHECK(smooth.duration < slow.duration);
}

TEST_CASE("the JIT gives the same run as the interpreter, bit for bit, on every system") {
  if (!rt::jit_available()) return;  // a build without LLVM
  for (System sys : all_systems()) {
    RunSpec spec;
    spec.scenario = &scenario1();
    spec.system = sys;
    spec.seed = 2;
    spec.norms = social_speed();
    spec.norms_name = "social-speed.norm";
    spec.config.samples = 200;
    RunResult plain = run_closed_loop(spec);
    spec.config.jit = true;
    RunResult jit = run_closed_loop(spec);
    CAPTURE(system_name(sys));
    CHECK(hash_trace(plain) == hash_trace(jit));
    CHECK(plain.decisions == jit.decisions);
    bool same_ops = plain.trace.samples.size() == jit.trace.samples.size();
    for (std::size_t i = 0; same_ops && i < plain.trace.samples.size(); ++i)
      same_ops = plain.trace.samples[i].op == jit.trace.samples[i].op &&
                 plain.trace.samples[i].outcome == jit.trace.samples[i].outcome;
    CHECK(same_ops);
  }
}

TEST_CASE("the same seed gives the same run, bit for bit; another seed another run") {
  RunResult a = run(System::Norms, 7, 200), b = run(System::Norms, 7, 200),
            c = run(System::Norms, 8, 200);
  CHECK(hash_trace(a) == hash_trace(b));
  CHECK(a.metrics.jerk_energy == b.metrics.jerk_energy);
  CHECK(hash_trace(a) != hash_trace(c));
}

namespace {
std::string schema_errors(const std::string& source) {
  std::string error;
  rt::NetworkPtr net = rt::compile_norm_source("bad.norm", source, error);
  REQUIRE_MESSAGE(net, error);
  return check_norms(net, "bad.norm");
}
}  // namespace

TEST_CASE(
    "a norm schema that perception cannot fill is refused before the run, with the file's name") {
  // an attribute perception does not provide
  CHECK(schema_errors(R"(norm gaze
input agent multiple { ^id int unique ^gaze bool }
output { ^max-speed speed = 1.0 m/s }
operator look (state ^agent <a>) (<a> ^gaze true) --> (^max-speed 0.4 m/s)
)") == "bad.norm: error: `agent ^gaze` is not an attribute perception provides (it is not "
       "`optional`)\n");
  // an enum that lacks a value perception reports
  CHECK(schema_errors(R"(norm places
enum topology { open, corridor }
input environment { ^topology topology }
output { ^max-speed speed = 1.0 m/s }
operator slow (state ^environment.topology corridor) --> (^max-speed 0.4 m/s)
)") == "bad.norm: error: enum `topology` (of `environment ^topology`) has no value "
       "`nearing-intersection`, "
       "`on-intersection`, which perception reports\n");
  // no speed for the navigator
  CHECK(schema_errors(R"(norm quiet
input environment { ^density int }
output { ^volume number = 1 }
operator hush (state ^environment.density 3) --> (^volume 0)
)") == "bad.norm: error: `environment ^density` must be an enum (perception provides it so)\n"
       "bad.norm: error: the program has no `^max-speed` output of type speed: the navigator needs "
       "one\n");
  // the shipped norms fit
  CHECK(check_norms(social_speed(), "social-speed.norm").empty());
}

TEST_CASE("a decision that reports an error (runaway rules) is counted, with the first message") {
  std::string error;
  rt::NetworkPtr net = rt::compile_norm_source("runaway.norm", R"(norm runaway
import std.perception
derived { ^a bool ^b bool }
rule r1 (state <s>) -(state ^b true) --> (<s> ^a true)
rule r2 (state <s> ^a true) --> (<s> ^b true)
operator go (state ^environment.topology open) --> (^max-speed 0.4 m/s)
)",
                                               error);
  REQUIRE_MESSAGE(net, error);
  RunSpec spec;
  spec.scenario = &scenario1();
  spec.system = System::Norms;
  spec.norms = net;
  spec.norms_name = "runaway.norm";
  spec.config.samples = 50;
  RunResult r = run_closed_loop(spec);
  CHECK(r.error.empty());  // the run goes on, as the agent does
  CHECK(r.decision_errors == r.decisions);
  CHECK(r.first_decision_error.rfind(
            "at 0.00 s: runaway rules: still firing after 100 elaboration waves", 0) == 0);
}

TEST_CASE("--reference-norms: the violations are measured against another base; the run is unchanged") {
  auto with_reference = [](rt::NetworkPtr ref, const std::string& name) {
    RunSpec spec;
    spec.scenario = &scenario1();
    spec.system = System::Norms;
    spec.seed = 3;
    spec.norms = social_speed();
    spec.norms_name = "social-speed.norm";
    spec.reference = std::move(ref);
    spec.reference_name = name;
    spec.config.samples = 200;
    return run_closed_loop(spec);
  };
  RunResult plain = with_reference(nullptr, "");
  // The same base as the reference: the same run and the same metrics.
  RunResult same = with_reference(social_speed(), "social-speed.norm");
  REQUIRE(same.error.empty());
  CHECK(hash_trace(same) == hash_trace(plain));
  CHECK(same.metrics.violation_share == plain.metrics.violation_share);
  CHECK(same.norms == "social-speed.norm (violations against social-speed.norm)");
  // A reference that always asks for 0.2 m/s: the robot drives as before,
  // every sample's reference speed is 0.2 m/s, and the violations grow.
  std::string error;
  rt::NetworkPtr crawl = rt::compile_norm_source("crawl.norm", R"(norm crawl
import std.perception
operator crawl (state ^environment <e>) --> (^max-speed 0.2 m/s)
)",
                                                 error);
  REQUIRE_MESSAGE(crawl, error);
  RunResult slow = with_reference(crawl, "crawl.norm");
  REQUIRE(slow.error.empty());
  REQUIRE(slow.trace.samples.size() == plain.trace.samples.size());
  bool same_motion = true, all_crawl = true;
  for (std::size_t i = 0; i < slow.trace.samples.size(); ++i) {
    const Sample &a = slow.trace.samples[i], &b = plain.trace.samples[i];
    same_motion = same_motion && a.x == b.x && a.y == b.y && a.v == b.v && a.limit == b.limit;
    all_crawl = all_crawl && a.norm_limit == 0.2;
  }
  CHECK(same_motion);
  CHECK(all_crawl);
  CHECK(slow.metrics.violation_share > plain.metrics.violation_share + 10);
}
