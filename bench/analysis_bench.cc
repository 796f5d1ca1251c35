// The preference analysis: the thesis norms, and generated bases of growing
// size (8 enum and 6 numeric attributes, 10 conditions per operator). The
// baseline of the same run is the front end alone (parse + check), so the
// ratio says what the analysis adds to `norm check`; from 100 to 800
// operators (the pairwise mode) the ratios of the analysis to itself show
// its growth (n^2 is 4x for twice the operators). The counters prove the
// work: operators, regions found, searches made, steps, and whether the
// pairwise mode ran.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

#include "bench/generate.h"
#include "bench/ratio_reporter.h"
#include "compiler/analysis/analysis.h"
#include "compiler/sema/compile.h"

namespace {

norm::Program compile(const std::string& text) {
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  auto p = norm::compile_source("bench.norm", text, sm, diags);
  return p ? *p : norm::Program{};
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string& source(int ops) {
  static std::map<int, std::string> cache;
  auto it = cache.find(ops);
  if (it == cache.end()) {
    std::string text = ops == 0 ? read(NORM_SOURCE_DIR "/norms/social-speed.norm")
                                : norm::bench::generate_base({ops, 10, 8, 6, 1});
    it = cache.emplace(ops, std::move(text)).first;
  }
  return it->second;
}

void BM_FrontEnd(benchmark::State& state) {
  const std::string& text = source(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(compile(text));
}

void BM_Analysis(benchmark::State& state) {
  norm::Program p = compile(source(static_cast<int>(state.range(0))));
  std::size_t regions = 0, searches = 0, steps = 0, pairwise = 0;
  for (auto _ : state) {
    // A budget no size here reaches (the default, 2,000,000 steps, stops
    // the 800-operator analysis about a third of the way).
    norm::AnalysisOptions o;
    o.max_work = 1'000'000'000;
    norm::Analysis a = norm::analyze(p, o);
    regions = a.regions.size();
    searches = a.searches;
    steps = static_cast<std::size_t>(a.steps);
    pairwise = a.pairwise;
    benchmark::DoNotOptimize(a);
  }
  state.counters["operators"] = static_cast<double>(p.operators().size());
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["searches"] = static_cast<double>(searches);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["pairwise"] = static_cast<double>(pairwise);
}

// Argument 0 is the thesis's norms; others are generated operator counts.
// 25: full enumeration; 50 and more: the pairwise mode.
BENCHMARK(BM_FrontEnd)->Arg(0)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Analysis)
    ->Arg(0)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "analysis / front end (same run; 0 = the thesis norms)",
          {{"BM_Analysis/0", "BM_FrontEnd/0", ""},
           {"BM_Analysis/25", "BM_FrontEnd/25", ""},
           {"BM_Analysis/50", "BM_FrontEnd/50", ""},
           {"BM_Analysis/100", "BM_FrontEnd/100", ""},
           {"BM_Analysis/200", "BM_FrontEnd/200", ""},
           {"BM_Analysis/400", "BM_FrontEnd/400", "target: the analysis of 400 under 1 s"},
           {"BM_Analysis/200", "BM_Analysis/100", "growth, 2x the operators (n^2: 4x)"},
           {"BM_Analysis/400", "BM_Analysis/200", "growth, 2x the operators (n^2: 4x)"},
           {"BM_Analysis/800", "BM_Analysis/400", "growth, 2x the operators (n^2: 4x)"},
           {"BM_Analysis/800", "BM_Analysis/100", "growth, 8x the operators (n^2: 64x)"}}));
}
