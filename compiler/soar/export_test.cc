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
#include "tests/unit/rng.h"

namespace fs = std::filesystem;
using norm::test::Rng;

namespace {

std::string text_of(const norm::DiagnosticBag& bag, const norm::SourceManager& sm) {
  std::string s;
  for (const norm::Diagnostic& d : bag.all()) s += norm::render_text(d, sm);
  return s;
}

// The numbers the program's conditions compare with: frames sit on them,
// beside them and between them.
void constants(const std::vector<norm::Condition>& cs, std::vector<double>& out) {
  for (const norm::Condition& c : cs) {
    constants(c.conjunction, out);
    for (const norm::AttrCondition& ac : c.pattern.attrs)
      for (const norm::ValueTest& t : ac.tests) {
        if (!t.is_var && t.value.kind == norm::TypeKind::Real) out.push_back(t.value.real);
        if (t.is_var) out.push_back(t.offset);
      }
  }
}

norm::rt::Val random_real(Rng& rng, const std::vector<double>& pool) {
  if (pool.empty() || rng.chance(20)) return norm::rt::Val::real_(static_cast<double>(rng.below(1000)) / 100.0);
  double c = rng.pick(pool);
  static const double jitter[] = {0, 0, -0.25, 0.25, -1, 1};
  return norm::rt::Val::real_(std::max(0.0, c + jitter[rng.below(6)]));
}

// A random frame over the program's inputs.
norm::rt::Frame random_frame(const norm::Program& p, Rng& rng, const std::vector<double>& pool, double time) {
  norm::rt::Frame f;
  f.time = time;
  for (const norm::Attribute& link : p.types[norm::kStateType].attrs) {
    if (link.origin != norm::AttrOrigin::Input || link.type.kind != norm::TypeKind::Object) continue;
    const norm::ObjectType& t = p.types[link.type.id];
    std::size_t n = link.multiple ? (rng.chance(10) ? 0 : 1 + rng.below(3)) : (rng.chance(97) ? 1 : 0);
    std::size_t holder = rng.chance(85) && n > 0 ? rng.below(n) : n;  // who holds a unique bool (n: nobody)
    for (std::size_t i = 0; i < n; ++i) {
      norm::rt::Frame::Object o;
      o.input = link.name;
      for (const norm::Attribute& a : t.attrs) {
        if (a.optional && rng.chance(15)) continue;
        switch (a.type.kind) {
          case norm::TypeKind::Bool:
            o.attrs.push_back({a.name, norm::rt::Val::boolean(a.unique ? i == holder : rng.chance(50))});
            break;
          case norm::TypeKind::Int:
            o.attrs.push_back({a.name, norm::rt::Val::int_(a.unique ? static_cast<std::int64_t>(i + 1)
                                                                    : static_cast<std::int64_t>(rng.below(4)))});
            break;
          case norm::TypeKind::Real: o.attrs.push_back({a.name, random_real(rng, pool)}); break;
          case norm::TypeKind::Enum: {
            const auto& values = p.enums[a.type.id].values;
            o.symbols.push_back({a.name, a.unique ? values[i % values.size()] : rng.pick(values)});
            break;
          }
          case norm::TypeKind::String: o.symbols.push_back({a.name, rng.chance(50) ? "x" : "y"}); break;
          case norm::TypeKind::Object: break;
        }
      }
      f.objects.push_back(std::move(o));
    }
  }
  return f;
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
