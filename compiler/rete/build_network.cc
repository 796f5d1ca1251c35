#include "compiler/rete/build_network.h"

#include <memory>

#include "compiler/diag/render.h"
#include "compiler/rete/norm_tests.h"
#include "norm/compile.h"
#include "runtime/network.h"

namespace norm {

BuiltNetwork build_network(const std::string& path, SourceManager& sm, DiagnosticBag& diags, std::string& error,
                           const CompileOptions& opts, const LowerOptions& lopts) {
  BuiltNetwork b;
  if (path.size() > 6 && path.compare(path.size() - 6, 6, ".normc") == 0) {
    b.network = rt::load_normc(path, error);
    return b;
  }
  b.program = compile_file(path, sm, diags, opts);
  if (!b.program || diags.has_errors()) {
    b.program.reset();
    error = path + ": the program has errors";
    return b;
  }
  b.network = std::make_shared<const rt::Network>(lower(*b.program, &sm, lopts));
  return b;
}

namespace rt {

namespace {

std::string errors_of(const DiagnosticBag& diags, const SourceManager& sm, const std::string& fallback) {
  std::string error;
  for (const Diagnostic& d : diags.all())
    if (d.severity == Severity::Error) error += render_text(d, sm, false);
  return error.empty() ? fallback : error;
}

}  // namespace

NetworkPtr compile_norm(const std::string& path, std::string& error) {
  SourceManager sm;
  DiagnosticBag diags;
  std::string e;
  BuiltNetwork b = build_network(path, sm, diags, e);
  if (!b.network) error = errors_of(diags, sm, e);
  return b.network;
}

bool test_norm(const std::string& path, std::vector<NormTest>& results, std::string& error) {
  results.clear();
  SourceManager sm;
  DiagnosticBag diags;
  std::string e;
  BuiltNetwork b = build_network(path, sm, diags, e);
  if (!b.program) {
    error = b.network ? path + ": a compiled network has no tests (give the .norm file)" : errors_of(diags, sm, e);
    return false;
  }
  for (NormTestResult& r : run_norm_tests(*b.program, b.network, sm))
    results.push_back(NormTest{std::move(r.name), r.passed, std::move(r.failure)});
  return true;
}

NetworkPtr compile_norm_source(const std::string& name, const std::string& text, std::string& error) {
  SourceManager sm;
  DiagnosticBag diags;
  std::optional<Program> p = compile_source(name, text, sm, diags);
  if (!p || diags.has_errors()) {
    error = errors_of(diags, sm, name + ": the program has errors");
    return nullptr;
  }
  return std::make_shared<const Network>(lower(*p, &sm));
}

}  // namespace rt
}  // namespace norm
