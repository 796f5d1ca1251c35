// Property test of the preference analysis: random small .norm programs,
// each analysed symbolically (analyze()) and by brute force over a grid of
// working memories (the concrete matcher, and a third implementation of
// Soar's decision procedure written in this file: the analysis's decide()
// is never its own judge). The two must find the same regions: the same
// (candidates, active preferences, outcome kind) keys, and each region's
// decision (kind and operators) must be the oracle's. Every region's
// witness must really be a witness. `norm check`'s findings and the matrix
// are checked against the brute force's contradicting pairs and each other.
// The brute-force regions are counted by outcome kind, and each kind has a
// floor: a generator that stops producing one fails the test.
//
// NORM_PROPERTY_PROGRAMS sets the number of random programs (default
// 10000), NORM_PROPERTY_SEED the base seed (default fixed): runs are
// deterministic, and program number i is reproducible from (seed, i).
// NORM_PROPERTY_FIRST skips to program i; NORM_PROPERTY_TRACE=1 prints each
// program before it is checked, and its times after (on stderr);
// NORM_PROPERTY_TIMEOUT (seconds, default 30) aborts the run, printing the
// program, when one program takes longer (a hung analysis);
// NORM_PROPERTY_THREADS sets the worker threads (default 2, or 1 on one
// core). The report is in program order whatever the threads.
//
// The grid: one object per single input, 0 to 2 objects of the multiple
// input (3 when that stays under a few thousand memories), every value of
// every enum and bool, and for each numeric attribute the constants the
// program compares it with, the midpoints between them and a point beyond
// each end. Where a variable compares two numeric values (two agents'
// ^d), every open interval gets a second interior point and each end a
// second outside point, so two objects can be strictly ordered within one
// interval; without such a comparison one point per interval is enough,
// since only the constants can tell values apart. Attributes no condition
// tests take one value. Objects of a multiple input are interchangeable, so
// they are enumerated as multisets.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "compiler/analysis/analysis.h"
#include "compiler/analysis/findings.h"
#include "compiler/analysis/formula.h"
#include "compiler/analysis/match.h"
#include "compiler/analysis/matrix.h"
#include "compiler/analysis/screen.h"
#include "tests/unit/rng.h"
#include "tests/unit/test_util.h"

using namespace norm;
using norm::test::Rng;

namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  Rng r(a ^ (b * 0xd1342543de82ef95ull));
  r.next();
  return r.next();
}

