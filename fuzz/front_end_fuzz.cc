// libFuzzer target over the whole front end: bytes -> lexer -> parser ->
// AST -> checker -> preference analysis (with a small step budget) ->
// rendered diagnostics, the matrix and the program dump; then the program is
// lowered to a network, written and read back as .normc, and run: its own
// `test` blocks, and a few cycles with no perception. Any crash, sanitizer
// report, leak or hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compiler/analysis/findings.h"
#include "compiler/analysis/matrix.h"
#include "compiler/diag/render.h"
#include "compiler/sema/compile.h"
#include "compiler/rete/lower.h"
#include "compiler/rete/norm_tests.h"
#include "compiler/sema/dump.h"
#include "runtime/dump.h"
#include "runtime/normc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  std::optional<norm::Program> program = norm::compile_source("fuzz.norm", std::move(text), sm, diags);
  std::size_t sink = 0;
  if (program) {
    norm::AnalysisOptions opts;
    opts.max_work = 50000;
    norm::Analysis a = norm::analyze(*program, opts);
    norm::report_findings(*program, a, diags);
    sink += norm::matrix_text(norm::build_matrix(*program, a)).size();
  }
  for (const norm::Diagnostic& d : diags.all()) {
    sink += norm::render_text(d, sm).size();
    sink += norm::render_json(d, sm).size();
  }
  if (program) sink += norm::dump_program(*program).size();
  if (program && !diags.has_errors()) {
    auto net = std::make_shared<norm::rt::Network>(norm::lower(*program, &sm));
    if (!net->validate().empty()) __builtin_trap();  // the compiler wrote a network the runtime refuses
    std::vector<std::uint8_t> bytes = norm::rt::write_normc(*net);
    norm::rt::Network back;
    std::string error;
    if (!norm::rt::read_normc(bytes, back, error)) __builtin_trap();
    sink += norm::rt::dump_text(*net).size();
    for (const norm::NormTestResult& r : norm::run_norm_tests(*program, net, sm)) sink += r.failure.size();
    norm::rt::Agent agent(net);
    for (int i = 0; i < 3; ++i) sink += agent.step().candidates.size();
    for (std::uint32_t op = 0; op < net->operators.size(); ++op)
      sink += agent.why(net->sym(net->productions[net->operators[op]].name)).size();
  }
  return sink == static_cast<std::size_t>(-1) ? 1 : 0;
}
