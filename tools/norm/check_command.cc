#include "tools/norm/check_command.h"

#include "compiler/diag/input_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "compiler/analysis/findings.h"
#include "compiler/analysis/matrix.h"
#include "compiler/diag/render.h"
#include "tools/norm/norm_source.h"
#include "tools/norm/sarif.h"
#include "tools/norm/soar_command.h"
#include "compiler/sema/compile.h"
#include "compiler/sema/dump.h"

namespace norm::cli {

int run_check(const CheckArgs& args) {
  bool color = isatty(fileno(stderr)) && std::getenv("NO_COLOR") == nullptr;
  int status = 0;
  Sarif sarif;
  for (const std::string& file : args.files) {
    SourceManager sm;
    DiagnosticBag diags(args.diag);
    CompileOptions opts;
    opts.stdlib_dir = args.stdlib_dir;
    std::optional<Program> program;
    if (is_soar_file(file)) {
      program = compile_soar({file}, args.soar_schema, sm, diags, opts);
    } else if (std::string e = not_norm_source(file); !e.empty()) {
      fmt::print(stderr, "{}", e);
      status = 1;
      continue;
    } else {
      program = compile_arg(file, sm, diags, opts);
    }
    if (program && args.analysis) {
      auto t0 = std::chrono::steady_clock::now();
      AnalysisOptions aopts;
      if (args.analysis_budget > 0) aopts.max_work = args.analysis_budget;
      if (args.analysis_mode == "full")
        aopts.pairwise_above = static_cast<std::size_t>(-1);
      else if (args.analysis_mode == "pairwise")
        aopts.pairwise_above = 0;
      Analysis a = analyze(*program, aopts);
      auto t1 = std::chrono::steady_clock::now();
      if (args.stats)
        fmt::print(stderr,
                   "{}: analysis: {} operators, {} regions, {} searches, {} steps (and {} of the chatter "
                   "lint), {:.2f} ms, {}\n",
                   file, a.operators.size(), a.regions.size(), a.searches, a.steps, a.chatter_steps,
                   std::chrono::duration<double, std::milli>(t1 - t0).count(),
                   a.pairwise ? "pairwise" : "full");
      report_findings(*program, a, diags);
      diags.sort();
    }
    if (args.format == "sarif") sarif.add(diags, sm);
    for (const Diagnostic& d : diags.all()) {
      if (args.format == "json") fmt::print(stdout, "{}\n", render_json(d, sm));
      else if (args.format == "text") fmt::print(stderr, "{}", render_text(d, sm, color));
    }
    if (args.format == "text") {
      std::string summary = render_summary(diags);
      if (!summary.empty()) fmt::print(stderr, "{}: {}\n", is_stdin(file) ? "<stdin>" : file, summary);
    }
    if (!program || diags.has_errors()) {
      status = 1;
      continue;
    }
    if (args.dump == "ast") fmt::print(stdout, "{}", dump_program(*program));
  }
  if (args.format == "sarif") fmt::print(stdout, "{}", sarif.str());
  return status;
}

int run_matrix(const MatrixArgs& args) {
  SourceManager sm;
  DiagnosticBag diags;
  CompileOptions opts;
  opts.stdlib_dir = args.stdlib_dir;
  if (std::string e = not_norm_source(args.file); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  std::optional<Program> program = compile_arg(args.file, sm, diags, opts);
  bool color = isatty(fileno(stderr)) && std::getenv("NO_COLOR") == nullptr;
  for (const Diagnostic& d : diags.all()) fmt::print(stderr, "{}", render_text(d, sm, color));
  if (!program) return 1;
  Analysis a = analyze(*program);
  for (const std::string& u : a.unknowns) fmt::print(stderr, "norm: warning: the matrix is not exact: {}\n", u);
  Matrix m = build_matrix(*program, a);
  std::string title = program->module.empty() ? args.file : program->module;
  if (!args.compare.empty()) {
    std::string text;
    if (std::string why = read_input_file(args.compare, std::size_t{16} << 20, text); !why.empty())
      return fmt::print(stderr, "norm: error: cannot read `{}`: {}\n", args.compare, why), 1;
    std::string error;
    std::size_t differ = 0;
    std::string md = matrix_compare_markdown(m, text, error, differ);
    if (!error.empty()) {
      fmt::print(stderr, "{}: error: {}\n", args.compare, error);
      return 2;
    }
    fmt::print("{}", md);
    return differ ? 1 : 0;  // as diff does: 1 when they differ
  }
  if (args.format == "markdown") fmt::print("{}", matrix_markdown(m));
  else if (args.format == "csv") fmt::print("{}", matrix_csv(m));
  else if (args.format == "json") fmt::print("{}", matrix_json(m));
  else if (args.format == "html") fmt::print("{}", matrix_html(m, "Decision matrix: " + title));
  else fmt::print("{}", matrix_text(m));
  return 0;
}

}  // namespace norm::cli
