// The proposal screen on hand-made working memories: what it refuses by its
// index, what it leaves to the matcher, and that its answer is the
// matcher's (tests/unit/analysis_property_test.cc checks that on every
// memory of the brute-force grid of random programs).
#include "compiler/analysis/screen.h"

#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/analysis/match.h"
#include "tests/unit/test_util.h"

using namespace norm;

namespace {

const char* kNorms = R"(
operator near (state ^environment.topology corridor ^agent <a>)
  (<a> ^target true ^distance < 2 m) --> slowed
operator far (state ^environment.topology open ^agent <a>)
  (<a> ^target true ^distance >= 2 m) --> (^max-speed 1.0 m/s)
operator greet (state ^agent <a>) (<a> ^interaction arrived) --> slowed
)";

struct Agent {
  std::optional<double> distance;  // m; nullopt: absent
  bool target = false;
  bool arrived = false;
};

Index type_named(const Program& p, const std::string& name) {
  for (Index t = 0; t < p.types.size(); ++t)
    if (p.types[t].name == name) return t;
  FAIL("no type " << name);
  return kNone;
}

WorkingMemory memory(const Program& p, const char* topology, const std::vector<Agent>& agents) {
  WorkingMemory wm = WorkingMemory::empty(p);
  auto value_of = [&](Index type, const std::string& attr) -> std::pair<Index, Value> {
    const ObjectType& t = p.types[type];
    Index a = t.find(attr);
    REQUIRE(a != kNone);
    Value v;
    v.kind = t.attrs[a].type.kind;
    v.dim = t.attrs[a].type.dim;
    v.enum_id = v.kind == TypeKind::Enum ? t.attrs[a].type.id : kNone;
    return {a, v};
  };
  WmObject env;
  env.type = type_named(p, "environment");
  env.attrs.resize(p.types[env.type].attrs.size());
  auto [top, tv] = value_of(env.type, "topology");
  const EnumType& topologies = p.enums[tv.enum_id];
  tv.integer = std::find(topologies.values.begin(), topologies.values.end(), topology) -
               topologies.values.begin();
  env.attrs[top] = tv;
  wm.objects.push_back(env);
  for (const Agent& g : agents) {
    WmObject o;
    o.type = type_named(p, "agent");
    o.attrs.resize(p.types[o.type].attrs.size());
    auto [d, dv] = value_of(o.type, "distance");
    if (g.distance) {
      dv.real = *g.distance;
      o.attrs[d] = dv;
    }
    auto [t, bv] = value_of(o.type, "target");
    bv.integer = g.target;
    o.attrs[t] = bv;
    auto [i, iv] = value_of(o.type, "interaction");
    iv.integer = g.arrived ? 1 : 0;  // following, arrived
    o.attrs[i] = iv;
    wm.objects.push_back(o);
  }
  return wm;
}

std::vector<std::string> names(const Program& p, const std::vector<Index>& ops) {
  std::vector<std::string> out;
  for (Index o : ops) out.push_back(p.productions[o].name);
  return out;
}

}  // namespace

TEST_CASE("the proposal screen refuses by index what cannot match and asks the matcher the rest") {
  test::Result r = test::compile(std::string(test::kSchema) + kNorms);
  REQUIRE_MESSAGE(r.program, r.text);
  const Program& p = *r.program;
  ProposalScreen screen(p);
  using V = std::vector<std::string>;

  SUBCASE("one agent near in a corridor: `far` (topology) and `greet` (interaction) refused") {
    WorkingMemory wm = memory(p, "corridor", {{1.0, true, false}});
    CHECK(names(p, screen.proposed(wm)) == V{"near"});
    CHECK(screen.proposed(wm) == proposed(p, wm));
    CHECK(screen.refused() == 4);  // two a call
    CHECK(screen.matched() == 2);
  }
  SUBCASE("2 m exactly is `far`'s side: the constant is its own class of values") {
    WorkingMemory wm = memory(p, "open", {{2.0, true, false}});
    CHECK(names(p, screen.proposed(wm)) == V{"far"});
    CHECK(screen.proposed(wm) == proposed(p, wm));
  }
  SUBCASE("two agents, one the target and near, the other far: the index lets `far` by, the matcher refuses it") {
    // The index asks of each attribute alone whether some agent passes; only
    // the matcher binds one agent to both tests.
    WorkingMemory wm = memory(p, "open", {{1.0, true, false}, {3.0, false, true}});
    CHECK(names(p, screen.proposed(wm)) == V{"greet"});
    CHECK(screen.proposed(wm) == proposed(p, wm));
    CHECK(screen.refused() == 2);  // `near` (topology), twice
    CHECK(screen.matched() == 4);  // `far` and `greet`, twice
  }
  SUBCASE("an absent distance: neither `near` nor `far`, without the matcher") {
    WorkingMemory wm = memory(p, "open", {{std::nullopt, true, true}});
    CHECK(names(p, screen.proposed(wm)) == V{"greet"});
    CHECK(screen.proposed(wm) == proposed(p, wm));
    CHECK(screen.refused() == 4);
  }
  SUBCASE("no agent at all: nothing proposed, nothing matched") {
    WorkingMemory wm = memory(p, "corridor", {});
    CHECK(screen.proposed(wm).empty());
    CHECK(proposed(p, wm).empty());
    CHECK(screen.matched() == 0);
  }
}

TEST_CASE("the proposal screen's value classes hold at large constants") {
  // A point of a gap must lie inside it: `c - 1` is `c` itself at 1e16, and
  // the sum of two constants near the largest double overflows.
  test::Result r = test::compile(std::string(test::kSchema) + R"(
operator below (state ^agent <a>) (<a> ^distance < 1e16 m) --> slowed
operator above (state ^agent <a>) (<a> ^distance > 1e16 m) --> slowed
operator between (state ^agent <a>) (<a> ^distance { > 1e308 m < 1.5e308 m }) --> slowed
)");
  REQUIRE_MESSAGE(r.program, r.text);
  const Program& p = *r.program;
  ProposalScreen screen(p);
  for (double d : {5.0, 1e16, 2e16, 1.2e308, 1.6e308}) {
    WorkingMemory wm = memory(p, "open", {{d, true, false}});
    CAPTURE(d);
    CHECK(screen.proposed(wm) == proposed(p, wm));
  }
  CHECK(names(p, screen.proposed(memory(p, "open", {{5.0, true, false}}))) ==
        std::vector<std::string>{"below"});
  CHECK(names(p, screen.proposed(memory(p, "open", {{1.2e308, true, false}}))) ==
        std::vector<std::string>{"above", "between"});
}
