// The front end's speed: parsing (the hand-written parser, and ANTLR's as
// the baseline it replaced), checking (parse + check, `norm check` without
// the analysis) and the whole front end (parse, check and lower to the
// network, `norm build` without writing the file) on the thesis norms and
// on generated bases of 100 to 10,000 operators. Prints the time of each
// and the ratios of the same run.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <malloc.h>

#include <fstream>
#include <sstream>

#include "bench/generate.h"
#include "bench/ratio_reporter.h"
#include "compiler/rete/lower.h"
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

void run_parse(benchmark::State& state, const std::string& text, norm::ParseLimits::Parser parser) {
  norm::ParseLimits limits;
  limits.parser = parser;
  for (auto _ : state) {
    norm::SourceManager sm;
    norm::DiagnosticBag diags;
    norm::FileId id = sm.add("bench.norm", text);
    auto f = norm::parse_file(sm, id, diags, limits);
    if (!f) state.SkipWithError("the benchmark input does not parse");
    benchmark::DoNotOptimize(f);
  }
}

void run_front_end(benchmark::State& state, const std::string& text) {
  std::size_t nodes = 0;
  for (auto _ : state) {
    norm::SourceManager sm;
    norm::DiagnosticBag diags;
    auto p = norm::compile_source("bench.norm", text, sm, diags);
    if (!p) {
      state.SkipWithError("the benchmark input does not check");
      break;
    }
    norm::rt::Network net = norm::lower(*p, &sm);
    nodes = net.nodes.size();
    benchmark::DoNotOptimize(net);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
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
void BM_Parse_Thesis(benchmark::State& s) { run_parse(s, thesis(), norm::ParseLimits::Parser::Fast); }
void BM_Check_Generated(benchmark::State& s) { run_check(s, generated(static_cast<int>(s.range(0)))); }
int ops(const benchmark::State& s) { return static_cast<int>(s.range(0)); }
void BM_Parse_Generated(benchmark::State& s) { run_parse(s, generated(ops(s)), norm::ParseLimits::Parser::Fast); }
void BM_ParseAntlr_Generated(benchmark::State& s) {
  run_parse(s, generated(ops(s)), norm::ParseLimits::Parser::Antlr);
}
void BM_FrontEnd_Generated(benchmark::State& s) { run_front_end(s, generated(ops(s))); }

BENCHMARK(BM_Parse_Thesis)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Check_Thesis)->Unit(benchmark::kMicrosecond);
// Two seconds each, so that the 10,000-operator runs repeat a few times
// and the first one (which pays for fresh pages) weighs little.
BENCHMARK(BM_Parse_Generated)->Arg(100)->Arg(1000)->Arg(10000)->MinTime(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAntlr_Generated)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Check_Generated)->Arg(100)->Arg(1000)->Arg(10000)->MinTime(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontEnd_Generated)->Arg(100)->Arg(1000)->Arg(10000)->MinTime(2)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // glibc gives the freed heap back to the system at the end of each
  // iteration of some sizes and not of others, and a page touched again
  // costs as much as the parse of its contents on this machine: the runs
  // would compare page faults, not the front end. Keeping the freed memory
  // makes every size reuse its pages. (`norm build` runs once, cold: its
  // times are in docs/runtime.md beside these.)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  // The generated runs are named with their minimum time.
  auto gen = [](const char* bench, int ops) { return fmt::format("BM_{}/{}/min_time:2.000", bench, ops); };
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "ratios (same run)",
          {{"BM_Check_Thesis", "BM_Parse_Thesis", "checking on top of parsing"},
           {gen("Check_Generated", 1000), gen("Parse_Generated", 1000), "checking on top of parsing, 1,000 operators"},
           {"BM_ParseAntlr_Generated/1000", gen("Parse_Generated", 1000), "ANTLR's parse / the hand-written one, 1,000"},
           {"BM_ParseAntlr_Generated/10000", gen("Parse_Generated", 10000), "the same, 10,000 operators"},
           {gen("Parse_Generated", 10000), gen("Parse_Generated", 1000), "parse: 10x the operators"},
           {gen("Check_Generated", 10000), gen("Check_Generated", 1000), "parse + check: 10x the operators"},
           {gen("FrontEnd_Generated", 1000), gen("FrontEnd_Generated", 100), "front end: 10x the operators"},
           {gen("FrontEnd_Generated", 10000), gen("FrontEnd_Generated", 1000), "front end: 10x the operators"}},
          "(near 10x: linear in the norm base)"));
}
