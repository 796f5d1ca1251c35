// The Soar export, checked by reading its text back: the reader parses
// every production, the importer translates every one, and the base that
// comes back decides as the source does on random perception frames, cycle
// by cycle (outcome, selected operator, impasse operators, outputs). The
// runtime runs both; neither judges itself.
#include "compiler/soar/export.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <set>

#include "compiler/diag/render.h"
#include "compiler/sema/compile.h"
#include "compiler/soar/import.h"
#include "compiler/soar/reader.h"
#include "norm/agent.h"
#include "norm/compile.h"
#include "tests/unit/random_frames.h"
#include "tests/unit/rng.h"

namespace fs = std::filesystem;
using norm::test::Rng;
using norm::test::constants;
using norm::test::random_frame;

namespace {

std::string text_of(const norm::DiagnosticBag& bag, const norm::SourceManager& sm) {
  std::string s;
  for (const norm::Diagnostic& d : bag.all()) s += norm::render_text(d, sm);
  return s;
}

std::string decision_text(const norm::rt::Agent& a, const norm::rt::Decision& d) {
  std::string s = norm::rt::outcome_text(d.outcome);
  if (d.selected != norm::rt::kNoId) s += fmt::format(" {}", a.operator_name(d.selected));
  std::vector<std::string> involved;
  for (std::uint32_t i : d.involved) involved.emplace_back(a.operator_name(i));
  std::sort(involved.begin(), involved.end());
  for (const std::string& i : involved) s += " " + i;
  for (std::uint32_t i = 0; i < a.output_count(); ++i)
    s += fmt::format(" ^{} {}", a.output_name(i), a.format_output(i));
  if (!d.error.empty()) s += " error";
  return s;
}

struct Exported {
  norm::soar::Export text;
  std::string imported;
  std::size_t read = 0, translated = 0;
  std::string problems;
};

// Exports `path`, writes schema.norm into `dir`, reads the productions back
// and imports them.
Exported round_trip(const std::string& path, const norm::Program& p, const fs::path& dir) {
  Exported out;
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  REQUIRE(norm::soar::export_soar(p, fs::path(path).stem().string(), path, out.text, diags));
  std::ofstream(dir / "schema.norm") << out.text.schema;
  norm::FileId id = sm.add("exported.soar", out.text.productions);
  std::vector<norm::soar::SoarFile> files = {{id, norm::soar::read_soar(id, sm.text(id), diags)}};
  norm::soar::ImportOptions opts;
  opts.schema = (dir / "schema.norm").string();
  opts.schema_import = "\"schema.norm\"";
  opts.name = "back";
  norm::soar::Imported imported;
  bool ok = norm::soar::import_soar(files, opts, sm, imported, diags);
  out.problems = text_of(diags, sm);
  REQUIRE_MESSAGE(ok, out.problems);
  out.imported = imported.text;
  out.read = imported.productions_read;
  out.translated = imported.productions_translated;
  return out;
}

void check_equivalent(const std::string& path) {
  INFO(path);
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  std::optional<norm::Program> p = norm::compile_file(path, sm, diags);
  REQUIRE_MESSAGE(p, text_of(diags, sm));
  fs::path dir = fs::temp_directory_path() / fmt::format("norm-soar-{}-{}", ::getpid(), fs::path(path).stem().string());
  fs::create_directories(dir);
  Exported e = round_trip(path, *p, dir);
  INFO(e.imported);
  CHECK_MESSAGE(e.problems.empty(), e.problems);  // every production read and translated
  CHECK(e.read == e.translated);
  std::ofstream(dir / "back.norm") << e.imported;
  std::string error;
  norm::rt::NetworkPtr a = norm::rt::compile_norm(path, error);
  REQUIRE_MESSAGE(a, error);
  norm::rt::NetworkPtr b = norm::rt::compile_norm((dir / "back.norm").string(), error);
  REQUIRE_MESSAGE(b, error);
  std::vector<double> pool;
  for (const norm::Production& pr : p->productions) constants(pr.conditions, pool);
  std::size_t cycles = 0, selected = 0, impasses = 0;
  std::set<std::string> outcomes;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    norm::rt::Agent x(a, {.seed = seed}), y(b, {.seed = seed});
    REQUIRE(x.operator_count() == y.operator_count());
    for (std::uint32_t i = 0; i < x.operator_count(); ++i) CHECK(x.operator_name(i) == y.operator_name(i));
    Rng rng(seed * 7919);
    double time = 0;
    for (int k = 0; k < 300; ++k) {
      time += 0.25 * static_cast<double>(1 + rng.below(8));
      norm::rt::Frame f = random_frame(*p, rng, pool, time);
      REQUIRE_MESSAGE(x.set_frame(f).ok(), x.set_frame(f).error);
      REQUIRE_MESSAGE(y.set_frame(f).ok(), y.set_frame(f).error);
      std::string dx = decision_text(x, x.step()), dy = decision_text(y, y.step());
      INFO("seed ", seed, " cycle ", k);
      REQUIRE(dx == dy);
      ++cycles;
      if (x.last().selected != norm::rt::kNoId) ++selected;
      if (x.last().impasse()) ++impasses;
      outcomes.insert(norm::rt::outcome_text(x.last().outcome));
    }
  }
  MESSAGE(path << ": " << cycles << " cycles equal, " << selected << " applied an operator, " << impasses
                << " impasses, outcomes " << outcomes.size());
  CHECK(selected > cycles / 10);  // the frames exercise the base, not only its impasses
  fs::remove_all(dir);
}

}  // namespace

TEST_CASE("soar export: the thesis, corrected and stable norms come back equal from the Soar text") {
  for (const char* f : {"norms/social-speed.norm", "norms/social-speed-complete.norm", "norms/social-speed-stable.norm"})
    check_equivalent(std::string(NORM_SOURCE_DIR) + "/" + f);
}

TEST_CASE("soar export: every language feature's golden case comes back equal from the Soar text") {
  std::vector<std::string> cases;
  for (const auto& e : fs::directory_iterator(std::string(NORM_SOURCE_DIR) + "/tests/golden")) {
    std::string name = e.path().filename().string();
    if (name.rfind("export-soar-", 0) == 0 && fs::exists(e.path() / "input.norm")) cases.push_back(name);
  }
  std::sort(cases.begin(), cases.end());
  CHECK(cases.size() >= 12);
  for (const std::string& c : cases) {
    if (c == "export-soar-tie-first" || c == "export-soar-reserved-name") continue;  // refused: golden errors
    check_equivalent(std::string(NORM_SOURCE_DIR) + "/tests/golden/" + c + "/input.norm");
  }
}

TEST_CASE("soar export: numbers are Soar floats that read back to the same double") {
  for (double v : {0.0, 1.0, 0.4, 4.0, 1e-7, 123456789.125, 0.1 + 0.2, -2.5}) {
    std::string s = norm::soar::soar_float(v);
    INFO(s);
    CHECK(s.find('.') != std::string::npos);
    CHECK(s.find('e') == std::string::npos);
    CHECK(std::stod(s) == v);
  }
}
