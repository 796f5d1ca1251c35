// The analysis's pairwise mode (for large bases) on the thesis's norms:
// the same X cells as the full enumeration, only regions the full one has,
// and the known ties found (queueing and arrived with the topology operators).
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "compiler/analysis/analysis.h"
#include "compiler/sema/compile.h"

using namespace norm;

namespace {
Program thesis() {
  SourceManager sm;
  DiagnosticBag bag;
  auto p = compile_file(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", sm, bag);
  REQUIRE(p.has_value());
  return *p;
}

bool tie_between(const Program& p, const Analysis& a, const char* x, const char* y) {
  for (const Region& r : a.regions) {
    if (r.outcome.kind != Outcome::Kind::Tie) continue;
    bool hx = false, hy = false;
    for (Index o : r.outcome.involved)
      hx = hx || p.productions[o].name == x, hy = hy || p.productions[o].name == y;
    if (hx && hy) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("pairwise analysis of the thesis's norms: exact X cells, real regions, the known ties") {
  Program p = thesis();
  Analysis full = analyze(p);
  AnalysisOptions o;
  o.pairwise_above = 0;
  Analysis pw = analyze(p, o);
  REQUIRE(full.exact);
  CHECK_FALSE(pw.exact);  // it says it claims nothing absent
  CHECK(pw.co == full.co);
  std::set<std::pair<std::vector<Index>, std::vector<bool>>> all;
  for (const Region& r : full.regions) all.insert({r.candidates, r.active});
  for (const Region& r : pw.regions) CHECK(all.count({r.candidates, r.active}) == 1);
  CHECK(pw.regions.size() <= full.regions.size());
  CHECK(tie_between(p, pw, "queueing", "corridor-follow"));
  CHECK(tie_between(p, pw, "arrived", "follow"));
  // and a working memory where nothing is proposed (4 m exactly, among others)
  CHECK(std::any_of(pw.regions.begin(), pw.regions.end(),
                    [](const Region& r) { return r.candidates.empty(); }));
}