// ---------------------------------------------------------------------------
// The generator: a random small program as source text. One condition or
// declaration per line, so that the shrinker below can drop lines.

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : r_(seed) {}

  std::string program() {
    nmode_ = 2 + r_.below(2);
    nkind_ = r_.chance(65) ? 2 : 3;
    dpool_ = pool(r_.weighted({40, 48, 12}) + 1);
    lpool_ = pool(r_.weighted({70, 30}) + 1);
    nops_ = 2 + r_.weighted({40, 40, 20});
    // Optional parts of the schema, each in some programs: an int input
    // attribute (optional or not), an optional length, a memory attribute
    // (written by operators, free for the analysis), derived attributes
    // computed by rules (one from a variable's value).
    // (Derived attributes and ints make the analysis several times slower
    // per program: rarer, to keep the full run within the suite's time.)
    ints_ = r_.chance(15);
    memory_ = r_.chance(20);
    derived_ = r_.chance(8);
    const bool opt_count = r_.chance(50), opt_level = r_.chance(20);

    std::string out;
    out += "enum mode {";
    for (std::size_t i = 0; i < nmode_; ++i) out += " " + mode(i);
    out += " }\nenum kind {";
    for (std::size_t i = 0; i < nkind_; ++i) out += " " + kind(i);
    out += " }\n";
    out += std::string("input env { ^mode mode ^level length") + (opt_level ? " optional" : "") +
           (ints_ ? std::string(" ^count int") + (opt_count ? " optional" : "") : "") + " }\n";
    out += "input agent multiple { ^target bool unique ^kind kind ^d length }\n";
    out += "output { ^max-speed speed = 1 m/s ^gap length = 1 m }\n";
    if (memory_) out += std::string("memory { ^m int") + (r_.chance(50) ? " = 0" : "") + " }\n";
    if (derived_) {
      out += "derived { ^near bool ^closest length }\n";
      out += "rule r1 (state <s> ^agent <a>) (<a> ^d " + num_test(dpool_) + ") --> (<s> ^near true)\n";
      if (r_.chance(50))
        out += "rule r2 (state <s> ^env.mode " + enum_test(nmode_, mode) + ") --> (<s> ^near true)\n";
      out += "rule r3 (state <s> ^agent <a>) (<a> ^target true ^d <x>) --> (<s> ^closest <x>)\n";
    }
    std::size_t ntiers = r_.chance(20) ? 2 + r_.below(2) : 0;
    if (ntiers) {
      out += "tiers t1";
      for (std::size_t t = 1; t < ntiers; ++t) out += " > t" + std::to_string(t + 1);
      out += "\n";
    }
    for (std::size_t o = 0; o < nops_; ++o) {
      out += "operator " + op(o);
      if (ntiers && r_.chance(75)) out += " in t" + std::to_string(r_.below(ntiers) + 1);
      out += "\n";
      bool dd = false, s_bound = false;
      for (const std::string& c : conditions(dd, s_bound)) out += "  " + c + "\n";
      out += "--> (^max-speed 0.4 m/s)";
      // Variable-valued actions: an output set from a bound distance, a
      // memory write (a constant, or the bound ^count).
      if (dd && r_.chance(50)) out += " (^gap <dd>)";
      if (memory_ && s_bound && r_.chance(60)) out += " (<s> ^m " + std::to_string(r_.below(3)) + ")";
      out += "\n";
    }
    std::size_t nprefs = r_.weighted({15, 25, 25, 20, 15});
    for (std::size_t i = 0; i < nprefs; ++i) out += preference() + "\n";
    return out;
  }

  // A program of the fragment the offsets, ^previous and dwell times add:
  // comparisons between two agents' distances shifted by a constant, tests
  // of the operator applied last, and dwell times on ^time against
  // ^previous-since. Constants and offsets lie on a lattice of 0.5 m (or
  // 1 s), so that the brute force's grid (a finer lattice) is exact.
  std::string fragment_program() {
    fragment_ = true;
    nmode_ = 2;
    nkind_ = 2;
    nops_ = 2 + r_.weighted({50, 50});
    offsets_ = r_.chance(55);  // offsets and dwell times apart: either keeps the grid small
    dwell_ = !offsets_;
    std::string out = "enum mode { m1 m2 }\n";
    out += "input env { ^mode mode }\n";
    out += "input agent multiple { ^target bool unique ^d length }\n";
    out += "output { ^max-speed speed = 1 m/s ^gap length = 1 m }\n";
    for (std::size_t o = 0; o < nops_; ++o) {
      out += "operator " + op(o) + "\n";
      std::vector<std::string> cs = fragment_conditions();
      for (const std::string& c : cs) out += "  " + c + "\n";
      out += "--> (^max-speed 0.4 m/s)\n";
    }
    std::size_t nprefs = r_.weighted({20, 30, 30, 20});
    for (std::size_t i = 0; i < nprefs; ++i) out += preference() + "\n";
    return out;
  }
  bool offsets() const { return offsets_; }
  bool dwell() const { return dwell_; }

 private:
  std::string frag_rel() {
    static const std::vector<std::string> rels = {"", "< ", "<= ", "> ", ">= ", "<> "};
    return rels[r_.weighted({10, 25, 15, 25, 15, 10})];
  }
  std::string offset_text() {
    static const std::vector<std::string> offs = {" + 0.5 m", " - 0.5 m", " + 1 m", " - 1 m"};
    return r_.pick(offs);
  }
  std::vector<std::string> fragment_conditions() {
    std::vector<std::string> cs;
    if (r_.chance(30)) cs.push_back("(state ^env.mode " + enum_test(nmode_, mode) + ")");
    if (r_.chance(60)) {  // the operator applied last
      std::size_t a = r_.below(nops_), b = (a + 1 + r_.below(nops_ - 1)) % nops_;
      switch (r_.weighted({40, 25, 20, 15})) {
        case 0: cs.push_back("(state ^previous " + op(a) + ")"); break;
        case 1: cs.push_back("-(state ^previous " + op(a) + ")"); break;
        case 2: cs.push_back("(state ^previous << " + op(a) + " " + op(b) + " >>)"); break;
        default: cs.push_back("(state ^previous <> " + op(a) + ")"); break;
      }
    }
    if (dwell_ && r_.chance(60)) {
      std::string rel = r_.pick(std::vector<std::string>{"< ", "<= ", "> ", ">= "});
      std::string t = "(state ^previous-since <ts> ^time " + rel + "<ts> + " + (r_.chance(50) ? "2 s" : "1 s") + ")";
      cs.push_back(r_.chance(30) ? "-" + t : t);
    }
    std::size_t na = r_.weighted({25, 40, 35});
    if (na >= 1) cs.push_back(na == 2 ? "(state ^agent <a> ^agent <b>)" : "(state ^agent <a>)");
    if (na >= 1 && r_.chance(60))
      cs.push_back(std::string("(<a> ^target ") + (r_.chance(80) ? "true" : "false") + ")");
    if (na >= 1 && r_.chance(50)) cs.push_back("(<a> ^d " + frag_rel() + (r_.chance(50) ? "1 m" : "2 m") + ")");
    if (na == 2) {
      cs.push_back("(<a> ^d <dd>)");
      cs.push_back("(<b> ^d " + frag_rel() + "<dd>" + (offsets_ && r_.chance(85) ? offset_text() : "") + ")");
    } else if (na == 1 && offsets_ && r_.chance(50)) {
      // a negated comparison with another agent: "no agent is within 1 m of <a>'s distance"
      cs.push_back("(<a> ^d <dd>)");
      cs.push_back("-{ (state ^agent <x1>) (<x1> ^d " + frag_rel() + "<dd>" + offset_text() + ") }");
    }
    if (cs.empty()) cs.push_back("(state ^env.mode " + enum_test(nmode_, mode) + ")");
    if (r_.chance(25)) r_.shuffle(cs);
    return cs;
  }

  static std::string mode(std::size_t i) { return "m" + std::to_string(i + 1); }
  static std::string kind(std::size_t i) { return "k" + std::to_string(i + 1); }
  static std::string op(std::size_t i) { return "o" + std::to_string(i + 1); }
  // Constants in metres, some not integers (the grid's midpoints and the
  // analysis's domains must not assume integer constants).
  static std::string metres(double c) {
    std::string t = std::to_string(c);
    t.erase(t.find_last_not_of('0') + 1);
    if (t.back() == '.') t.pop_back();
    return t + " m";
  }

  // n distinct constants out of 1, 1.5, 2, 2.25, 3 (metres).
  std::vector<double> pool(std::size_t n) {
    std::vector<double> all = {1, 1.5, 2, 2.25, 3};
    r_.shuffle(all);
    all.resize(n);
    std::sort(all.begin(), all.end());
    return all;
  }

  std::string enum_test(std::size_t n, std::string (*name)(std::size_t)) {
    switch (r_.weighted({55, 25, 20})) {
      case 0: return name(r_.below(n));
      case 1: {
        std::size_t a = r_.below(n), b = (a + 1 + r_.below(n - 1)) % n;
        return "<< " + name(a) + " " + name(b) + " >>";
      }
      default: return "<> " + name(r_.below(n));
    }
  }

  // A relation before a constant ("" is a plain value: equality).
  std::string rel() {
    static const std::vector<std::string> rels = {"", "= ", "<> ", "< ", "<= ", "> ", ">= "};
    return rels[r_.weighted({10, 5, 10, 20, 15, 20, 15})];
  }

  std::string num_test(const std::vector<double>& p) {
    if (r_.chance(75)) return rel() + metres(r_.pick(p));
    double a = r_.pick(p), b = r_.pick(p);
    if (a > b) std::swap(a, b);
    std::string lo = r_.chance(50) ? "> " : ">= ", hi = r_.chance(50) ? "< " : "<= ";
    if (r_.chance(15)) return "{ " + rel() + metres(a) + " " + rel() + metres(b) + " }";
    return "{ " + lo + metres(a) + " " + hi + metres(b) + " }";
  }

  // n (1..3) tests on distinct attributes of an agent.
  std::string agent_tests(std::size_t n) {
    std::vector<int> attrs = {0, 1, 2};
    r_.shuffle(attrs);
    std::string out;
    for (std::size_t i = 0; i < n; ++i) {
      if (!out.empty()) out += " ";
      switch (attrs[i]) {
        case 0: out += r_.chance(75) ? "^target true" : "^target false"; break;
        case 1: out += "^kind " + enum_test(nkind_, kind); break;
        default: out += "^d " + num_test(dpool_); break;
      }
    }
    return out;
  }

  std::string env_test() {
    if (r_.chance(50)) return "^mode " + enum_test(nmode_, mode);
    return "^level " + num_test(lpool_);
  }

  // Conditions on the schema's optional parts: ints, memory, derived.
  void extra_conditions(std::vector<std::string>& cs, bool& s_bound) {
    static const std::vector<std::string> irels = {"", "< ", "<= ", "> ", ">= ", "<> "};
    auto int_test = [&] { return r_.pick(irels) + std::to_string(r_.below(3)); };
    if (ints_ && r_.chance(35)) cs.push_back("(state ^env.count " + int_test() + ")");
    if (memory_ && r_.chance(50)) {
      s_bound = true;
      cs.push_back(std::string(r_.chance(25) ? "-" : "") + "(state <s> ^m " + int_test() + ")");
      if (cs.back()[0] == '-') cs.insert(cs.end() - 1, "(state <s> ^env.mode <mm>)");
    }
    if (derived_ && r_.chance(40)) cs.push_back(std::string(r_.chance(35) ? "-" : "") + "(state ^near true)");
    if (derived_ && r_.chance(25)) cs.push_back("(state ^closest " + num_test(dpool_) + ")");
  }

  std::vector<std::string> conditions(bool& dd_out, bool& s_bound) {
    std::vector<std::string> cs;
    extra_conditions(cs, s_bound);
    std::size_t na = r_.weighted({25, 50, 25});
    bool e_bound = false;
    std::size_t nenv = na == 0 ? 1 + r_.below(2) : (r_.chance(40) ? 1 : 0);
    for (std::size_t i = 0; i < nenv; ++i) {
      if (r_.chance(50)) {
        std::string t = env_test();
        cs.push_back("(state ^env." + t.substr(1) + ")");
      } else {
        if (!e_bound) cs.push_back("(state ^env <e>)");
        e_bound = true;
        std::string t = env_test();
        if (r_.chance(30)) t += " " + env_test();
        cs.push_back("(<e> " + t + ")");
      }
    }
    std::vector<std::string> vars;
    if (na == 1) cs.push_back("(state ^agent <a>)");
    if (na == 2) {
      if (r_.chance(50)) {
        cs.push_back("(state ^agent <a> ^agent <b>)");
      } else {
        cs.push_back("(state ^agent <a>)");
        cs.push_back("(state ^agent <b>)");
      }
    }
    if (na >= 1) vars.push_back("a");
    if (na >= 2) vars.push_back("b");
    for (const std::string& v : vars) {
      std::size_t k = r_.weighted({30, 45, 25});
      if (k) cs.push_back("(<" + v + "> " + agent_tests(k) + ")");
    }
    bool dd = false;
    if (na == 2 && r_.chance(55)) {
      static const std::vector<std::string> rels = {"", "< ", "<= ", "> ", ">= ", "<> "};
      if (r_.chance(20)) {
        cs.push_back("(<a> ^d { " + rel() + metres(r_.pick(dpool_)) + " <dd> })");
      } else {
        cs.push_back("(<a> ^d <dd>)");
      }
      dd = true;
      cs.push_back("(<b> ^d " + rels[r_.weighted({10, 30, 15, 15, 10, 20})] + "<dd>)");
    }
    if (na == 2 && r_.chance(15)) {
      static const std::vector<std::string> rels = {"", "= ", "<> "};
      cs.push_back("(<a> ^kind <kk>)");
      cs.push_back("(<b> ^kind " + r_.pick(rels) + "<kk>)");
    }
    for (const std::string& v : vars)
      if (r_.chance(25)) cs.push_back("-(<" + v + "> " + agent_tests(1) + ")");
    if (e_bound && r_.chance(20)) {
      cs.push_back("-(<e> " + env_test() + ")");
    } else if (r_.chance(8)) {
      cs.push_back("-(state ^env.mode " + enum_test(nmode_, mode) + ")");
    }
    if (r_.chance(20)) {
      std::string inner;
      if (na >= 1 && r_.chance(35)) {
        if (!dd) cs.push_back("(<a> ^d <dd>)");
        dd = true;
        static const std::vector<std::string> rels = {"< ", "<= ", "> ", ">= ", "<> "};
        inner = "^d " + r_.pick(rels) + "<dd>";
        if (r_.chance(30)) inner += " " + agent_tests(1);  // may test ^d again: a conjunction
      } else {
        inner = agent_tests(1 + r_.below(2));
      }
      cs.push_back("-{ (state ^agent <x1>) (<x1> " + inner + ") }");
    }
    if (r_.chance(25)) r_.shuffle(cs);
    dd_out = dd;
    return cs;
  }

  std::string when_condition() {
    if (fragment_)  // the fragment's schema: no ^level, no ^kind
      return r_.chance(50) ? "(state ^env.mode " + enum_test(nmode_, mode) + ")"
                           : "(state ^agent <a>) (<a> ^target true ^d " + frag_rel() + (r_.chance(50) ? "1 m" : "2 m") + ")";
    switch (r_.weighted({45, 40, 15})) {
      case 0: return "(state ^env." + env_test().substr(1) + ")";
      case 1: return "(state ^agent <a>) (<a> " + agent_tests(1 + r_.below(2)) + ")";
      default: return "(state ^env <e>) -{ (state ^agent <x1>) (<x1> " + agent_tests(1) + ") }";
    }
  }

  std::string preference() {
    std::size_t a = r_.below(nops_), b = (a + 1 + r_.below(nops_ - 1)) % nops_;
    std::string out = "prefer " + op(a) + " ";
    switch (r_.weighted({30, 6, 12, 3, 8, 8, 8, 7, 6, 2, 2})) {
      case 0: out += "> " + op(b); break;
      case 1: out += "< " + op(b); break;
      case 2: out += "= " + op(b); break;
      case 3: out += "= 0.3"; break;
      case 4: out += "best"; break;
      case 5: out += "worst"; break;
      case 6: out += "reject"; break;
      case 7: out += "require"; break;
      case 8: out += "prohibit"; break;
      case 9: out += "!"; break;
      default: out += "~"; break;
    }
    if (r_.chance(15)) out += " when " + when_condition();
    return out;
  }

  Rng r_;
  std::size_t nmode_ = 2, nkind_ = 2, nops_ = 2;
  std::vector<double> dpool_, lpool_;
  bool ints_ = false, memory_ = false, derived_ = false, offsets_ = false, dwell_ = false, fragment_ = false;
};

// ---------------------------------------------------------------------------
// The brute force: every working memory on a grid.

// A region's key: the candidate operators and the active preferences as
// bit sets (by position in p.operators() and by preference index); the
// outcome kind goes with it.
using Mask = std::uint64_t;
using CA = std::pair<Mask, Mask>;

std::string key_text(const Program& p, const std::vector<Index>& ops, Mask cands, Mask active,
                     std::optional<Outcome::Kind> kind) {
  std::string out = "{";
  for (std::size_t i = 0; i < ops.size(); ++i)
    if (cands >> i & 1) out += (out.size() > 1 ? " " : "") + p.productions[ops[i]].name;
  out += "} active=";
  for (std::size_t i = 0; i < p.preferences.size(); ++i) out += (active >> i & 1) ? "1" : "0";
  if (kind) out += std::string(" -> ") + outcome_kind_text(*kind);
  return out;
}

int position(const std::vector<Index>& ops, Index op) {
  for (std::size_t i = 0; i < ops.size(); ++i)
    if (ops[i] == op) return static_cast<int>(i);
  return -1;
}

// Bit sets of a candidate list and of an active vector; false when they do
// not fit (or name something that is not an operator).
bool cand_mask(const std::vector<Index>& ops, const std::vector<Index>& cands, Mask& out) {
  out = 0;
  for (Index c : cands) {
    int i = position(ops, c);
    if (i < 0) return false;
    out |= Mask{1} << i;
  }
  return true;
}
Mask active_mask(const std::vector<bool>& active) {
  Mask m = 0;
  for (std::size_t i = 0; i < active.size() && i < 64; ++i)
    if (active[i]) m |= Mask{1} << i;
  return m;
}

// Walks every attribute condition of a condition list, negations included.
template <class F>
void walk(const std::vector<Condition>& cs, F&& f) {
  for (const Condition& c : cs) {
    if (c.kind == Condition::Kind::NegatedConjunction) {
      walk(c.conjunction, f);
      continue;
    }
    for (const AttrCondition& ac : c.pattern.attrs) f(c.pattern, ac);
  }
}

