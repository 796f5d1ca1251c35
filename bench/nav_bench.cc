// The global planner on the office map: a plan across the whole map and a
// 10 m replan (what following a walking person asks for every cycle).
#include <benchmark/benchmark.h>

#include "bench/ratio_reporter.h"
#include "nav/mppi.h"
#include "nav/planner.h"
#include "sim/scenario.h"

#include <limits>
#include <string>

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

// One MPPI iteration (Nav2's benchmark size is 2,000 x 56) in the office
// corridor, walls and the plan present, with 10 people inside the
// horizon's reach, walking or standing on both sides of the robot's way.
// Two settings, as the two angle critics never run together (Nav2's
// neither): "path-angle" (the robot faces away from the target) and
// "goal-angle" (within 1 m of a goal with a heading). Counters: the people
// and critics the cycle scored, and the kernel's instruction set.
std::vector<norm::sim::Body> ten_people() {
  std::vector<norm::sim::Body> people;
  for (int k = 0; k < 10; ++k)
    people.push_back({{20.8 + 0.5 * k, k % 2 ? 4.3 : 5.7}, {k % 3 ? 0.6 : -0.6, 0}, 0.25});
  return people;
}

void run_mppi(benchmark::State& st, norm::sim::RobotState s, norm::nav::Vec2 goal, double goal_heading) {
  const norm::sim::Scenario& sc = office();
  norm::nav::MppiConfig cfg;
  cfg.samples = static_cast<int>(st.range(0));
  cfg.threads = static_cast<int>(st.range(1));
  cfg.robot = sc.robot.limits;
  norm::nav::Mppi mppi(sc.world, cfg);
  norm::nav::GlobalPlanner planner(sc.world);
  std::vector<norm::sim::Body> people = ten_people();
  norm::nav::Plan plan = planner.plan(s.pos, goal);
  for (auto _ : st) benchmark::DoNotOptimize(mppi.compute(s, plan.path, goal, people, goal_heading).v);
  const norm::nav::CycleStats& c = mppi.last_stats();
  st.counters["people"] = c.people_scored;
  st.counters["critics"] = c.critics_active;
  st.counters["path_angle"] = c.path_angle;
  st.counters["goal_angle"] = c.goal_angle;
  st.counters["walls"] = static_cast<double>(sc.world.walls.size());
  std::string isa = norm::nav::Mppi::kernel_isa();
  st.counters["vector_bits"] = isa == "avx512f" ? 512 : isa == "avx2" ? 256 : 128;
  st.counters["rollouts/s"] = benchmark::Counter(static_cast<double>(st.iterations() * st.range(0)), benchmark::Counter::kIsRate);
}

void BM_MppiPathAngle(benchmark::State& st) {  // at (20, 5) facing -x, the target ahead along +x
  run_mppi(st, {{20, 5}, 3.1, 0.2, 0}, {38, 5}, std::numeric_limits<double>::quiet_NaN());
}
BENCHMARK(BM_MppiPathAngle)->Name("mppi/path-angle")->ArgNames({"samples", "threads"})->ArgsProduct({{1000, 2000}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_MppiGoalAngle(benchmark::State& st) {  // 0.8 m before the goal, asked to face +y there
  run_mppi(st, {{22.2, 5}, 0, 0.5, 0}, {23, 5}, 1.5707963);
}
BENCHMARK(BM_MppiGoalAngle)->Name("mppi/goal-angle")->ArgNames({"samples", "threads"})->ArgsProduct({{1000, 2000}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter("Global planner, ratios in this run",
                                 {R{"plan/office/across", "plan/office/10m", "across the map vs a 10 m replan"},
                                  R{"mppi/path-angle/samples:2000/threads:1/real_time", "mppi/path-angle/samples:1000/threads:1/real_time", "2,000 vs 1,000 samples"},
                                  R{"mppi/path-angle/samples:2000/threads:1/real_time", "mppi/path-angle/samples:2000/threads:2/real_time", "2 threads: the speed-up"},
                                  R{"mppi/goal-angle/samples:2000/threads:1/real_time", "mppi/path-angle/samples:2000/threads:1/real_time", "goal-angle vs path-angle setting"}},
                                 "a control cycle at 20 Hz has 50 ms; target: 2,000 x 56 on one thread <= 1 ms"));
}
