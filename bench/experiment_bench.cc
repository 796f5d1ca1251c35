// The main job's speed: the whole of scenario 0 (the office map, MPPI at
// Nav2's defaults of 1,000 samples x 56 steps at 20 Hz, a decision every
// cycle) on one core, as simulated seconds per wall second. The thesis ran
// it at real time in Gazebo; the target here is 90x (<= 3 s).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/ratio_reporter.h"
#include "experiment/closed_loop.h"
#include "norm/compile.h"

namespace {

using namespace norm;

const sim::Scenario& scenario0() {
  static sim::Scenario s = [] {
    std::vector<std::string> errors;
    auto sc = sim::load_scenario(std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-0.yaml",
                                 errors);
    if (!sc) std::abort();
    return *sc;
  }();
  return s;
}

void BM_Scenario0(benchmark::State& st) {
  static rt::NetworkPtr net = [] {
    std::string error;
    return rt::compile_norm(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", error);
  }();
  exp::RunSpec spec;
  spec.scenario = &scenario0();
  spec.system = static_cast<exp::System>(st.range(0));
  spec.norms = net;
  spec.norms_name = "social-speed.norm";
  double simulated = 0;
  for (auto _ : st) {
    exp::RunResult r = exp::run_closed_loop(spec);
    simulated += r.simulated;
    benchmark::DoNotOptimize(r.metrics.distance);
  }
  st.counters["simulated_s"] = simulated / static_cast<double>(st.iterations());
  st.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.SetLabel(exp::system_name(spec.system));
}
BENCHMARK(BM_Scenario0)
    ->Name("scenario0")
    ->Arg(static_cast<int>(exp::System::BaselineFast))
    ->Arg(static_cast<int>(exp::System::Norms))
    ->Arg(static_cast<int>(exp::System::NormsSmooth))
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "Closed loop, ratios in this run",
          {R{"scenario0/2/iterations:1/real_time", "scenario0/1/iterations:1/real_time",
             "norms vs baseline-fast: the runs differ in length; see x_real_time"},
           R{"scenario0/3/iterations:1/real_time", "scenario0/2/iterations:1/real_time",
             "norms-smooth vs norms"}},
          "x_real_time: simulated seconds per wall second (target >= 90; the thesis: 1, in "
          "Gazebo)"));
}