// The grid of every input object type: every combination of its attributes'
// grid values. Unreferenced attributes take one value (they cannot matter).
struct TypeGrid {
  Index type = kNone;
  bool multiple = false;
  std::vector<WmObject> objects;
  std::vector<Index> unique_attrs;
};

struct Grid {
  std::vector<TypeGrid> types;  // the input types
  // Memory attributes of the state: every combination of their grid values
  // (derived ones are computed by elaborate(), built-ins are not tested).
  std::vector<std::vector<std::optional<Value>>> states;
  std::string error;            // an attribute type the grid does not support
};

// What the runtime guarantees of ^previous and ^previous-since: both
// present or both absent (as the grid gives them, or neither on it).
// (When no condition tests ^previous-since, it is not on the grid and does
// not matter.)
bool previous_consistent(const ObjectType& st, const std::vector<std::optional<Value>>& state,
                         bool since_on_grid) {
  Index prev = st.find("previous"), since = st.find("previous-since");
  if (!since_on_grid || prev == kNone || since == kNone || prev >= state.size() || since >= state.size())
    return true;
  return state[prev].has_value() == state[since].has_value();
}

Grid build_grid(const Program& p, std::size_t points) {
  Grid g;
  // Attributes as (type, attr) keys; classes of numeric attributes that
  // variables connect (their constants are shared), by union-find.
  std::map<std::pair<Index, Index>, std::pair<Index, Index>> parent;
  auto find = [&](std::pair<Index, Index> k) {
    if (!parent.count(k)) parent[k] = k;
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  std::set<std::pair<Index, Index>> referenced;
  std::map<std::pair<Index, Index>, std::set<double>> constants;
  std::set<std::pair<Index, Index>> compared;  // a variable compared on it
  std::map<std::pair<Index, Index>, std::set<double>> offsets;  // `<v> + c` on it: |c|
  for (const Production& pr : p.productions) {
    std::map<VarId, std::pair<Index, Index>> var_attr;
    walk(pr.conditions, [&](const Pattern& pat, const AttrCondition& ac) {
      std::pair<Index, Index> k{pat.type, ac.attr};
      referenced.insert(k);
      const Attribute& at = p.types[pat.type].attrs[ac.attr];
      if (at.type.kind != TypeKind::Real && at.type.kind != TypeKind::Int) return;
      find(k);
      for (const ValueTest& t : ac.tests) {
        if (t.is_var) {
          if (!t.binds) compared.insert(k);
          if (t.offset != 0) offsets[k].insert(std::fabs(t.offset));
          auto it = var_attr.find(t.var);
          if (it == var_attr.end()) var_attr[t.var] = k;
          else parent[find(k)] = find(it->second);
          continue;
        }
        auto add = [&](const Value& v) {
          if (v.kind == TypeKind::Real) constants[k].insert(v.real);
          if (v.kind == TypeKind::Int) constants[k].insert(static_cast<double>(v.integer));
        };
        if (t.disjuncts.empty()) add(t.value);
        for (const Value& d : t.disjuncts) add(d);
      }
    });
    // A rule that writes a variable's value into a derived attribute: the
    // attribute's tests compare that value, so they share its constants.
    for (const Action& a : pr.actions) {
      if (a.kind != Action::Kind::WriteDerived) continue;
      std::pair<Index, Index> d{kStateType, a.target};
      referenced.insert(d);
      if (a.is_var && var_attr.count(a.var)) parent[find(d)] = find(var_attr[a.var]);
      else if (!a.is_var && a.value.kind == TypeKind::Real) constants[d].insert(a.value.real);
    }
  }
  std::map<std::pair<Index, Index>, std::set<double>> class_constants;
  std::set<std::pair<Index, Index>> class_compared;
  for (const auto& [k, cs] : constants) class_constants[find(k)].insert(cs.begin(), cs.end());
  for (const auto& k : compared) class_compared.insert(find(k));
  std::map<std::pair<Index, Index>, std::set<double>> class_offsets;
  for (const auto& [k, os] : offsets) class_offsets[find(k)].insert(os.begin(), os.end());

  // A class compared with offsets: every multiple of `step` from below the
  // smallest constant (less two of the largest offset, and a margin) to
  // above the largest. The generator keeps constants and offsets on a
  // lattice of `lattice`; with at most `points` values of the class in a
  // memory, a cycle of difference constraints has at most points + 1 edges,
  // and on a lattice that many times finer a system with a real solution
  // has one on the lattice (strict bounds included: integer difference
  // constraints are exact).
  auto as_values = [](const std::vector<double>& pts, Dim dim) {
    std::vector<std::optional<Value>> out;
    for (double x : pts) {
      Value v;
      v.kind = TypeKind::Real;
      v.dim = dim;
      v.real = x;
      out.push_back(v);
    }
    return out;
  };
  auto lattice_grid = [&](std::pair<Index, Index> root, Dim dim, double lattice) {
    const std::set<double>& c = class_constants[root];
    double big = *class_offsets[root].rbegin();
    double lo = (c.empty() ? 0 : *c.begin()) - 2 * big - lattice, hi = (c.empty() ? 0 : *c.rbegin()) + 2 * big + lattice;
    // A cycle through at most 3 values and zero has 4 edges: a quarter of
    // the lattice is fine enough (and exact in binary).
    double step = lattice / 4;
    std::vector<double> pts;
    for (double x = lo; x <= hi + 1e-9; x += step) pts.push_back(x);
    return as_values(pts, dim);
  };

  // `points` distinct values in each open interval and beyond each end,
  // where a variable compares values (so `points` objects can be strictly
  // ordered within one interval); one elsewhere.
  auto real_grid = [&](std::pair<Index, Index> k, Dim dim) {
    std::pair<Index, Index> root = find(k);
    if (class_offsets.count(root)) return lattice_grid(root, dim, 0.5);
    std::vector<double> c(class_constants[root].begin(), class_constants[root].end());
    const std::size_t n = class_compared.count(root) ? points : 1;
    const double parts = static_cast<double>(n + 1);
    std::vector<double> pts;
    if (c.empty()) {
      for (std::size_t j = 0; j < n; ++j) pts.push_back(static_cast<double>(j));
    } else {
      for (std::size_t j = n; j >= 1; --j) pts.push_back(c.front() - static_cast<double>(j));
      for (std::size_t i = 0; i < c.size(); ++i) {
        pts.push_back(c[i]);
        if (i + 1 < c.size())
          for (std::size_t j = 1; j <= n; ++j)
            pts.push_back(c[i] + (c[i + 1] - c[i]) * static_cast<double>(j) / parts);
      }
      for (std::size_t j = 1; j <= n; ++j) pts.push_back(c.back() + static_cast<double>(j));
    }
    return as_values(pts, dim);
  };

  // Integers: every one from `points` below the smallest constant to
  // `points` above the largest (exact: no integer lies between two
  // consecutive ones).
  auto int_grid = [&](std::pair<Index, Index> k) {
    std::pair<Index, Index> root = find(k);
    const std::set<double>& c = class_constants[root];
    const std::int64_t n = static_cast<std::int64_t>(class_compared.count(root) ? points : 1);
    std::int64_t lo = c.empty() ? 0 : static_cast<std::int64_t>(*c.begin()) - n;
    std::int64_t hi = c.empty() ? n - 1 : static_cast<std::int64_t>(*c.rbegin()) + n;
    std::vector<std::optional<Value>> out;
    for (std::int64_t x = lo; x <= hi; ++x) {
      Value v;
      v.kind = TypeKind::Int;
      v.integer = x;
      out.push_back(v);
    }
    return out;
  };

  const ObjectType& st = p.types[kStateType];
  for (const Attribute& sa : st.attrs) {
    if (sa.type.kind != TypeKind::Object) continue;
    TypeGrid tg;
    tg.type = sa.type.id;
    tg.multiple = sa.multiple;
    const ObjectType& ot = p.types[tg.type];
    std::vector<std::vector<std::optional<Value>>> values(ot.attrs.size());
    for (std::size_t a = 0; a < ot.attrs.size(); ++a) {
      const Attribute& at = ot.attrs[a];
      std::pair<Index, Index> k{tg.type, static_cast<Index>(a)};
      bool ref = referenced.count(k) > 0;
      if (at.unique && tg.multiple) tg.unique_attrs.push_back(static_cast<Index>(a));
      auto& vs = values[a];
      switch (at.type.kind) {
        case TypeKind::Bool:
          for (int b = 0; b < 2; ++b) {
            Value v;
            v.kind = TypeKind::Bool;
            v.integer = b;
            vs.push_back(v);
          }
          break;
        case TypeKind::Enum:
          for (std::size_t e = 0; e < p.enums[at.type.id].values.size(); ++e) {
            Value v;
            v.kind = TypeKind::Enum;
            v.enum_id = at.type.id;
            v.integer = static_cast<std::int64_t>(e);
            vs.push_back(v);
          }
          break;
        case TypeKind::Real: vs = real_grid(k, at.type.dim); break;
        case TypeKind::Int: vs = int_grid(k); break;
        default:
          if (ref) g.error = "attribute " + ot.name + "." + at.name + " has a type the grid lacks";
          vs.push_back(std::nullopt);
          break;
      }
      if (at.optional) vs.push_back(std::nullopt);
      if (!ref) vs.resize(1);
    }
    // The cartesian product.
    std::vector<std::size_t> ix(values.size(), 0);
    for (;;) {
      WmObject o;
      o.type = tg.type;
      for (std::size_t a = 0; a < values.size(); ++a) o.attrs.push_back(values[a][ix[a]]);
      tg.objects.push_back(std::move(o));
      std::size_t a = 0;
      while (a < ix.size() && ++ix[a] == values[a].size()) ix[a++] = 0;
      if (a == ix.size()) break;
    }
    g.types.push_back(std::move(tg));
  }
  // ^previous-since on the grid brings ^previous along: they are present
  // together.
  if (Index since = st.find("previous-since"); since != kNone && referenced.count({kStateType, since}))
    referenced.insert({kStateType, st.find("previous")});
  // Memory attributes: their grid values (absent too, without an initial
  // value), every combination.
  std::vector<std::vector<std::optional<Value>>> mem(st.attrs.size(), {std::nullopt});
  for (std::size_t a = 0; a < st.attrs.size(); ++a) {
    const Attribute& sa = st.attrs[a];
    std::pair<Index, Index> k{kStateType, static_cast<Index>(a)};
    if (sa.type.kind == TypeKind::Object || sa.origin == AttrOrigin::Derived) continue;
    if (!referenced.count(k)) {
      if (sa.initial) mem[a] = {sa.initial};
      continue;
    }
    if (sa.origin == AttrOrigin::Builtin) {
      // ^previous: every operator, or absent. ^previous-since and ^time:
      // no constant compares them (the generator's dwell times compare
      // them with each other), so only their difference matters: since is
      // 0, and time runs over [0, 4] s by quarter seconds (dwell offsets
      // are 1 or 2 s). The runtime's invariants hold on the grid: since is
      // present exactly when previous is, and is at most time.
      mem[a].clear();
      if (sa.name == "previous") {
        for (std::size_t e = 0; e < p.enums[sa.type.id].values.size(); ++e) {
          Value v;
          v.kind = TypeKind::Enum;
          v.enum_id = sa.type.id;
          v.integer = static_cast<std::int64_t>(e);
          mem[a].push_back(v);
        }
        mem[a].push_back(std::nullopt);
      } else if (sa.name == "previous-since" || sa.name == "time") {
        for (double x = 0; x <= (sa.name == "time" ? 4.0 : 0.0); x += 0.25) {
          Value v;
          v.kind = TypeKind::Real;
          v.dim = Dim::Time;
          v.real = x;
          mem[a].push_back(v);
        }
        if (sa.name == "previous-since") mem[a].push_back(std::nullopt);
      } else {
        g.error = "state attribute " + sa.name + " is not on the grid";
      }
      continue;
    }
    if (sa.origin != AttrOrigin::Memory) {
      g.error = "state attribute " + sa.name + " is not on the grid";
      continue;
    }
    if (sa.type.kind == TypeKind::Int) mem[a] = int_grid(k);
    else if (sa.type.kind == TypeKind::Real) mem[a] = real_grid(k, sa.type.dim);
    else g.error = "memory attribute " + sa.name + " has a type the grid lacks";
    if (sa.may_be_absent()) mem[a].push_back(std::nullopt);
  }
  const bool since_on_grid = st.find("previous-since") != kNone &&
                             referenced.count({kStateType, st.find("previous-since")}) > 0;
  std::vector<std::size_t> ix(mem.size(), 0);
  for (;;) {
    std::vector<std::optional<Value>> state;
    for (std::size_t a = 0; a < mem.size(); ++a) state.push_back(mem[a][ix[a]]);
    if (previous_consistent(st, state, since_on_grid)) g.states.push_back(std::move(state));
    std::size_t a = 0;
    while (a < ix.size() && ++ix[a] == mem[a].size()) ix[a++] = 0;
    if (a == ix.size()) break;
  }
  return g;
}

// ---------------------------------------------------------------------------
// The oracle's decisions: a third implementation of Soar 9.6's
// run_preference_semantics (decide.cpp), written for this test from Soar's
// code and nothing else of norm's: decider flags on the candidates and the
// preferences of the decision as lists by kind, as Soar keeps them. The
// analysis's decide() is the function under test and is never asked here.

struct SoarPref {
  Preference::Kind kind;
  Index value, referent;  // referent: binary preferences only
  double weight;
};

// The preferences in force: the active explicit ones, and `a > b` for
// operators of a higher tier when no explicit binary preference relates
// them (LANGUAGE.md: tiers).
std::vector<SoarPref> soar_prefs(const Program& p, const std::vector<bool>& active) {
  std::vector<SoarPref> out;
  std::set<std::pair<Index, Index>> related;
  for (std::size_t i = 0; i < p.preferences.size(); ++i) {
    const Preference& pf = p.preferences[i];
    if (pf.kind == Preference::Kind::Better || pf.kind == Preference::Kind::Indifferent) {
      related.insert({pf.left, pf.right});
      related.insert({pf.right, pf.left});
    }
    if (i < active.size() && active[i]) out.push_back({pf.kind, pf.left, pf.right, pf.weight});
  }
  for (Index a : p.operators())
    for (Index b : p.operators()) {
      Index ta = p.productions[a].tier, tb = p.productions[b].tier;
      if (ta != kNone && tb != kNone && ta < tb && !related.count({a, b}))
        out.push_back({Preference::Kind::Better, a, b, 0});
    }
  return out;
}

struct SoarResult {
  Outcome::Kind kind = Outcome::Kind::None;
  std::vector<Index> set;  // winners, or the impasse's operators (sorted)
};

SoarResult soar_decide(const Program& p, std::vector<Index> cands, const std::vector<bool>& active) {
  using K = Preference::Kind;
  enum Flag { Nothing, Candidate, Conflicted, Best, Worst, UnaryIndifferent };
  const std::vector<SoarPref> prefs = soar_prefs(p, active);
  std::map<Index, int> flag;
  auto of = [&](K k) {
    std::vector<SoarPref> v;
    for (const SoarPref& x : prefs)
      if (x.kind == k && std::count(cands.begin(), cands.end(), x.value)) v.push_back(x);
    return v;
  };
  auto done = [](Outcome::Kind k, std::vector<Index> set) {
    std::sort(set.begin(), set.end());
    return SoarResult{k, set};
  };
  // Requires.
  std::vector<Index> required;
  for (const SoarPref& x : of(K::Require))
    if (!std::count(required.begin(), required.end(), x.value)) required.push_back(x.value);
  if (required.size() > 1) return done(Outcome::Kind::ConstraintFailure, required);
  if (required.size() == 1) {
    for (const SoarPref& x : of(K::Prohibit))
      if (x.value == required[0]) return done(Outcome::Kind::ConstraintFailure, required);
    return done(Outcome::Kind::Selected, required);
  }
  // Acceptables, prohibits, rejects.
  for (Index c : cands) flag[c] = Candidate;
  for (const SoarPref& x : of(K::Prohibit)) flag[x.value] = Nothing;
  for (const SoarPref& x : of(K::Reject)) flag[x.value] = Nothing;
  std::vector<Index> list;
  for (Index c : cands)
    if (flag[c] == Candidate) list.push_back(c);
  if (list.size() <= 1) return done(list.empty() ? Outcome::Kind::None : Outcome::Kind::Selected, list);
  // Better/worse: a referent worse than a flagged value is conflicted.
  std::vector<SoarPref> better = of(K::Better);
  if (!better.empty()) {
    for (const SoarPref& x : better) flag[x.value] = flag[x.referent] = Nothing;
    for (Index c : list) flag[c] = Candidate;
    for (const SoarPref& x : better) {
      if (x.value == x.referent || !flag[x.value] || !flag[x.referent]) continue;
      if (flag[x.value] == Candidate || flag[x.referent] == Candidate) flag[x.referent] = Conflicted;
    }
    std::vector<Index> kept;
    for (Index c : list)
      if (flag[c] != Conflicted) kept.push_back(c);
    if (kept.empty()) return done(Outcome::Kind::Conflict, list);
    list = kept;
  }
  if (list.size() == 1) return done(Outcome::Kind::Selected, list);
  // Bests, then worsts.
  std::vector<Index> kept;
  for (Index c : list) flag[c] = Nothing;
  for (const SoarPref& x : of(K::Best)) flag[x.value] = Best;
  for (Index c : list)
    if (flag[c] == Best) kept.push_back(c);
  if (!kept.empty()) list = kept;
  if (list.size() == 1) return done(Outcome::Kind::Selected, list);
  kept.clear();
  for (Index c : list) flag[c] = Nothing;
  for (const SoarPref& x : of(K::Worst)) flag[x.value] = Worst;
  for (Index c : list)
    if (flag[c] != Worst) kept.push_back(c);
  if (!kept.empty()) list = kept;
  if (list.size() == 1) return done(Outcome::Kind::Selected, list);
  // Indifferents: numeric ones count as unary; any other candidate needs a
  // binary indifference with every other one.
  for (Index c : list) flag[c] = Nothing;
  for (const SoarPref& x : of(K::NumericIndifferent)) flag[x.value] = UnaryIndifferent;
  bool not_all = false;
  for (Index c : list) {
    if (flag[c] == UnaryIndifferent) continue;
    for (Index d : list) {
      if (d == c) continue;
      bool match = false;
      for (const SoarPref& x : of(K::Indifferent))
        match = match || (x.value == c && x.referent == d) || (x.value == d && x.referent == c);
      not_all = not_all || !match;
    }
  }
  return done(not_all ? Outcome::Kind::Tie : Outcome::Kind::Indifferent, list);
}

// Whether `o` may join the objects already in `wm` (unique attributes).
bool unique_ok(const TypeGrid& tg, const WorkingMemory& wm, const WmObject& o) {
  for (const WmObject& other : wm.objects) {
    if (other.type != tg.type) continue;
    for (Index a : tg.unique_attrs) {
      const auto &x = o.attrs[a], &y = other.attrs[a];
      if (!x || !y) continue;
      if (x->kind == TypeKind::Bool ? (x->integer == 1 && y->integer == 1)
                                    : compare(*x, Rel::Eq, *y))
        return false;
    }
  }
  return true;
}

// Pairs of operators whose preferences contradict each other when `cands`
// are proposed with `active` preferences: on a common better-cycle, or
// both `=` and `>` (LANGUAGE.md section 7), from the oracle's preferences.
std::set<std::pair<Index, Index>> contradicting_pairs(const Program& p, const std::vector<Index>& cands,
                                                      const std::vector<bool>& active) {
  std::map<std::pair<Index, Index>, bool> better, eq;
  for (const SoarPref& x : soar_prefs(p, active)) {
    if (!std::count(cands.begin(), cands.end(), x.value) || !std::count(cands.begin(), cands.end(), x.referent) ||
        x.value == x.referent)
      continue;
    if (x.kind == Preference::Kind::Better) better[{x.value, x.referent}] = true;
    if (x.kind == Preference::Kind::Indifferent) eq[{x.value, x.referent}] = eq[{x.referent, x.value}] = true;
  }
  // reach: the transitive closure of `better` (Floyd-Warshall over cands)
  auto reach = better;
  for (Index k : cands)
    for (Index i : cands)
      for (Index j : cands)
        if (reach[{i, k}] && reach[{k, j}]) reach[{i, j}] = true;
  std::set<std::pair<Index, Index>> out;
  for (Index i : cands)
    for (Index j : cands)
      if (i < j && ((reach[{i, j}] && reach[{j, i}]) || (eq[{i, j}] && (better[{i, j}] || better[{j, i}]))))
        out.insert({i, j});
  return out;
}

struct BruteForce {
  std::map<CA, std::pair<Outcome::Kind, std::string>> keys;  // with the first memory found
  std::map<std::pair<Index, Index>, std::string> contradicting;  // with the first memory found
  std::size_t memories = 0;
};

class Enumerator {
 public:
  // `visit`, when given, sees every memory (elaborated) as well.
  Enumerator(const Program& p, const Grid& g, std::size_t max_multiple,
             std::function<void(const WorkingMemory&)> visit = nullptr)
      : p_(p), g_(g), max_(max_multiple), ops_(p.operators()), visit_(std::move(visit)) {}

  // By the largest number of objects of one multiple input, so that the
  // first memory found for a key is a small one.
  BruteForce run() {
    WorkingMemory wm = WorkingMemory::empty(p_);
    for (level_ = 0; level_ <= max_; ++level_)
      for (const auto& state : g_.states) {
        for (std::size_t a = 0; a < state.size(); ++a)
          if (p_.types[kStateType].attrs[a].origin == AttrOrigin::Memory || p_.types[kStateType].attrs[a].origin == AttrOrigin::Builtin)
            wm.state[a] = state[a];
        type(0, wm);
      }
    return std::move(out_);
  }

 private:
  void type(std::size_t t, WorkingMemory& wm) {
    if (t == g_.types.size()) {
      if (level_ == 0 || at_level_ > 0) leaf(wm);
      return;
    }
    const TypeGrid& tg = g_.types[t];
    if (!tg.multiple) {
      for (const WmObject& o : tg.objects) {
        wm.objects.push_back(o);
        type(t + 1, wm);
        wm.objects.pop_back();
      }
      return;
    }
    multi(t, 0, 0, wm);
  }

  // Multisets of at most level_ objects of a multiple type (objects are
  // interchangeable): indices in non-decreasing order, from `from`.
  void multi(std::size_t t, std::size_t count, std::size_t from, WorkingMemory& wm) {
    if (count == level_) {
      ++at_level_;
      type(t + 1, wm);
      --at_level_;
      return;
    }
    type(t + 1, wm);
    const TypeGrid& tg = g_.types[t];
    for (std::size_t i = from; i < tg.objects.size(); ++i) {
      if (!unique_ok(tg, wm, tg.objects[i])) continue;
      wm.objects.push_back(tg.objects[i]);
      multi(t, count + 1, i, wm);
      wm.objects.pop_back();
    }
  }

  void leaf(WorkingMemory& wm) {
    ++out_.memories;
    elaborate(p_, wm);
    if (visit_) visit_(wm);
    std::vector<Index> cands = proposed(p_, wm);
    std::vector<bool> active = active_preferences(p_, wm);
    Mask cm = 0;
    cand_mask(ops_, cands, cm);
    CA ca{cm, active_mask(active)};
    if (out_.keys.count(ca)) return;
    out_.keys[ca] = {soar_decide(p_, cands, active).kind, format_wm(p_, wm)};
    for (const auto& pair : contradicting_pairs(p_, cands, active)) out_.contradicting.emplace(pair, format_wm(p_, wm));
  }

  const Program& p_;
  const Grid& g_;
  std::size_t max_;
  std::size_t level_ = 0, at_level_ = 0;
  std::vector<Index> ops_;
  std::function<void(const WorkingMemory&)> visit_;
  BruteForce out_;
};

// Objects of a multiple input on the grid: 2, or 3 when that stays cheap.
constexpr std::size_t kMaxAgents = 2;
constexpr std::size_t kCheapMemories = 6000;

// The number of working memories on the grid with up to `k` objects of each
// multiple input (an upper bound: unique attributes are ignored).
double grid_memories(const Grid& g, std::size_t k) {
  double total = static_cast<double>(g.states.size());
  for (const TypeGrid& tg : g.types) {
    double n = static_cast<double>(tg.objects.size());
    if (!tg.multiple) {
      total *= n;
      continue;
    }
    double sets = 0, c = 1;  // c = multisets of size i: C(n + i - 1, i)
    for (std::size_t i = 0; i <= k; ++i) {
      sets += c;
      c = c * (n + static_cast<double>(i)) / static_cast<double>(i + 1);
    }
    total *= sets;
  }
  return total;
}

// The grid for a program, and how many objects of a multiple input it
// holds: 3 when that stays cheap, else 2.
struct Sized {
  Grid grid;
  std::size_t agents = kMaxAgents;
};
Sized sized_grid(const Program& p) {
  Sized s{build_grid(p, kMaxAgents + 1), kMaxAgents + 1};
  if (grid_memories(s.grid, kMaxAgents + 1) <= kCheapMemories) return s;
  return {build_grid(p, kMaxAgents), kMaxAgents};
}

// ---------------------------------------------------------------------------
// One program: compile, analyse, brute-force, compare.

struct Verdict {
  enum class Kind { NoCompile, Inexact, Pass, Fail } kind = Kind::Pass;
  std::string report;            // Fail: what differs
  std::size_t memories = 0;      // brute-force working memories
  std::size_t regions = 0;
  std::size_t beyond_grid = 0;   // regions whose witness needs more objects than the grid
  std::size_t agents = 0;        // objects of a multiple input on the grid
  std::size_t lost = 0;          // Inexact: brute-force regions the analysis lacks
  std::size_t kinds[6] = {};     // brute-force regions by outcome kind (Outcome::Kind)
  double t_compile = 0, t_analyze = 0, t_brute = 0;  // seconds
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string join_indices(const Program& p, const std::vector<Index>& v) {
  std::string out = "{";
  for (Index i : v) {
    if (out.size() > 1) out += " ";
    out += i < p.productions.size() ? p.productions[i].name : "#" + std::to_string(i);
  }
  return out + "}";
}

// Checks that a region's witness is a working memory the schema allows
// (one object per single input, at most max_objects per multiple input,
// every required attribute present, unique respected), and that it really
// proposes exactly the region's candidates with exactly its active
// preferences. Returns "" or the problem.
std::string check_witness(const Program& p, const Grid& g, const Region& r, std::size_t max_objects) {
  std::string err;
  for (const TypeGrid& tg : g.types) {
    std::size_t n = 0;
    for (const WmObject& o : r.witness.objects) n += o.type == tg.type;
    if (!tg.multiple && n != 1)
      err += "witness has " + std::to_string(n) + " objects of single input `" +
             p.types[tg.type].name + "`; ";
    if (tg.multiple && n > max_objects)
      err += "witness has " + std::to_string(n) + " objects of `" + p.types[tg.type].name + "`; ";
  }
  for (std::size_t i = 0; i < r.witness.objects.size(); ++i) {
    const WmObject& o = r.witness.objects[i];
    if (o.type == kNone || o.type == kStateType || o.type >= p.types.size()) {
      err += "witness object of a bad type; ";
      continue;
    }
    const ObjectType& ot = p.types[o.type];
    if (o.attrs.size() != ot.attrs.size()) {
      err += "witness object with " + std::to_string(o.attrs.size()) + " attributes; ";
      continue;
    }
    for (std::size_t a = 0; a < ot.attrs.size(); ++a)
      if (!o.attrs[a] && !ot.attrs[a].optional)
        err += "witness lacks required " + ot.name + "." + ot.attrs[a].name + "; ";
    for (std::size_t j = 0; j < i; ++j) {
      const WmObject& q = r.witness.objects[j];
      if (q.type != o.type || q.attrs.size() != o.attrs.size()) continue;
      for (std::size_t a = 0; a < ot.attrs.size(); ++a) {
        if (!ot.attrs[a].unique || !o.attrs[a] || !q.attrs[a]) continue;
        bool clash = ot.attrs[a].type.kind == TypeKind::Bool
                         ? o.attrs[a]->integer == 1 && q.attrs[a]->integer == 1
                         : compare(*o.attrs[a], Rel::Eq, *q.attrs[a]);
        if (clash) err += "witness breaks unique " + ot.name + "." + ot.attrs[a].name + "; ";
      }
    }
  }
  if (r.witness.state.size() != p.types[kStateType].attrs.size())
    err += "witness state has " + std::to_string(r.witness.state.size()) + " attributes; ";
  if (!err.empty()) return err;
  WorkingMemory wm = r.witness;
  elaborate(p, wm);
  std::vector<Index> cands = proposed(p, wm), want = r.candidates;
  std::sort(want.begin(), want.end());
  std::vector<bool> active = active_preferences(p, wm);
  if (cands != want)
    err += "the witness proposes " + join_indices(p, cands) + ", the region says " +
           join_indices(p, want) + "; ";
  if (active != r.active) {
    std::string a, b;
    for (bool x : active) a += x ? "1" : "0";
    for (bool x : r.active) b += x ? "1" : "0";
    err += "the witness activates " + a + ", the region says " + b + "; ";
  }
  return err;
}

// The backticked names in `text` before `stop` (or in all of it).
std::set<std::string> quoted(const std::string& text, const std::string& stop = "") {
  std::set<std::string> out;
  std::size_t end = stop.empty() ? text.size() : std::min(text.find(stop), text.size());
  for (std::size_t i = text.find('`'); i < end; i = text.find('`', i)) {
    std::size_t j = text.find('`', i + 1);
    if (j == std::string::npos || j > end) break;
    out.insert(text.substr(i + 1, j - i - 1));
    i = j + 1;
  }
  return out;
}

// `norm check`'s findings and `norm matrix` against the brute force and
// each other: every contradicting pair brute force meets is reported as a
// conflict; every `!` cell is such a reported pair; a pair reported as a
// tie (missing) is a `?` cell (or a conditional one, `*`), never one a
// unary or binary preference decides wherever they are proposed.
template <class Fail>
void check_findings(const Program& p, const Analysis& an, const BruteForce& bf, Fail&& fail) {
  DiagnosticBag diags;
  report_findings(p, an, diags);
  Matrix m = build_matrix(p, an);
  std::vector<std::set<std::string>> conflicts, ties;
  for (const Diagnostic& d : diags.all()) {
    if (d.code == "conflict" && d.message.find("contradict each other") != std::string::npos)
      conflicts.push_back(quoted(d.message, "when proposed"));
    if (d.code == "missing") ties.push_back(quoted(d.message, "(a tie"));
  }
  auto reported = [&](const std::string& x, const std::string& y) {
    for (const auto& c : conflicts)
      if (c.count(x) && c.count(y)) return true;
    return false;
  };
  for (const auto& [pair, wm] : bf.contradicting) {
    const std::string &x = p.productions[pair.first].name, &y = p.productions[pair.second].name;
    if (!reported(x, y)) fail("preferences of " + x + " and " + y + " contradict each other in [" + wm + "]; check reports no conflict");
  }
  for (std::size_t i = 0; i < m.names.size(); ++i)
    for (std::size_t j = 0; j < m.names.size(); ++j) {
      if (m.cell[i][j][0] == '!' && !reported(m.names[i], m.names[j]))
        fail("the matrix shows ! for " + m.names[i] + " / " + m.names[j] + "; check reports no conflict");
      for (const auto& t : ties)
        if (i != j && t.size() == 2 && t.count(m.names[i]) && t.count(m.names[j]) && m.cell[i][j] != "?" &&
            m.cell[i][j].back() != '*')
          fail("check reports a tie between " + m.names[i] + " and " + m.names[j] + "; the matrix shows " + m.cell[i][j]);
    }
}

// `pairwise`: the analysis runs in its pairwise mode (for large bases),
// which may miss regions but must not invent any, and whose X cells (pairs
// never proposed together) must be exact.
Verdict check_program(const std::string& text, bool pairwise = false) {
  Verdict v;
  auto t0 = Clock::now();
  test::Result res;
  res = test::compile(text);  // thread-safe: the parser's lock is inside the library
  v.t_compile = since(t0);
  if (!res.program) {
    v.kind = Verdict::Kind::NoCompile;
    v.report = res.text;
    return v;
  }
  const Program& p = *res.program;
  const std::vector<Index> ops = p.operators();
  auto fail = [&](const std::string& what) {
    v.kind = Verdict::Kind::Fail;
    v.report += what + "\n";
  };
  if (ops.size() > 64 || p.preferences.size() > 64) {
    fail("too many operators or preferences for the test's bit sets");
    return v;
  }
  const Sized sg = sized_grid(p);
  const Grid& g = sg.grid;
  if (!g.error.empty()) {
    fail("generator problem: " + g.error);
    return v;
  }

  AnalysisOptions opts;
  if (pairwise) opts.pairwise_above = 0;
  t0 = Clock::now();
  Analysis an;
  try {
    an = analyze(p, opts);
  } catch (const std::exception& e) {
    fail(std::string("analyze() threw: ") + e.what());
    return v;
  }
  v.t_analyze = since(t0);
  v.regions = an.regions.size();

  // The witnesses, and the analysis's keys.
  std::map<CA, std::pair<Outcome::Kind, std::size_t>> an_keys;  // region index
  for (std::size_t i = 0; i < an.regions.size(); ++i) {
    const Region& r = an.regions[i];
    Mask cm = 0;
    if (!cand_mask(ops, r.candidates, cm)) {
      fail("region " + std::to_string(i) + " has a candidate that is no operator: " +
           join_indices(p, r.candidates));
      return v;
    }
    if (r.active.size() != p.preferences.size()) {
      fail("region " + std::to_string(i) + " has " + std::to_string(r.active.size()) +
           " active flags for " + std::to_string(p.preferences.size()) + " preferences");
      return v;
    }
    CA ca{cm, active_mask(r.active)};
    std::string key = key_text(p, ops, cm, ca.second, r.outcome.kind);
    if (std::string w = check_witness(p, g, r, static_cast<std::size_t>(opts.max_objects)); !w.empty())
      fail("region " + key + ": bad witness [" + format_wm(p, r.witness) + "]: " + w);
    // The region's decision, operators included, against the oracle's.
    SoarResult d = soar_decide(p, r.candidates, r.active);
    const std::vector<Index>& set = d.kind == Outcome::Kind::Selected || d.kind == Outcome::Kind::Indifferent
                                        ? r.outcome.winners
                                        : r.outcome.involved;
    std::vector<Index> sorted = set;
    std::sort(sorted.begin(), sorted.end());
    if (d.kind != r.outcome.kind || d.set != sorted)
      fail("region " + key + ": Soar's procedure says " + outcome_kind_text(d.kind) + " " +
           join_indices(p, d.set) + ", the region " + join_indices(p, r.outcome.winners) + " " +
           join_indices(p, r.outcome.involved));
    if (an_keys.count(ca)) fail("region " + key + " appears twice");
    an_keys[ca] = {r.outcome.kind, i};
  }
  // co[a][b] agrees with the regions.
  if (an.operators == ops && an.co.size() == ops.size()) {
    for (std::size_t a = 0; a < ops.size(); ++a)
      for (std::size_t b = 0; b < ops.size(); ++b) {
        bool together = false;
        for (const auto& [ca, kv] : an_keys) together = together || ((ca.first >> a & 1) && (ca.first >> b & 1));
        if (an.co[a].size() != ops.size() || an.co[a][b] != together) {
          fail("co[" + p.productions[ops[a]].name + "][" + p.productions[ops[b]].name +
               "] disagrees with the regions");
          a = b = ops.size();
        }
      }
  } else {
    fail("analysis.operators / co do not list the program's operators");
  }
  if (v.kind == Verdict::Kind::Fail) return v;
  // An inexact analysis may lack regions (counted, not failed); everything
  // else is checked as for an exact one.

  t0 = Clock::now();
  const std::size_t agents = sg.agents;
  v.agents = agents;
  BruteForce bf = Enumerator(p, g, agents).run();
  v.t_brute = since(t0);
  v.memories = bf.memories;
  for (const auto& [ca, kw] : bf.keys) ++v.kinds[static_cast<int>(kw.first)];

  for (const auto& [ca, kw] : bf.keys) {
    auto it = an_keys.find(ca);
    if (it == an_keys.end() && !an.exact) {
      ++v.lost;
    } else if (it == an_keys.end()) {
      fail("brute force finds " + key_text(p, ops, ca.first, ca.second, kw.first) +
           " (e.g. [" + kw.second + "]), the analysis has no such region");
    } else if (it->second.first != kw.first) {
      fail("brute force finds " + key_text(p, ops, ca.first, ca.second, kw.first) +
           " (e.g. [" + kw.second + "]), the analysis says " + outcome_kind_text(it->second.first));
    }
  }
  if (pairwise) {
    // X cells: brute force seeing two operators together refutes one,
    // unless the analysis said a pair query was cut short.
    bool cut = false;
    for (const std::string& u : an.unknowns)
      cut = cut || u.find("objects of one input") != std::string::npos ||
            u.find("budget") != std::string::npos;
    for (const auto& [ca, kw] : bf.keys)
      for (std::size_t a = 0; a < ops.size() && !cut; ++a)
        for (std::size_t b = 0; b < ops.size(); ++b)
          if ((ca.first >> a & 1) && (ca.first >> b & 1) && !an.co[a][b]) {
            fail("brute force proposes " + p.productions[ops[a]].name + " and " +
                 p.productions[ops[b]].name + " together (e.g. [" + kw.second +
                 "]); the pairwise analysis says never");
            a = ops.size();
            break;
          }
  }
  for (const auto& [ca, kr] : an_keys) {
    if (bf.keys.count(ca)) continue;
    const Region& r = an.regions[kr.second];
    // A region that needs more objects than the grid holds is checked by its
    // witness only.
    bool beyond = false;
    for (const TypeGrid& tg : g.types) {
      std::size_t n = 0;
      for (const WmObject& o : r.witness.objects) n += o.type == tg.type;
      beyond = beyond || (tg.multiple && n > agents);
    }
    if (beyond) {
      ++v.beyond_grid;
      continue;
    }
    fail("the analysis has " + key_text(p, ops, ca.first, ca.second, kr.first) + " (witness [" +
         format_wm(p, r.witness) + "]), brute force does not find it");
  }
  if (an.exact && !pairwise) check_findings(p, an, bf, fail);
  if (v.kind != Verdict::Kind::Fail && !an.exact) {
    v.kind = Verdict::Kind::Inexact;
    for (const std::string& u : an.unknowns) v.report += u + "\n";
  }
  return v;
}

// Drops lines of a failing program while it still compiles and still fails.
// `guard(true)` / `guard(false)` is called around every trial.
template <class Guard>
std::string shrink(std::string text, std::size_t budget, Guard&& guard) {
  auto lines_of = [](const std::string& t) {
    std::vector<std::string> ls;
    std::size_t s = 0;
    while (s < t.size()) {
      std::size_t e = t.find('\n', s);
      if (e == std::string::npos) e = t.size();
      ls.push_back(t.substr(s, e - s));
      s = e + 1;
    }
    return ls;
  };
  auto text_of = [](const std::vector<std::string>& ls) {
    std::string t;
    for (const std::string& l : ls) t += l + "\n";
    return t;
  };
  std::vector<std::string> ls = lines_of(text);
  bool progress = true;
  while (progress && budget > 0) {
    progress = false;
    for (std::size_t i = ls.size(); i-- > 0 && budget > 0;) {
      std::vector<std::string> trial = ls;
      trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(i));
      --budget;
      guard(true, text_of(trial));
      bool still = check_program(text_of(trial)).kind == Verdict::Kind::Fail;
      guard(false, std::string());
      if (still) {
        ls = std::move(trial);
        progress = true;
      }
    }
  }
  return text_of(ls);
}

std::size_t env_size(const char* name, std::size_t dflt) {
  const char* s = std::getenv(name);
  if (!s || !*s) return dflt;
  char* end = nullptr;
  unsigned long long n = std::strtoull(s, &end, 10);
  return end && *end == 0 ? static_cast<std::size_t>(n) : dflt;
}

// The regions of a hand-checked program, as "{ops} active=.. -> kind".
std::set<std::string> analysis_keys(const Program& p) {
  std::set<std::string> out;
  std::vector<Index> ops = p.operators();
  for (const Region& r : analyze(p).regions) {
    Mask cm = 0;
    CHECK(cand_mask(ops, r.candidates, cm));
    out.insert(key_text(p, ops, cm, active_mask(r.active), r.outcome.kind));
  }
  return out;
}
std::set<std::string> brute_keys(const Program& p) {
  std::set<std::string> out;
  std::vector<Index> ops = p.operators();
  Sized sg = sized_grid(p);
  for (const auto& [ca, kw] : Enumerator(p, sg.grid, sg.agents).run().keys)
    out.insert(key_text(p, ops, ca.first, ca.second, kw.first));
  return out;
}

const char* kHandSchema = R"(
enum mode { m1 m2 }
enum kind { k1 k2 }
input env { ^mode mode ^level length }
input agent multiple { ^target bool unique ^kind kind ^d length }
output { ^max-speed speed = 1 m/s }
)";

}  // namespace

