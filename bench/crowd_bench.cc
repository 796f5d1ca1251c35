// The crowd's speed: N people in an open area at 0.25 people per square
// metre, each walking between random waypoints; ms per step and
// agent-steps per second. References (from the issue, this kind of
// machine): pedsim 1.0 ms per step for 100 agents and 36-42 ms for 1,000;
// RVO2 (ORCA) 1.1-2.0 ms for 1,000. Target: <= 1 ms for 1,000 on one core,
// <= 15 ms for 10,000.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/ratio_reporter.h"
#include "sim/crowd.h"
#include "sim/random.h"

namespace {

using namespace norm::sim;

Scenario open_area(int n) {
  Scenario s;
  double side = std::sqrt(n / 0.25);
  Random r(42);
  for (int i = 0; i < n; ++i) {
    PedestrianSpec p;
    p.start = {r.uniform() * side, r.uniform() * side};
    p.waypoints.push_back({{r.uniform() * side, r.uniform() * side}, 0.5});
    p.waypoints.push_back({{r.uniform() * side, r.uniform() * side}, 0.5});
    p.speed = 1.2;
    s.pedestrians.push_back(p);
  }
  return s;
}

void BM_Crowd(benchmark::State& st) {
  Scenario s = open_area(static_cast<int>(st.range(0)));
  Crowd c(s);
  for (int i = 0; i < 20; ++i) c.step(0.05, {});  // settle
  for (auto _ : st) {
    c.step(0.05, {});
    benchmark::DoNotOptimize(c.people().data());
  }
  st.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(st.iterations() * st.range(0)), benchmark::Counter::kIsRate);
}
// The same 100 steps (5 s) for every size, so the crowds have moved alike.
BENCHMARK(BM_Crowd)->Name("crowd")->Arg(100)->Arg(1000)->Arg(10000)->Iterations(100)->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter("Crowd, ratios in this run",
                                 {R{"crowd/1000/iterations:100/repeats:3_median", "crowd/100/iterations:100/repeats:3_median", "10x the people (linear would be 10)"},
                                  R{"crowd/10000/iterations:100/repeats:3_median", "crowd/1000/iterations:100/repeats:3_median", "10x the people (linear would be 10)"}},
                                 "references: pedsim 1.0 ms/step at 100, 36-42 ms at 1,000; RVO2 1.1-2.0 ms at 1,000"));
}
