// The decision cycle's speed (issue: RETE compiler and runtime).
//
// cycle/thesis/rete       one cycle on norms/social-speed.norm: six input
//                         values set (the environment's topology and
//                         density, the followed person's distance and
//                         interaction, two other people's distances), then
//                         step(); per-cycle median and p99.9 as counters
//                         (timer_ns: what the clock reads add to each), and
//                         heap allocations per cycle.
// cycle/thesis/reference  the same cycles with the from-scratch reference
//                         matcher and decision procedure (the baseline).
// compile/N, cycle/N      generated bases of N operators: compile + lower
//                         time and .normc size; per-cycle time when 1% (or
//                         10%) of the input values change.
//
// Soar is not run here: bench/soar_bench.cc runs these cycles against Soar
// 9.6 embedded, in one process, when the build is given a Soar build.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>

#include "bench/generate.h"
#include "bench/ratio_reporter.h"
#include "bench/scale_cycle.h"
#include "bench/thesis_cycle.h"
#include "compiler/analysis/decision.h"
#include "compiler/analysis/match.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "norm/agent.h"
#include "runtime/jit/jit.h"
#include "runtime/network.h"
#include "runtime/normc.h"

// Counting allocations: every operator new of the process goes through here
// (malloc and free underneath, which GCC flags as mismatched: they are not).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<std::uint64_t> g_allocs{0};
void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace norm;

struct Compiled {
  std::optional<Program> program;
  rt::NetworkPtr net;
};

Compiled compile_text(const std::string& name, const std::string& text) {
  SourceManager sm;
  DiagnosticBag diags;
  Compiled c;
  c.program = compile_source(name, text, sm, diags);
  if (!c.program || diags.has_errors()) {
    std::fprintf(stderr, "%s does not compile\n", name.c_str());
    std::exit(1);
  }
  c.net = std::make_shared<const rt::Network>(lower(*c.program, &sm));
  return c;
}

