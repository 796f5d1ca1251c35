// The one function that orders the front end's passes.
#include "compiler/sema/context.h"
#include "compiler/sema/loader.h"

namespace norm {
namespace {

std::optional<Program> run(const std::string& path, const std::string* text, SourceManager& sm,
                           DiagnosticBag& diags, const CompileOptions& opts) {
  sema::Context cx(sm, diags);
  sema::load_modules(cx, path, text, opts);
  if (diags.has_errors() || cx.modules.empty()) {
    diags.sort();  // by position, as after the checks
    return std::nullopt;
  }
  const sema::Module& root = cx.modules.back();
  cx.program.module = root.ast.module ? root.ast.module->text : "";
  cx.program.doc = root.ast.doc;
  cx.program.files.push_back(root.path);
  for (std::size_t i = 0; i + 1 < cx.modules.size(); ++i) cx.program.files.push_back(cx.modules[i].path);

  sema::declare_names(cx);
  sema::build_schema(cx);
  sema::check_productions(cx);
  sema::check_preferences(cx);
  sema::check_tests(cx);
  sema::apply_pragmas(cx);
  if (!diags.has_errors()) sema::lint(cx);
  diags.sort();
  if (diags.has_errors()) return std::nullopt;
  return std::move(cx.program);
}

}  // namespace

std::optional<Program> compile_file(const std::string& path, SourceManager& sm,
                                    DiagnosticBag& diags, const CompileOptions& opts) {
  return run(path, nullptr, sm, diags, opts);
}

std::optional<Program> compile_source(const std::string& name, std::string text, SourceManager& sm,
                                      DiagnosticBag& diags, const CompileOptions& opts) {
  return run(name, &text, sm, diags, opts);
}

}  // namespace norm
