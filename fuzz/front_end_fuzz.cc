// libFuzzer target over the whole front end: bytes -> lexer -> parser ->
// AST -> checker -> preference analysis (with a small step budget) ->
// rendered diagnostics, the matrix and the program dump. Any crash,
// sanitizer report, leak or hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compiler/analysis/findings.h"
#include "compiler/analysis/matrix.h"
#include "compiler/diag/render.h"
#include "compiler/sema/compile.h"
#include "compiler/sema/dump.h"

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
  return sink == static_cast<std::size_t>(-1) ? 1 : 0;
}
