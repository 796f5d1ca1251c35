// The crowd's speed, ms per step, on the product's own path (Crowd::step
// with walls, queues and a moving robot). Headline: the thesis's office map
// (examples/office/office-map.yaml), tiled so that every copy holds 100
// people (0.1 people per square metre of floor): 1, 10 and 100 copies for
// 100, 1,000 and 10,000 people. In each copy 95 people walk between random
// points of the floor and 5 queue at the copy's counter; one robot drives
// up and down the first copy's corridor. Variant: an open area without walls,
// queues or robot, at 0.25 people per square metre. Counters prove the
// setup (people, walls, queues, queued people, robot).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bench/ratio_reporter.h"
#include "sim/crowd.h"
#include "sim/random.h"
#include "sim/scenario.h"

namespace {

using namespace norm::sim;

const Scenario& office() {
  static Scenario s = [] {
    std::vector<std::string> errors;
    auto sc = load_scenario(std::string(NORM_SOURCE_DIR) + "/examples/office/scenario-0.yaml", errors);
    if (!sc) std::abort();
    return *sc;
  }();
  return s;
}

// A point on the office's floor (its rooms and corridors, see
// office-map.yaml), clear of walls by 0.5 m, drawn from `r`.
Vec2 free_point(const World& w, Random& r, Vec2 offset) {
  auto in = [](Vec2 p, double x0, double y0, double x1, double y1) {
    return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1;
  };
  for (;;) {
    Vec2 p{r.uniform() * 80, r.uniform() * 20 - 5};
    bool floor = in(p, 0, 0, 18, 10) || in(p, 18, 3.5, 40, 6.5) || in(p, 26, 0, 28, 10) ||
                 in(p, 34, 0, 36, 10) || in(p, 40, 0, 58, 10) || in(p, 58, -5, 80, 15);
    if (floor && w.field.clearance(p) > 0.5) return p + offset;
  }
}

// `copies` offices side by side along y (30 m apart), 100 people each.
Scenario tiled_office(int copies) {
  const Scenario& one = office();
  Scenario s;
  s.name = "office-tiled";
  Random r(42);
  for (int c = 0; c < copies; ++c) {
    Vec2 off{0, 30.0 * c};
    for (const Segment& g : one.world.walls) s.world.walls.push_back({g.a + off, g.b + off});
    for (const QueueSpec& q : one.queues) {
      QueueSpec qc = q;
      qc.name = q.name + "-" + std::to_string(c);
      qc.head = q.head + off;
      s.queues.push_back(qc);
    }
    for (int i = 0; i < 100; ++i) {
      PedestrianSpec p;
      p.start = free_point(one.world, r, off);
      p.speed = 1.2;
      if (i % 20 == 0) {
        p.queue = s.queues.back().name;  // 5 of 100 join the queue at once, then walk back
      } else {
        p.waypoints.push_back({free_point(one.world, r, off), 0.5});
        p.waypoints.push_back({free_point(one.world, r, off), 0.5});
      }
      s.pedestrians.push_back(p);
    }
  }
  s.world.finish();
  return s;
}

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

// The robot drives at 0.8 m/s up and down the first copy's corridor (x 18-40, y 5).
Body robot_at(int step) {
  double t = step * 0.05, span = 22 / 0.8, phase = std::fmod(t, 2 * span);
  double x = phase < span ? 18 + 0.8 * phase : 40 - 0.8 * (phase - span);
  return Body{{x, 5}, {phase < span ? 0.8 : -0.8, 0}, 0.3};
}

void BM_Office(benchmark::State& st) {
  Scenario s = tiled_office(static_cast<int>(st.range(0)) / 100);
  Crowd c(s);
  int k = 0;
  for (; k < 20; ++k) c.step(0.05, {robot_at(k)});  // settle
  for (auto _ : st) {
    c.step(0.05, {robot_at(k++)});
    benchmark::DoNotOptimize(c.people().data());
  }
  std::size_t queued = 0;
  for (std::size_t i = 0; i < c.people().size(); ++i) queued += c.in_queue(i);
  st.counters["people"] = static_cast<double>(c.people().size());
  st.counters["walls"] = static_cast<double>(s.world.walls.size());
  st.counters["queues"] = static_cast<double>(s.queues.size());
  st.counters["queued"] = static_cast<double>(queued);
  st.counters["robot"] = 1;
  st.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(st.iterations() * st.range(0)), benchmark::Counter::kIsRate);
}
// The same 100 steps (5 s) for every size, so the crowds have moved alike.
BENCHMARK(BM_Office)->Name("crowd/office")->Arg(100)->Arg(1000)->Arg(10000)->Iterations(100)->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

void BM_Open(benchmark::State& st) {
  Scenario s = open_area(static_cast<int>(st.range(0)));
  Crowd c(s);
  for (int i = 0; i < 20; ++i) c.step(0.05, {});  // settle
  for (auto _ : st) {
    c.step(0.05, {});
    benchmark::DoNotOptimize(c.people().data());
  }
  st.counters["people"] = static_cast<double>(c.people().size());
  st.counters["walls"] = 0;
  st.counters["agent_steps/s"] =
      benchmark::Counter(static_cast<double>(st.iterations() * st.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Open)->Name("crowd/open-area")->Arg(100)->Arg(1000)->Arg(10000)->Iterations(100)->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  const std::string m = "/iterations:100/repeats:3_median";
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "Crowd, ratios in this run",
          {R{"crowd/office/1000" + m, "crowd/office/100" + m, "office: 10x the people (linear: 10)"},
           R{"crowd/office/10000" + m, "crowd/office/1000" + m, "office: 10x the people (linear: 10)"},
           R{"crowd/office/1000" + m, "crowd/open-area/1000" + m, "office (walls, queues, robot) vs open area"}},
          "target: the office at 1,000 people <= 1 ms per step on one core"));
}
