// norm_scale_cycles OPS CHANGES N [others]: N cycles of a generated base of
// OPS operators with CHANGES of the 168 input values changing per cycle
// (bench/scale_cycle.h: the cycles cycle/ops:OPS/changes:CHANGES time in
// norm_runtime_bench), with no clock read, for instruction and cache-miss
// counts of the cycles alone:
//
//   valgrind --tool=callgrind --cache-sim=yes --toggle-collect='norm::rt::Agent::step()'
//     --toggle-collect='norm::rt::Agent::set(*' build/bench/norm_scale_cycles 10000 2 20000
//
// (set-up and compile are not collected). Prints the token changes and how
// many cycles selected an operator, so that two builds can be seen to do
// the same work (a hash of every cycle's outcome and selection).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "bench/generate.h"
#include "bench/scale_cycle.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "runtime/network.h"

int main(int argc, char** argv) {
  using namespace norm;
  char *e1 = nullptr, *e2 = nullptr, *e3 = nullptr;
  long ops = argc > 1 ? std::strtol(argv[1], &e1, 10) : 0;
  long changes = argc > 2 ? std::strtol(argv[2], &e2, 10) : 0;
  long n = argc > 3 ? std::strtol(argv[3], &e3, 10) : 0;
  bool others = argc > 4 && std::string_view(argv[4]) == "others";
  if (argc < 4 || argc > 5 || *e1 || *e2 || *e3 || ops < 1 || ops > 100000 || changes < 0 || changes > 168 ||
      n <= 0 || (argc > 4 && !others)) {
    std::fprintf(stderr,
                 "usage: norm_scale_cycles OPS CHANGES CYCLES [others]  (OPS 1-100000, CHANGES 0-168;\n"
                 "       others: only people other than the followed one change)\n");
    return 2;
  }
  bench::BaseShape shape;
  shape.operators = static_cast<int>(ops);
  SourceManager sm;
  DiagnosticBag diags;
  std::optional<Program> p = compile_source("base.norm", bench::generate_base(shape), sm, diags);
  if (!p || diags.has_errors()) {
    std::fprintf(stderr, "the generated base does not compile\n");
    return 1;
  }
  rt::AgentOptions ao;
  ao.timing = false;
  rt::Agent agent(std::make_shared<const rt::Network>(lower(*p, &sm)), ao);
  bench::ScaleInputs inputs(agent);
  agent.step();
  const std::uint64_t before = agent.token_activity();
  long selected = 0;
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over (outcome, selected) of each cycle
  for (long i = 0; i < n; ++i) {
    for (long k = 0; k < changes; ++k) inputs.change(others);
    const rt::Decision& d = agent.step();
    selected += d.selected != rt::kNoId;
    for (std::uint64_t x : {static_cast<std::uint64_t>(d.outcome), static_cast<std::uint64_t>(d.selected)})
      hash = (hash ^ x) * 1099511628211ull;
  }
  std::printf("token changes %llu, cycles selecting an operator %ld of %ld, decisions hash %016llx\n",
              static_cast<unsigned long long>(agent.token_activity() - before), selected, n,
              static_cast<unsigned long long>(hash));
  return 0;
}