TEST_CASE("analysis property: hand-checked regions") {
  struct Case {
    const char* name;
    const char* text;
    std::set<std::string> regions;
  };
  const std::vector<Case> cases = {
      // At exactly 2 m nothing is proposed; a and b are never together.
      {"boundary",
       R"(operator a (state ^env.level > 2 m) --> (^max-speed 0.4 m/s)
operator b (state ^env.level < 2 m) --> (^max-speed 0.4 m/s)
)",
       {"{} active= -> none", "{a} active= -> selected", "{b} active= -> selected"}},
      // b: no agent of kind k1. {a b}: the target has kind k2; prefer a > b.
      {"negated conjunction",
       R"(operator a (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.4 m/s)
operator b (state ^env <e>) -{ (state ^agent <y>) (<y> ^kind k1) } --> (^max-speed 0.4 m/s)
prefer a > b
)",
       {"{} active=1 -> none", "{a} active=1 -> selected", "{b} active=1 -> selected",
        "{a b} active=1 -> selected"}},
      // The conditional preference holds above 3 m, where b is always proposed.
      {"conditional preference",
       R"(operator a (state ^env.mode m1) --> (^max-speed 0.4 m/s)
operator b (state ^env.level >= 1 m) --> (^max-speed 0.4 m/s)
prefer a > b when (state ^env.level > 3 m)
)",
       {"{a} active=0 -> selected", "{a b} active=0 -> tie", "{a b} active=1 -> selected",
        "{} active=0 -> none", "{b} active=0 -> selected", "{b} active=1 -> selected"}},
      // a needs two agents strictly ordered (a variable across agents).
      {"two agents ordered",
       R"(operator a (state ^agent <x> ^agent <y>) (<x> ^d <dd>) (<y> ^d < <dd>) --> (^max-speed 0.4 m/s)
operator b (state ^agent <x>) (<x> ^kind k1 ^d > 1 m) --> (^max-speed 0.4 m/s)
prefer a = b
)",
       {"{} active=1 -> none", "{a} active=1 -> selected", "{b} active=1 -> selected",
        "{a b} active=1 -> indifferent"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    auto r = test::compile(std::string(kHandSchema) + c.text);
    INFO(r.text);
    REQUIRE(r.program);
    Analysis an = analyze(*r.program);
    CHECK(an.exact);
    CHECK(analysis_keys(*r.program) == c.regions);
    CHECK(brute_keys(*r.program) == c.regions);  // the brute force agrees too
    std::string text = std::string(kHandSchema) + c.text;
    Verdict v = check_program(text);
    INFO(v.report);
    CHECK(v.kind == Verdict::Kind::Pass);
  }
}

