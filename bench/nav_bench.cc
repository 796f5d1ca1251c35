// The global planner on the office map: a plan across the whole map and a
// 10 m replan (what following a walking person asks for every cycle).
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.h"
#include "nav/mppi.h"
#include "nav/planner.h"
#include "sim/scenario.h"

namespace {

const norm::sim::Scenario& office() {
  static norm::sim::Scenario s = [] {
    std::vector<std::string> errors;
    auto sc = norm::sim::load_scenario(std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-0.yaml", errors);
    if (!sc) std::abort();
    return *sc;
  }();
  return s;
}

void BM_PlanAcross(benchmark::State& st) {
  norm::nav::GlobalPlanner p(office().world);
  for (auto _ : st) benchmark::DoNotOptimize(p.plan({1, 5}, {77, 5}).length);
}
BENCHMARK(BM_PlanAcross)->Name("plan/office/across")->Unit(benchmark::kMillisecond);

void BM_Replan(benchmark::State& st) {
  norm::nav::GlobalPlanner p(office().world);
  for (auto _ : st) benchmark::DoNotOptimize(p.plan({20, 5}, {30, 5}).length);
}
BENCHMARK(BM_Replan)->Name("plan/office/10m")->Unit(benchmark::kMillisecond);

void BM_Build(benchmark::State& st) {
  for (auto _ : st) {
    norm::nav::GlobalPlanner p(office().world);
    benchmark::DoNotOptimize(&p);
  }
}
BENCHMARK(BM_Build)->Name("plan/office/build-grid")->Unit(benchmark::kMillisecond);

// One MPPI iteration at 2,000 x 56 (Nav2's benchmark size) with every
// critic and 10 people near the robot, in the office corridor.
void BM_Mppi(benchmark::State& st) {
  const norm::sim::Scenario& sc = office();
  norm::nav::MppiConfig cfg;
  cfg.samples = static_cast<int>(st.range(0));
  cfg.threads = static_cast<int>(st.range(1));
  norm::nav::Mppi mppi(sc.world, cfg);
  norm::nav::GlobalPlanner planner(sc.world);
  std::vector<norm::sim::Body> people;
  for (int k = 0; k < 10; ++k) people.push_back({{22.0 + 1.5 * k, k % 2 ? 4.2 : 5.8}, {k % 3 ? 0.8 : -0.8, 0}, 0.25});
  norm::sim::RobotState s{{20, 5}, 0, 0.8, 0};
  norm::nav::Plan plan = planner.plan(s.pos, {38, 5}, people);
  for (auto _ : st) benchmark::DoNotOptimize(mppi.compute(s, plan.path, {38, 5}, people).v);
  st.counters["rollouts/s"] = benchmark::Counter(static_cast<double>(st.iterations() * st.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Mppi)->Name("mppi")->ArgNames({"samples", "threads"})->ArgsProduct({{1000, 2000}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter("Global planner, ratios in this run",
                                 {R{"plan/office/across", "plan/office/10m", "across the map vs a 10 m replan"},
                                  R{"mppi/samples:2000/threads:1/real_time", "mppi/samples:1000/threads:1/real_time", "2,000 vs 1,000 samples"},
                                  R{"mppi/samples:2000/threads:1/real_time", "mppi/samples:2000/threads:2/real_time", "2 threads: the speed-up"}},
                                 "a control cycle at 20 Hz has 50 ms; Nav2's MPPI at 2,000 x 56: 7.5-12 ms per iteration"));
}
