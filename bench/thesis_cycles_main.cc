// norm_thesis_cycles N [PEOPLE [by-attr]]: N thesis cycles (bench/thesis_cycle.h: six
// input updates and step(), the cycle cycle/thesis/rete times), with no
// clock read in between, for instruction counts:
//
//   valgrind --tool=callgrind --callgrind-out-file=/dev/null build/bench/norm_thesis_cycles 20000
//
// minus the same for 10,000 cycles gives the instructions of 10,000 cycles
// (set-up cancels out). Prints how many cycles selected each operator, so
// that two builds can be seen to make the same decisions.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bench/thesis_cycle.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "runtime/network.h"

int main(int argc, char** argv) {
  using namespace norm;
  char* end = nullptr;
  long n = argc > 1 ? std::strtol(argv[1], &end, 10) : 0;
  long people = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 3;
  bool by_attr = argc > 3 && std::string_view(argv[3]) == "by-attr";
  if (argc < 2 || argc > 4 || *end || n <= 0 || people < 1 || people > 1000 || (argc > 3 && !by_attr)) {
    std::fprintf(stderr,
                 "usage: norm_thesis_cycles CYCLES [PEOPLE [by-attr]]  (PEOPLE 1-1000, 3 by default;\n"
                 "       by-attr: updates by object id and AttrRef instead of InputRefs)\n");
    return 2;
  }
  std::string source = std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm";
  SourceManager sm;
  DiagnosticBag diags;
  std::optional<Program> p = compile_file(source, sm, diags);
  if (!p || diags.has_errors()) {
    std::fprintf(stderr, "%s does not compile\n", source.c_str());
    return 1;
  }
  rt::AgentOptions ao;
  ao.timing = false;
  rt::Agent agent(std::make_shared<const rt::Network>(lower(*p, &sm)), ao);
  std::string error;
  bench::ThesisInputs inputs(agent, static_cast<std::size_t>(people), error, by_attr);
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::vector<bench::ThesisFrame> fs = bench::thesis_frames(4096);
  std::vector<long> selected(agent.operator_count() + 1, 0);
  for (long i = 0; i < n; ++i) {
    inputs.set(fs[static_cast<std::size_t>(i) % fs.size()]);
    std::uint32_t op = agent.step().selected;
    ++selected[op == rt::kNoId ? agent.operator_count() : op];
  }
  for (std::uint32_t op = 0; op < agent.operator_count(); ++op)
    std::printf("%s %ld\n", std::string(agent.operator_name(op)).c_str(), selected[op]);
  std::printf("(none) %ld\n", selected[agent.operator_count()]);
  return 0;
}