// Prints the brute-force regions by outcome kind and fails when a kind falls
// under its floor (per 10,000 programs, scaled to `n`).
void check_outcome_floors(const std::size_t (&kinds)[6], std::size_t n) {
  const std::pair<Outcome::Kind, std::size_t> floors[] = {
      {Outcome::Kind::Selected, 10000}, {Outcome::Kind::Indifferent, 60}, {Outcome::Kind::Tie, 2500},
      {Outcome::Kind::Conflict, 100},   {Outcome::Kind::ConstraintFailure, 50}, {Outcome::Kind::None, 5000},
  };
  std::string counts;
  for (const auto& [k, f] : floors)
    counts += std::string(counts.empty() ? "" : ", ") + outcome_kind_text(k) + " " +
              std::to_string(kinds[static_cast<int>(k)]);
  MESSAGE("brute-force regions by outcome: " << counts);
  for (const auto& [k, f] : floors) {
    const std::size_t floor = f * n / 10000;
    CHECK_MESSAGE(kinds[static_cast<int>(k)] >= floor,
                  std::string(outcome_kind_text(k)) << " regions: " << kinds[static_cast<int>(k)]
                                                    << ", the floor is " << floor);
  }
}

// Aborts the run, with the program, when one program takes longer than
// `limit` seconds: a hung analysis fails loudly instead of hanging the suite.
// One slot per worker thread.
class Watchdog {
 public:
  Watchdog(double limit, std::size_t slots)
      : limit_(limit), slots_(slots), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void start(std::size_t slot, std::size_t index, const std::string& text) {
    std::lock_guard<std::mutex> lock(mu_);
    slots_[slot] = {true, index, text, Clock::now()};
  }
  void done(std::size_t slot) {
    std::lock_guard<std::mutex> lock(mu_);
    slots_[slot].busy = false;
  }

