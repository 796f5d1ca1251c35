// `norm check` speed: the whole front end (parse + check) on the thesis
// norms and on generated bases, with parsing alone as the baseline measured
// in the same run. Prints ms per check and the check/parse ratio.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "bench/generate.h"
#include "bench/ratio_reporter.h"
#include "compiler/sema/compile.h"

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void run_check(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    norm::SourceManager sm;
    norm::DiagnosticBag diags;
    auto p = norm::compile_source("bench.norm", text, sm, diags);
    if (!p) state.SkipWithError("the benchmark input does not check");
    benchmark::DoNotOptimize(p);
  }
  state.counters["bytes"] = static_cast<double>(text.size());
}

void run_parse(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    norm::SourceManager sm;
    norm::DiagnosticBag diags;
    norm::FileId id = sm.add("bench.norm", text);
    auto f = norm::parse_file(sm, id, diags);
    if (!f) state.SkipWithError("the benchmark input does not parse");
    benchmark::DoNotOptimize(f);
  }
}

const std::string& thesis() {
  static const std::string t = read(NORM_SOURCE_DIR "/norms/social-speed.norm");
  return t;
}

const std::string& generated(int ops) {
  static std::map<int, std::string> cache;
  auto it = cache.find(ops);
  if (it == cache.end())
    it = cache.emplace(ops, norm::bench::generate_base({ops, 10, 8, 6, 1})).first;
  return it->second;
}

void BM_Check_Thesis(benchmark::State& s) { run_check(s, thesis()); }
void BM_Parse_Thesis(benchmark::State& s) { run_parse(s, thesis()); }
void BM_Check_Generated(benchmark::State& s) { run_check(s, generated(static_cast<int>(s.range(0)))); }
void BM_Parse_Generated(benchmark::State& s) { run_parse(s, generated(static_cast<int>(s.range(0)))); }

BENCHMARK(BM_Parse_Thesis)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Check_Thesis)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Parse_Generated)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Check_Generated)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "ratios (same run)",
          {{"BM_Check_Thesis", "BM_Parse_Thesis", "checking on top of parsing"},
           {"BM_Check_Generated/1000", "BM_Parse_Generated/1000", "checking on top of parsing"},
           {"BM_Check_Generated/1000", "BM_Check_Generated/100", "10x the norm base"}},
          "(1000/100 near 10x: the front end is linear in the norm base)"));
}
