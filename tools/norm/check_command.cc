#include "tools/norm/check_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "compiler/diag/render.h"
#include "compiler/sema/compile.h"
#include "compiler/sema/dump.h"

namespace norm::cli {

int run_check(const CheckArgs& args) {
  bool color = isatty(fileno(stderr)) && std::getenv("NO_COLOR") == nullptr;
  int status = 0;
  for (const std::string& file : args.files) {
    SourceManager sm;
    DiagnosticBag diags(args.diag);
    CompileOptions opts;
    opts.stdlib_dir = args.stdlib_dir;
    std::optional<Program> program = compile_file(file, sm, diags, opts);
    for (const Diagnostic& d : diags.all()) {
      if (args.format == "json") fmt::print(stdout, "{}\n", render_json(d, sm));
      else fmt::print(stderr, "{}", render_text(d, sm, color));
    }
    if (args.format == "text") {
      std::string summary = render_summary(diags);
      if (!summary.empty()) fmt::print(stderr, "{}: {}\n", file, summary);
    }
    if (!program || diags.has_errors()) {
      status = 1;
      continue;
    }
    if (args.dump == "ast") fmt::print(stdout, "{}", dump_program(*program));
  }
  return status;
}

}  // namespace norm::cli
