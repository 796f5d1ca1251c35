// The preference analysis: the thesis norms, and generated bases of growing
// size (8 enum and 6 numeric attributes, 10 conditions per operator). The
// baseline of the same run is the front end alone (parse + check), so the
// ratio says what the analysis adds to `norm check`.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

#include "bench/generate.h"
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
  std::size_t regions = 0, searches = 0;
  for (auto _ : state) {
    norm::Analysis a = norm::analyze(p);
    regions = a.regions.size();
    searches = a.searches;
    benchmark::DoNotOptimize(a);
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["searches"] = static_cast<double>(searches);
}

// Argument 0 is the thesis's norms; others are generated operator counts.
BENCHMARK(BM_FrontEnd)->Arg(0)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Analysis)->Arg(0)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    fmt::print("\nanalysis / front end (same run):\n");
    for (const char* arg : {"0", "25", "50"}) {
      std::string a = fmt::format("BM_Analysis/{}", arg), f = fmt::format("BM_FrontEnd/{}", arg);
      if (times_.count(a) && times_.count(f) && times_[f] > 0)
        fmt::print("  {:<4} {:>8.2f}x   ({} = the thesis norms)\n", arg, times_[a] / times_[f], "0");
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