 private:
  struct Slot {
    bool busy = false;
    std::size_t index = 0;
    std::string text;
    Clock::time_point since;
  };
  void watch() {
    std::unique_lock<std::mutex> lock(mu_);
    while (!stop_) {
      cv_.wait_for(lock, std::chrono::milliseconds(200));
      for (const Slot& s : slots_)
        if (s.busy && since(s.since) > limit_) {
          std::fprintf(stderr,
                       "analysis property: program %zu takes more than %.0f s "
                       "(NORM_PROPERTY_TIMEOUT); aborting. The program:\n%s",
                       s.index, limit_, s.text.c_str());
          std::fflush(stderr);
          std::abort();
        }
    }
  }

  double limit_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::vector<Slot> slots_;
  std::thread thread_;  // last: starts once the rest is initialised
};

TEST_CASE("analysis property: random programs against brute force") {
  const std::size_t n = env_size("NORM_PROPERTY_PROGRAMS", 10000);
  const std::uint64_t seed = env_size("NORM_PROPERTY_SEED", 20240611);
  const std::size_t first = env_size("NORM_PROPERTY_FIRST", 0);
  const bool trace = env_size("NORM_PROPERTY_TRACE", 0) != 0;
  const double timeout = static_cast<double>(env_size("NORM_PROPERTY_TIMEOUT", 30));
  const std::size_t threads = std::max<std::size_t>(
      1, env_size("NORM_PROPERTY_THREADS",
                  std::min<std::size_t>(2, std::max(1u, std::thread::hardware_concurrency()))));
  const std::size_t kMaxPrinted = 5;
  const double kSlow = 1.0;  // seconds of analyze() that count as slow
  auto program = [&](std::size_t i) { return Generator(mix(seed, i)).program(); };

  // The workers check the programs; this thread reports, in program order.
  auto t0 = Clock::now();
  std::vector<Verdict> verdicts(n);
  {
    Watchdog dog(timeout, threads);
    std::atomic<std::size_t> next{0};
    auto work = [&](std::size_t slot) {
      for (std::size_t k; (k = next++) < n;) {
        std::size_t i = first + k;
        std::string text = program(i);
        if (trace) std::fprintf(stderr, "program %zu:\n%s", i, text.c_str());
        dog.start(slot, i, text);
        Verdict& v = verdicts[k];
        try {
          v = check_program(text);
        } catch (const std::exception& e) {
          v.kind = Verdict::Kind::Fail;
          v.report = std::string("exception: ") + e.what() + "\n";
        }
        dog.done(slot);
        if (trace)
          std::fprintf(stderr,
                       "program %zu: verdict %d, compile %.4f s, analyze %.4f s, brute force "
                       "%.4f s (%zu memories)\n",
                       i, static_cast<int>(v.kind), v.t_compile, v.t_analyze, v.t_brute,
                       v.memories);
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work, t);
    for (std::thread& t : pool) t.join();
  }
  double total = since(t0);

  std::size_t compiled = 0, skipped = 0, inexact = 0, lossy = 0, lost = 0, failed = 0;
  std::size_t beyond = 0, slow = 0, memories = 0, regions = 0, max_memories = 0, three = 0;
  double t_compile = 0, t_analyze = 0, t_brute = 0, t_slowest = 0;
  std::size_t smallest_index = 0, slowest_index = 0, smallest_size = 0;
  std::string first_no_compile;
  std::map<std::string, std::pair<std::size_t, std::string>> unknowns;  // count, shortest program
  std::size_t kinds[6] = {};
  for (std::size_t k = 0; k < n; ++k) {
    const Verdict& v = verdicts[k];
    for (int o = 0; o < 6; ++o) kinds[o] += v.kinds[o];
    const std::size_t i = first + k;
    t_compile += v.t_compile;
    t_analyze += v.t_analyze;
    t_brute += v.t_brute;
    memories += v.memories;
    max_memories = std::max(max_memories, v.memories);
    regions += v.regions;
    beyond += v.beyond_grid;
    three += v.agents > kMaxAgents;
    if (v.t_analyze > kSlow) ++slow;
    if (v.t_analyze > t_slowest) {
      t_slowest = v.t_analyze;
      slowest_index = i;
    }
    switch (v.kind) {
      case Verdict::Kind::NoCompile:
        ++skipped;
        if (first_no_compile.empty()) first_no_compile = program(i) + "\n" + v.report;
        continue;
      case Verdict::Kind::Inexact: {
        ++compiled;
        ++inexact;
        lossy += v.lost > 0;
        lost += v.lost;
        std::string text = program(i);
        std::set<std::string> seen;
        for (std::size_t s = 0; s < v.report.size();) {
          std::size_t e = std::min(v.report.find('\n', s), v.report.size());
          seen.insert(v.report.substr(s, e - s));
          s = e + 1;
        }
        for (const std::string& u : seen) {
          auto& [count, shortest] = unknowns[u];
          ++count;
          if (shortest.empty() || text.size() < shortest.size()) shortest = text;
        }
        continue;
      }
      case Verdict::Kind::Pass: ++compiled; continue;
      case Verdict::Kind::Fail: break;
    }
    ++compiled;
    ++failed;
    std::string text = program(i);
    if (failed <= kMaxPrinted)
      FAIL_CHECK("program " << i << " (seed " << seed << ") disagrees:\n"
                            << text << "---\n"
                            << v.report);
    if (failed == 1 || text.size() < smallest_size) {
      smallest_size = text.size();
      smallest_index = i;
    }
  }
  MESSAGE("analysis property: " << n << " programs on " << threads << " threads, " << compiled
                                << " compiled, " << skipped << " skipped, " << inexact
                                << " inexact (" << lossy << " of them lack " << lost
                                << " regions brute force finds), " << failed << " disagree; "
                                << regions << " regions (" << beyond << " beyond the grid), "
                                << memories << " brute-force memories (max " << max_memories
                                << " per program, " << three << " programs with 3 agents); "
                                << total << " s (summed over threads: compile " << t_compile
                                << " s, analyze " << t_analyze << " s, brute force " << t_brute
                                << " s); " << slow << " analyses over " << kSlow
                                << " s, the slowest " << t_slowest << " s");
  if (!first_no_compile.empty() && skipped * 10 > n)
    MESSAGE("first program that does not compile:\n" << first_no_compile);
  for (const auto& [why, cs] : unknowns)
    MESSAGE("inexact in " << cs.first << " programs: " << why << "; the shortest:\n" << cs.second);
  if (t_slowest > kSlow)
    MESSAGE("the slowest analysis (program " << slowest_index << ", " << t_slowest << " s):\n"
                                             << program(slowest_index));
  CHECK(compiled * 10 >= n * 9);
  // Every outcome kind must keep showing up: a generator change that stops
  // making conflicts (say) would otherwise pass on a weaker test. The floors
  // are per 10,000 programs, about a third of what the default run finds.
  check_outcome_floors(kinds, n);
  // The analysis says "not exact" (and is then skipped above) when a formula
  // has a universal over agents with an existential inside, such as "no
  // agent is farther than this one" under a negation: no bounded search can
  // refute those. The generator makes such conditions often on purpose;
  // they must stay a small minority.
  CHECK(inexact * 10 < std::max<std::size_t>(compiled, 1));
  CHECK(failed == 0);
  if (failed > 0) {
    Watchdog dog(timeout, 1);
    std::string small = shrink(program(smallest_index), 400, [&](bool on, const std::string& t) {
      if (on) dog.start(0, smallest_index, t);
      else dog.done(0);
    });
    Verdict v = check_program(small);
    MESSAGE("smallest disagreeing program (number " << smallest_index << ", shrunk):\n"
                                                    << small << "---\n"
                                                    << v.report);
  }
}

TEST_CASE("analysis property: the pairwise mode against brute force (sound, exact X cells)") {
  const std::size_t n = env_size("NORM_PROPERTY_PAIRWISE_PROGRAMS", 2000);
  const std::uint64_t seed = env_size("NORM_PROPERTY_SEED", 20240611) ^ 0x9e3779b9u;
  std::size_t failed = 0, checked = 0, lost = 0, regions = 0;
  std::string first_failure;
  for (std::size_t i = 0; i < n; ++i) {
    std::string text = Generator(mix(seed, i)).program();
    Verdict v = check_program(text, true);
    if (v.kind == Verdict::Kind::NoCompile) continue;
    ++checked;
    lost += v.lost;
    regions += v.regions;
    if (v.kind == Verdict::Kind::Fail) {
      if (failed++ == 0) first_failure = "program " + std::to_string(i) + ":\n" + text + v.report;
    }
  }
  MESSAGE(checked << " programs in pairwise mode: " << regions << " regions found, " << lost
                  << " brute-force regions not found (allowed: it claims nothing absent), "
                  << failed << " failures");
  CHECK_MESSAGE(failed == 0, first_failure);
  CHECK(checked > n / 2);
}

// The fragment that offsets, ^previous and dwell times add, on its own
// generator (Generator::fragment_program) and the same brute force, whose
// grid holds a lattice fine enough for the offsets and the runtime's
// invariants of ^previous and ^previous-since.
TEST_CASE("analysis property: offsets, ^previous and dwell times against brute force") {
  const std::size_t n = env_size("NORM_PROPERTY_FRAGMENT_PROGRAMS", 600);
  const std::uint64_t seed = env_size("NORM_PROPERTY_SEED", 20240611) ^ 0x51ed27u;
  std::size_t failed = 0, checked = 0, with_offsets = 0, with_dwell = 0, regions = 0, inexact = 0;
  std::size_t memories = 0, kinds[6] = {};
  std::string first_failure, first_no_compile;
  auto t0 = Clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    Generator gen(mix(seed, i));
    std::string text = gen.fragment_program();
    Verdict v = check_program(text);
    if (v.kind == Verdict::Kind::NoCompile) {
      if (first_no_compile.empty()) first_no_compile = text + v.report;
      continue;
    }
    ++checked;
    with_offsets += gen.offsets();
    with_dwell += gen.dwell();
    regions += v.regions;
    memories += v.memories;
    inexact += v.kind == Verdict::Kind::Inexact;
    for (int o = 0; o < 6; ++o) kinds[o] += v.kinds[o];
    if (v.kind == Verdict::Kind::Fail && failed++ == 0)
      first_failure = "program " + std::to_string(i) + ":\n" + text + "---\n" + v.report;
  }
  MESSAGE(checked << " of " << n << " fragment programs (" << with_offsets << " with offsets, "
                  << with_dwell << " with dwell times): " << regions << " regions, " << memories
                  << " brute-force memories, " << inexact << " inexact, " << failed
                  << " disagree; selected " << kinds[static_cast<int>(Outcome::Kind::Selected)] << ", tie "
                  << kinds[static_cast<int>(Outcome::Kind::Tie)] << ", none "
                  << kinds[static_cast<int>(Outcome::Kind::None)] << "; " << since(t0) << " s");
  CHECK_MESSAGE(checked * 10 >= n * 9, first_no_compile);
  CHECK_MESSAGE(failed == 0, first_failure);
  CHECK(with_offsets * 4 > checked);
  CHECK(with_dwell * 4 > checked);
  // Inexact: the universals over agents with a comparison inside (as in the
  // main test), about 6 % of these programs. A search that gives up (the
  // exact solver refusing numbers it could not check) shows up here too:
  // with `<` solved as `<=` it was 13 %.
  CHECK(inexact * 100 < std::max<std::size_t>(checked, 1) * 8);
  CHECK(kinds[static_cast<int>(Outcome::Kind::Selected)] > checked);
  CHECK(kinds[static_cast<int>(Outcome::Kind::Tie)] > checked / 4);
  CHECK(kinds[static_cast<int>(Outcome::Kind::None)] > checked / 4);
}

