// The decision procedure on hand-derived cases: each expectation was worked
// out from Soar 9.6's run_preference_semantics (decide.cpp), step by step,
// and both implementations must give it: the runtime's Decider (through an
// Agent, as it runs) and the analysis's decide() (through analyze(), on the
// region where every operator is proposed). docs/runtime.md §3 cites these.
#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/analysis/analysis.h"
#include "compiler/rete/lower.h"
#include "norm/agent.h"
#include "runtime/network.h"
#include "tests/unit/test_util.h"

using namespace norm;

namespace {

// Operators o1..o5 are all proposed when ^env.go is true.
const char* kSchema = R"(
input env { ^go bool }
output { ^max-speed speed = 1 m/s }
operator a (state ^env.go true) --> (^max-speed 0.1 m/s)
operator b (state ^env.go true) --> (^max-speed 0.2 m/s)
operator c (state ^env.go true) --> (^max-speed 0.3 m/s)
)";

struct Case {
  const char* prefs;
  const char* kind;  // outcome kind text
  std::vector<std::string> set;  // the winner(s), or the impasse's operators
};

const std::vector<Case> kCases = {
    // better/worse: dominated candidates drop; a conflict only when none is undominated
    {"prefer a > b\nprefer b > a\n", "selected", {"c"}},  // Soar 9.6.3 selects c
    {"prefer a > b\nprefer b > a\nprefer a > c\n", "conflict", {"a", "b", "c"}},
    {"prefer a > b\nprefer b > c\nprefer c > a\n", "conflict", {"a", "b", "c"}},
    {"prefer a > b\nprefer b > c\n", "selected", {"a"}},  // c is dominated too: no transitivity needed
    {"prefer a > b\nprefer c < b\n", "selected", {"a"}},
    {"prefer a > b\n", "tie", {"a", "c"}},
    // better/worse before best and worst, before indifference
    {"prefer a > b\nprefer b best\n", "tie", {"a", "c"}},  // b is gone before best is looked at
    {"prefer a > b\nprefer c best\n", "selected", {"c"}},
    {"prefer a = b\nprefer a > b\nprefer a > c\n", "selected", {"a"}},
    // best keeps the best ones, worst drops the worst unless all are
    {"prefer a best\nprefer b best\n", "tie", {"a", "b"}},
    {"prefer a worst\nprefer b worst\n", "selected", {"c"}},
    {"prefer a worst\nprefer b worst\nprefer c worst\n", "tie", {"a", "b", "c"}},
    {"prefer a best\nprefer a worst\nprefer b worst\n", "selected", {"a"}},
    // require, prohibit, reject
    {"prefer a require\nprefer b > a\n", "selected", {"a"}},
    {"prefer a require\nprefer b require\n", "constraint-failure", {"a", "b"}},
    {"prefer a require\nprefer a prohibit\n", "constraint-failure", {"a"}},
    {"prefer a prohibit\nprefer b reject\nprefer c reject\n", "none", {}},
    {"prefer a reject\nprefer b reject\nprefer c < a\n", "selected", {"c"}},  // one left: no better/worse step
    // indifference: numeric (unary) passes, otherwise binary = with every other one
    {"prefer a = 0.3\nprefer b = 0.5\nprefer c = 0.1\n", "indifferent", {"a", "b", "c"}},
    {"prefer a = 0.3\nprefer b = 0.5\n", "tie", {"a", "b", "c"}},
    {"prefer a = 0.3\nprefer b = 0.5\nprefer c = a\nprefer c = b\n", "indifferent", {"a", "b", "c"}},
    {"prefer a = 0.3\nprefer b = 0.5\nprefer c = a\n", "tie", {"a", "b", "c"}},
    {"prefer a = b\nprefer b = c\n", "tie", {"a", "b", "c"}},
    {"prefer a = b\nprefer b = c\nprefer a = c\n", "indifferent", {"a", "b", "c"}},
    {"prefer a = b\nprefer c worst\n", "indifferent", {"a", "b"}},
};

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// One case through both implementations.
void check(const char* schema, const Case& c) {
  CAPTURE(c.prefs);
  test::Result r = test::compile(std::string(schema) + c.prefs);
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  const Program& p = *r.program;

  // The runtime, as it runs.
  rt::Agent ag(std::make_shared<const rt::Network>(lower(p, nullptr)));
  rt::Frame f;
  f.objects.push_back({"env", {{"go", rt::Val::boolean(true)}}, {}});
  rt::Status s = ag.set_frame(f);
  REQUIRE_MESSAGE(s.ok(), s.error);
  const rt::Decision& d = ag.step();
  std::vector<std::string> got;
  bool winners = d.outcome == rt::OutcomeKind::Selected || d.outcome == rt::OutcomeKind::Indifferent;
  if (d.outcome == rt::OutcomeKind::Selected) got.emplace_back(ag.operator_name(d.selected));
  else if (!winners)
    for (std::uint32_t o : d.involved) got.emplace_back(ag.operator_name(o));
  CHECK(std::string(rt::outcome_text(d.outcome)) == c.kind);
  if (d.outcome != rt::OutcomeKind::Indifferent) CHECK(sorted(got) == c.set);

  // The analysis: the region where all three are proposed.
  Analysis an = analyze(p);
  const Region* all = nullptr;
  for (const Region& reg : an.regions)
    if (reg.candidates.size() == 3) all = &reg;
  REQUIRE(all != nullptr);
  CHECK(std::string(outcome_kind_text(all->outcome.kind)) == c.kind);
  std::vector<std::string> predicted;
  for (Index o : winners ? all->outcome.winners : all->outcome.involved)
    predicted.push_back(p.productions[o].name);
  CHECK(sorted(predicted) == c.set);
}

}  // namespace

TEST_CASE("the decision procedure is Soar 9.6's, in the runtime and in the analysis") {
  for (const Case& c : kCases) check(kSchema, c);
}

// Tiers: a lower tier is better than a higher one, unless the two have an
// explicit preference between them (of either kind, active or not). The
// runtime counts the candidates below each one's tier against its explicit
// partners among them; these cases make the count decide.
TEST_CASE("tiers dominate unless an explicit preference pairs the two") {
  const char* schema = R"(
input env { ^go bool }
output { ^max-speed speed = 1 m/s }
tiers t1 > t2 > t3
operator a in t1 (state ^env.go true) --> (^max-speed 0.1 m/s)
operator b in t2 (state ^env.go true) --> (^max-speed 0.2 m/s)
operator c in t3 (state ^env.go true) --> (^max-speed 0.3 m/s)
)";
  const std::vector<Case> cases = {
      {"", "selected", {"a"}},
      // b is exempt from a; c is below both: a = b stay, indifferent
      {"prefer b = a\n", "indifferent", {"a", "b"}},
      // c beats a explicitly and is exempt from it, but b's tier beats c, a's beats b
      {"prefer c > a\n", "conflict", {"a", "b", "c"}},
      // c exempt from both: a falls to c, b to a's tier
      {"prefer c > a\nprefer c = b\n", "selected", {"c"}},
      // c exempt from a only: b's tier still beats it
      {"prefer c = a\n", "selected", {"a"}},
  };
  for (const Case& c : cases) check(schema, c);
}