const Compiled& thesis() {
  static Compiled c = [] {
    std::ifstream in(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm");
    std::stringstream ss;
    ss << in.rdbuf();
    SourceManager sm;
    DiagnosticBag diags;
    Compiled r;
    r.program = compile_file(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", sm, diags);
    r.net = std::make_shared<const rt::Network>(lower(*r.program, &sm));
    return r;
  }();
  return c;
}

using Frame = bench::ThesisFrame;

void report_percentiles(benchmark::State& st, std::vector<double>& ns) {
  if (ns.empty()) return;
  std::sort(ns.begin(), ns.end());
  st.counters["median_ns"] = ns[ns.size() / 2];
  st.counters["p99.9_ns"] = ns[std::min(ns.size() - 1, ns.size() * 999 / 1000)];
}

// range(0): people perceived (the followed one and others); 3 by default,
// 50 for a crowd (the joins look up a person's elements by object id).
void thesis_cycles(benchmark::State& st, bool beta_index, bool flip_tables = true, bool by_attr = false) {
  const Compiled& c = thesis();
  rt::AgentOptions ao;
  ao.timing = false;  // the benchmark times the whole cycle itself
  ao.jit = st.range(1) != 0;
  ao.beta_index = beta_index;
  ao.flip_tables = flip_tables;
  rt::Agent agent(c.net, ao);
  std::string error;
  bench::ThesisInputs inputs(agent, static_cast<std::size_t>(st.range(0)), error, by_attr);
  if (!error.empty()) st.SkipWithError(error.c_str());
  std::vector<Frame> fs = bench::thesis_frames(4096);
  auto cycle = [&](const Frame& f) {
    inputs.set(f);
    return agent.step().selected;
  };
  for (const Frame& f : fs) cycle(f);  // warm the pools
  std::vector<double> ns;
  ns.reserve(1 << 22);
  std::size_t i = 0;
  std::uint64_t a0 = g_allocs.load();
  std::uint64_t cycles = 0;
  for (auto _ : st) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(cycle(fs[i]));
    auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    i = (i + 1) % fs.size();
    ++cycles;
  }
  st.counters["allocs/cycle"] = static_cast<double>(g_allocs.load() - a0) / static_cast<double>(cycles);
  report_percentiles(st, ns);
  st.counters["timer_ns"] = bench::timer_median_ns();
  st.counters["flip_tables"] = flip_tables;
  st.counters["proposed"] = static_cast<double>(agent.last().candidates.size());  // operators proposed, last cycle
}
void BM_ThesisRete(benchmark::State& st) { thesis_cycles(st, true); }
BENCHMARK(BM_ThesisRete)
    ->Name("cycle/thesis/rete")
    ->ArgNames({"people", "jit"})
    ->ArgsProduct({{3, 50}, {0, 1}});
// The baseline of the beta index, in the same run: right activations scan
// whole memories (AgentOptions::beta_index off).
void BM_ThesisScan(benchmark::State& st) { thesis_cycles(st, false); }
// The flip tables' baseline, in the same run: a change tests the memories
// whose constants lie between its old and new value (AgentOptions::flip_tables off).
void BM_ThesisTests(benchmark::State& st) { thesis_cycles(st, true, false); }
BENCHMARK(BM_ThesisTests)->Name("cycle/thesis/rete-tests")->ArgNames({"people", "jit"})->Args({3, 0});
// The six updates by object id and AttrRef instead of InputRefs: each
// checks the object and the schema again.
void BM_ThesisByAttr(benchmark::State& st) { thesis_cycles(st, true, true, true); }
BENCHMARK(BM_ThesisByAttr)->Name("cycle/thesis/rete-by-attr")->ArgNames({"people", "jit"})->Args({3, 0});
BENCHMARK(BM_ThesisScan)->Name("cycle/thesis/rete-scan")->ArgNames({"people", "jit"})->Args({50, 0});

void BM_ThesisReference(benchmark::State& st) {
  const Compiled& c = thesis();
  const Program& p = *c.program;
  PreferenceTable table(p);
  WorkingMemory wm = WorkingMemory::empty(p);
  Index env_t = p.types[0].attrs[p.types[0].find("environment")].type.id;
  Index ag_t = p.types[0].attrs[p.types[0].find("agent")].type.id;
  const ObjectType& et = p.types[env_t];
  const ObjectType& at = p.types[ag_t];
  auto ev = [&](const ObjectType& t, const char* attr, int i) {
    Value v;
    v.kind = TypeKind::Enum;
    v.enum_id = t.attrs[t.find(attr)].type.id;
    v.integer = i;
    return v;
  };
  auto len = [](double d) {
    Value v;
    v.kind = TypeKind::Real;
    v.dim = Dim::Length;
    v.real = d;
    return v;
  };
  wm.objects.push_back({env_t, std::vector<std::optional<Value>>(et.attrs.size())});
  for (int k = 0; k < 3; ++k) {
    wm.objects.push_back({ag_t, std::vector<std::optional<Value>>(at.attrs.size())});
    Value b;
    b.kind = TypeKind::Bool;
    b.integer = k == 0;
    wm.objects.back().attrs[at.find("target")] = b;
    Value idv;
    idv.kind = TypeKind::Int;
    idv.integer = k + 1;
    wm.objects.back().attrs[at.find("id")] = idv;
    wm.objects.back().attrs[at.find("interaction")] = ev(at, "interaction", 2);
  }
  std::vector<Frame> fs = bench::thesis_frames(4096);
  std::size_t i = 0;
  static const int inter_index[] = {0, 1, 2, 3};
  for (auto _ : st) {
    const Frame& f = fs[i];
    wm.objects[0].attrs[et.find("topology")] = ev(et, "topology", f.topology);
    wm.objects[0].attrs[et.find("density")] = ev(et, "density", f.density);
    wm.objects[1].attrs[at.find("distance")] = len(f.target_distance);
    wm.objects[1].attrs[at.find("interaction")] = ev(at, "interaction", inter_index[f.interaction]);
    wm.objects[2].attrs[at.find("distance")] = len(f.d2);
    wm.objects[3].attrs[at.find("distance")] = len(f.d3);
    elaborate(p, wm);
    Outcome o = decide(p, table, proposed(p, wm), active_preferences(p, wm));
    benchmark::DoNotOptimize(o.kind);
    i = (i + 1) % fs.size();
  }
}
BENCHMARK(BM_ThesisReference)->Name("cycle/thesis/reference");

// ---- scale ----

const Compiled& base(int ops) {
  static std::map<int, Compiled> cache;
  auto it = cache.find(ops);
  if (it != cache.end()) return it->second;
  bench::BaseShape shape;
  shape.operators = ops;
  return cache[ops] = compile_text("base.norm", bench::generate_base(shape));
}

void BM_Compile(benchmark::State& st) {
  bench::BaseShape shape;
  shape.operators = static_cast<int>(st.range(0));
  std::string text = bench::generate_base(shape);
  std::size_t bytes = 0;
  for (auto _ : st) {
    Compiled c = compile_text("base.norm", text);
    bytes = rt::write_normc(*c.net).size();
    benchmark::DoNotOptimize(c.net.get());
  }
  st.counters["normc_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_Compile)->Name("compile")->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Where a mean far above the median comes from: the median of the token
// changes a cycle makes (0: most cycles change no match) and the share of
// the time spent in the cycles that make 1,000 or more (a change of an
// environment value that hundreds of operators test), and their share of
// the cycles.
void report_token_shape(benchmark::State& st, const std::vector<double>& ns, std::vector<std::uint32_t> toks) {
  if (toks.empty()) return;
  double all = 0, heavy = 0, n_heavy = 0;
  for (std::size_t i = 0; i < ns.size(); ++i) {
    all += ns[i];
    if (toks[i] >= 1000) heavy += ns[i], ++n_heavy;
  }
  st.counters["heavy_time"] = all > 0 ? heavy / all : 0;
  st.counters["heavy_cycles"] = n_heavy / static_cast<double>(ns.size());
  std::nth_element(toks.begin(), toks.begin() + static_cast<std::ptrdiff_t>(toks.size() / 2), toks.end());
  st.counters["tok_median"] = toks[toks.size() / 2];
}

// 20 people with 6 numeric attributes and an environment with 8 enums: 168
// input values. range(1) = how many change per cycle (2 = 1%, 17 = 10%):
// a numeric value drifts by 0.1 m, an enum takes a random value.
void scale_cycles(benchmark::State& st, bool beta_index, bool flip_tables = true) {
  const Compiled& c = base(static_cast<int>(st.range(0)));
  rt::AgentOptions ao;
  ao.timing = false;
  ao.jit = st.range(3) != 0;
  ao.beta_index = beta_index;
  ao.flip_tables = flip_tables;
  rt::Agent agent(c.net, ao);
  bench::ScaleInputs inputs(agent);
  agent.step();
  std::int64_t changes = st.range(1);
  bool others_only = st.range(2) != 0;  // only people other than the followed one change
  std::uint64_t activity0 = agent.token_activity(), tests0 = agent.alpha_tests(), cycles = 0;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::vector<std::uint32_t> toks;  // token changes of each timed cycle (read outside the timed interval)
  toks.reserve(1 << 20);
  for (auto _ : st) {
    const std::uint64_t before = agent.token_activity();
    auto t0 = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < changes; ++k) inputs.change(others_only);
    benchmark::DoNotOptimize(agent.step().selected);
    auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity()) {
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      toks.push_back(static_cast<std::uint32_t>(agent.token_activity() - before));
    }
    ++cycles;
  }
  report_token_shape(st, ns, toks);
  report_percentiles(st, ns);
  st.counters["tokens"] = agent.live_tokens();
  double activity = static_cast<double>(agent.token_activity() - activity0) / static_cast<double>(cycles);
  st.counters["tok_changes/cycle"] = activity;
  // The alpha memories an element change is tested against: with the index
  // of constants, only those whose verdict the change can flip; with the
  // flip tables, none (the table gives the flips of a change of class).
  st.counters["flip_tables"] = flip_tables;
  st.counters["proposed"] = static_cast<double>(agent.last().candidates.size());  // operators proposed, last cycle
  st.counters["alpha_tests/cycle"] =
      static_cast<double>(agent.alpha_tests() - tests0) / static_cast<double>(cycles);
}
void BM_ScaleCycle(benchmark::State& st) { scale_cycles(st, true); }
void BM_ScaleScan(benchmark::State& st) { scale_cycles(st, false); }
void BM_ScaleTests(benchmark::State& st) { scale_cycles(st, true, false); }
// The flip tables' baseline (changes tested memory by memory), in the same run.
BENCHMARK(BM_ScaleTests)
    ->Name("cycle-tests")
    ->ArgNames({"ops", "changes", "others", "jit"})
    ->ArgsProduct({{100, 10000}, {2, 17}, {0, 1}, {0}});
// The beta index's baseline (whole-memory scans), in the same run.
BENCHMARK(BM_ScaleScan)
    ->Name("cycle-scan")
    ->ArgNames({"ops", "changes", "others", "jit"})
    ->Args({100, 2, 1, 0})
    ->Args({10000, 2, 1, 0})
    ->Args({100, 2, 0, 0})
    ->Args({1000, 2, 0, 0})
    ->Args({10000, 2, 0, 0});
// (operators, changes per cycle, only others change)
BENCHMARK(BM_ScaleCycle)
    ->Name("cycle")
    ->ArgNames({"ops", "changes", "others", "jit"})
    ->ArgsProduct({{100, 1000, 10000}, {2, 17}, {0, 1}, {0}})
    ->Args({1000, 2, 0, 1})
    ->Args({10000, 2, 0, 1})
    ->Args({1000, 17, 0, 1})
    ->Args({10000, 17, 0, 1});

// Compiling a network's alpha tests to native code (runtime/jit): the
// thesis's norms (0) and generated bases.
void BM_JitCompile(benchmark::State& st) {
  const Compiled& c = st.range(0) == 0 ? thesis() : base(static_cast<int>(st.range(0)));
  std::size_t compiled = 0;
  for (auto _ : st) {
    std::string error;
    auto jit = rt::Jit::compile(*c.net, error);
    if (!jit) {
      st.SkipWithError(error.c_str());
      return;
    }
    compiled = jit->compiled();
  }
  st.counters["alpha_memories"] = static_cast<double>(compiled);
}
BENCHMARK(BM_JitCompile)
    ->Name("jit-compile")
    ->Arg(0)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  using R = norm::bench::RatioReporter::Ratio;
  return norm::bench::run_with_ratios(
      argc, argv,
      norm::bench::RatioReporter(
          "Decision cycle, ratios in this run",
          {R{"cycle/thesis/reference", "cycle/thesis/rete/people:3/jit:0",
             "the RETE runtime is this many times faster"},
           R{"cycle/thesis/rete/people:50/jit:0", "cycle/thesis/rete/people:3/jit:0",
             "50 people perceived instead of 3"},
           R{"cycle/thesis/rete/people:3/jit:0", "cycle/thesis/rete/people:3/jit:1",
             "the JIT's speed-up, thesis norms"},
           R{"cycle/thesis/rete/people:50/jit:0", "cycle/thesis/rete/people:50/jit:1",
             "the JIT's speed-up, 50 people"},
           R{"cycle/ops:10000/changes:2/others:0/jit:0", "cycle/ops:100/changes:2/others:0/jit:0",
             "10,000 vs 100 operators, 1% of inputs change"},
           R{"cycle/ops:10000/changes:2/others:1/jit:0", "cycle/ops:100/changes:2/others:1/jit:0",
             "the same, changes that no operator's match depends on"},
           R{"cycle-scan/ops:10000/changes:2/others:1/jit:0", "cycle-scan/ops:100/changes:2/others:1/jit:0",
             "the same without the beta index (scans)"},
           R{"cycle-scan/ops:10000/changes:2/others:1/jit:0", "cycle/ops:10000/changes:2/others:1/jit:0",
             "the beta index's speed-up there, 10,000 operators"},
           R{"cycle-scan/ops:100/changes:2/others:0/jit:0", "cycle/ops:100/changes:2/others:0/jit:0",
             "the beta index's speed-up, 100 operators, 1% change"},
           R{"cycle-scan/ops:1000/changes:2/others:0/jit:0", "cycle/ops:1000/changes:2/others:0/jit:0",
             "the beta index's speed-up, 1,000 operators, 1% change"},
           R{"cycle-scan/ops:10000/changes:2/others:0/jit:0", "cycle/ops:10000/changes:2/others:0/jit:0",
             "the beta index's speed-up, 10,000 operators, 1% change"},
           R{"cycle/thesis/rete-scan/people:50/jit:0", "cycle/thesis/rete/people:50/jit:0",
             "the beta index's speed-up, thesis norms, 50 people"},
           R{"cycle/thesis/rete-tests/people:3/jit:0", "cycle/thesis/rete/people:3/jit:0",
             "the flip tables' speed-up, thesis norms"},
           R{"cycle/thesis/rete-by-attr/people:3/jit:0", "cycle/thesis/rete/people:3/jit:0",
             "InputRefs' speed-up over updates by id and AttrRef, thesis norms"},
           R{"cycle-tests/ops:100/changes:2/others:0/jit:0", "cycle/ops:100/changes:2/others:0/jit:0",
             "the flip tables' speed-up, 100 operators, 1% change"},
           R{"cycle-tests/ops:100/changes:17/others:0/jit:0", "cycle/ops:100/changes:17/others:0/jit:0",
             "the flip tables' speed-up, 100 operators, 10% change"},
           R{"cycle-tests/ops:100/changes:2/others:1/jit:0", "cycle/ops:100/changes:2/others:1/jit:0",
             "the flip tables' speed-up, 100 operators, changes no match depends on"},
           R{"cycle-tests/ops:10000/changes:2/others:0/jit:0", "cycle/ops:10000/changes:2/others:0/jit:0",
             "the flip tables' speed-up, 10,000 operators, 1% change"},
           R{"cycle-tests/ops:10000/changes:17/others:0/jit:0", "cycle/ops:10000/changes:17/others:0/jit:0",
             "the flip tables' speed-up, 10,000 operators, 10% change"},
           R{"cycle-tests/ops:10000/changes:2/others:1/jit:0", "cycle/ops:10000/changes:2/others:1/jit:0",
             "the flip tables' speed-up, 10,000 operators, changes no match depends on"},
           R{"cycle-tests/ops:10000/changes:2/others:1/jit:0", "cycle-tests/ops:100/changes:2/others:1/jit:0",
             "10,000 vs 100 operators, changes no match depends on, without the flip tables"},
           R{"cycle/ops:1000/changes:17/others:0/jit:0", "cycle/ops:1000/changes:2/others:0/jit:0",
             "1,000 operators: 10% vs 1% of inputs change"},
           R{"cycle/ops:1000/changes:2/others:0/jit:0", "cycle/ops:1000/changes:2/others:0/jit:1",
             "the JIT's speed-up, 1,000 operators, 1% change"},
           R{"cycle/ops:10000/changes:2/others:0/jit:0", "cycle/ops:10000/changes:2/others:0/jit:1",
             "the JIT's speed-up, 10,000 operators, 1% change"},
           R{"cycle/ops:1000/changes:17/others:0/jit:0", "cycle/ops:1000/changes:17/others:0/jit:1",
             "the JIT's speed-up, 1,000 operators, 10% change"},
           R{"cycle/ops:10000/changes:17/others:0/jit:0",
             "cycle/ops:10000/changes:17/others:0/jit:1",
             "the JIT's speed-up, 10,000 operators, 10% change"}},
          "Soar 9.6 is not run by this benchmark (norm_soar_bench runs it beside norm): no figure of it is quoted"));
}
