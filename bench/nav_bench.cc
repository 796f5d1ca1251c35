// The global planner on the office map: a plan across the whole map and a
// 10 m replan (what following a walking person asks for every cycle).
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.h"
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

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter("Global planner, ratios in this run",
                                 {R{"plan/office/across", "plan/office/10m", "across the map vs a 10 m replan"}},
                                 "a control cycle at 20 Hz has 50 ms"));
}