// The pairwise analysis takes each witness's operators from a screen that
// refuses, by index, the operators none of whose values could pass
// (compiler/analysis/screen.h), and asks the matcher about the rest. Its
// answer must be the matcher's alone, on every memory of the brute-force
// grid (the constants, the gaps between them, absent values, 0-3 agents).
TEST_CASE("analysis property: the proposal screen gives the matcher's proposals on every grid memory") {
  const std::size_t n = env_size("NORM_PROPERTY_SCREEN_PROGRAMS", 300);
  const std::uint64_t seed = env_size("NORM_PROPERTY_SEED", 20240611) ^ 0x5c7ee9u;
  std::size_t programs = 0, memories = 0, refused = 0, matched = 0, failed = 0;
  std::string first_failure;
  for (std::size_t i = 0; i < n; ++i) {
    std::string text = Generator(mix(seed, i)).program();
    test::Result res = test::compile(text);
    if (!res.program) continue;
    const Program& p = *res.program;
    const Sized sg = sized_grid(p);
    if (!sg.grid.error.empty()) continue;
    ++programs;
    ProposalScreen screen(p);
    Enumerator(p, sg.grid, sg.agents, [&](const WorkingMemory& wm) {
      ++memories;
      std::vector<Index> fast = screen.proposed(wm), plain = proposed(p, wm);
      const bool active_same = screen.active_preferences(wm) == active_preferences(p, wm);
      if ((fast != plain || !active_same) && failed++ == 0)
        first_failure = "program " + std::to_string(i) + ":\n" + text + "memory: " + format_wm(p, wm) +
                        "\nthe screen proposes " + join_indices(p, fast) + ", the matcher " +
                        join_indices(p, plain) +
                        (active_same ? "" : "; their active preferences differ");
    }).run();
    refused += screen.refused();
    matched += screen.matched();
  }
  MESSAGE(programs << " programs, " << memories << " memories: the screen refused " << refused
                   << " operators unmatched and matched " << matched << "; " << failed
                   << " memories disagree");
  CHECK_MESSAGE(failed == 0, first_failure);
  CHECK(programs * 10 >= n * 9);
  CHECK(memories > 100 * programs);
  CHECK(refused > matched / 4);  // the index does refuse most of what cannot match
}

namespace {
bool same_memory(const WorkingMemory& a, const WorkingMemory& b) {
  if (a.state != b.state || a.derived != b.derived || a.objects.size() != b.objects.size())
    return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    if (a.objects[i].type != b.objects[i].type || a.objects[i].attrs != b.objects[i].attrs)
      return false;
  return true;
}
}  // namespace

// A search with a SolveCache (the analysis's: expansions, domains and masks
// shared between searches) must return what a search without one returns,
// the same model and the same steps, whatever was asked before it.
TEST_CASE("analysis property: searches with a shared cache return what searches without one do") {
  const std::size_t n = env_size("NORM_PROPERTY_CACHE_PROGRAMS", 300);
  const std::uint64_t seed = env_size("NORM_PROPERTY_SEED", 20240611) ^ 0xcac4eu;
  std::size_t programs = 0, searches = 0, models = 0, failed = 0;
  std::string first_failure;
  for (std::size_t i = 0; i < n; ++i) {
    Generator gen(mix(seed, i));
    std::string text = i % 2 ? gen.program() : gen.fragment_program();
    test::Result res = test::compile(text);
    if (!res.program) continue;
    const Program& p = *res.program;
    ++programs;
    analysis::Lowering lower(p);
    const analysis::Domains domains = analysis::collect_domains(p);
    std::vector<analysis::NodeP> pos, neg;
    for (Index op : p.operators()) {
      pos.push_back(lower.instance(op));
      neg.push_back(analysis::negate(pos.back()));
    }
    // Each operator, each pair, each pair with the others absent, and all
    // absent: the pairwise analysis's queries, in an order that reuses.
    std::vector<std::vector<analysis::NodeP>> queries;
    for (std::size_t a = 0; a < pos.size(); ++a) queries.push_back({pos[a]});
    for (std::size_t a = 0; a < pos.size(); ++a)
      for (std::size_t b = a + 1; b < pos.size(); ++b) {
        queries.push_back({pos[a], pos[b]});
        std::vector<analysis::NodeP> f = {pos[a], pos[b]};
        for (std::size_t c = 0; c < neg.size(); ++c)
          if (c != a && c != b) f.push_back(neg[c]);
        queries.push_back(f);
      }
    queries.push_back(neg);
    analysis::SolveCache cache;
    for (int round = 0; round < 2; ++round)  // the second round hits the cache throughout
      for (const auto& q : queries) {
        long work_plain = 200000, work_cached = 200000;
        analysis::SolveResult plain = analysis::solve(p, domains, q, 3, work_plain);
        analysis::SolveResult cached = analysis::solve(p, domains, q, 3, work_cached, &cache);
        ++searches;
        models += plain.model.has_value();
        bool same = plain.model.has_value() == cached.model.has_value() &&
                    plain.capped == cached.capped && work_plain == work_cached &&
                    (!plain.model || same_memory(plain.model->wm, cached.model->wm));
        if (!same && failed++ == 0)
          first_failure = "program " + std::to_string(i) + ":\n" + text + "a query of " +
                          std::to_string(q.size()) + " formulas, round " + std::to_string(round) +
                          ": " + (plain.model ? format_wm(p, plain.model->wm) : "no model") +
                          " in " + std::to_string(200000 - work_plain) + " steps; cached: " +
                          (cached.model ? format_wm(p, cached.model->wm) : "no model") + " in " +
                          std::to_string(200000 - work_cached);
      }
  }
  MESSAGE(programs << " programs, " << searches << " searches (" << models << " with a model), "
                   << failed << " differ");
  CHECK_MESSAGE(failed == 0, first_failure);
  CHECK(programs * 10 >= n * 9);
  CHECK(models * 4 > searches);
}
