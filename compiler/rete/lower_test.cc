// Lowering a large base: the symbol table, the places written into it and
// the alpha memories' keys, each judged by a plain form worked out here
// (a std::set, fmt), not by the tables lower.cc keeps.
#include "compiler/rete/lower.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "bench/generate.h"
#include "compiler/sema/compile.h"

namespace {

struct Lowered {
  std::string text;
  norm::SourceManager sm;
  std::optional<norm::Program> program;
  norm::rt::Network net;
};

void lower_base(Lowered& out, int operators) {
  norm::DiagnosticBag diags;
  out.text = norm::bench::generate_base({operators, 10, 8, 6, 7});
  out.program = norm::compile_source("base.norm", out.text, out.sm, diags);
  REQUIRE(out.program);
  out.net = norm::lower(*out.program, &out.sm);
}

}  // namespace

TEST_CASE("a large base's symbol table holds each string once, found again after every growth") {
  Lowered l;
  lower_base(l, 2000);
  const std::vector<std::string>& syms = l.net.symbols;
  // Thousands of strings: the table (1,024 slots at first) grew many times.
  REQUIRE(syms.size() > 20000);
  std::set<std::string> distinct(syms.begin(), syms.end());
  CHECK(distinct.size() == syms.size());
  // Every production names its own symbol, and the operators' names are
  // the ones the program has, in its order.
  std::set<std::uint32_t> names;
  for (std::size_t i = 0; i < l.net.productions.size(); ++i) {
    const norm::rt::Production& rp = l.net.productions[i];
    CHECK(syms.at(rp.name) == l.program->productions[i].name);
    names.insert(rp.name);
  }
  CHECK(names.size() == l.net.productions.size());
}

TEST_CASE("a place is written file:line:col, as fmt writes it") {
  Lowered l;
  lower_base(l, 300);
  const std::vector<std::string>& syms = l.net.symbols;
  REQUIRE(l.net.productions.size() == l.program->productions.size());
  for (std::size_t i = 0; i < l.net.productions.size(); ++i) {
    const norm::Loc& at = l.program->productions[i].loc;
    REQUIRE(at.known());
    CHECK(syms.at(l.net.productions[i].loc) == fmt::format("base.norm:{}:{}", at.line, at.col));
  }
  // A condition's place points into the base's text at the start of that
  // condition: its `(`, the `-` of a negation, or the `^` of its attribute.
  std::vector<std::string> lines(1);
  for (char ch : l.text) {
    if (ch == '\n') lines.emplace_back();
    else lines.back().push_back(ch);
  }
  std::size_t checked = 0;
  for (const norm::rt::CondInfo& c : l.net.conds) {
    if (c.loc == norm::rt::kNil) continue;
    const std::string& s = syms.at(c.loc);
    REQUIRE(s.rfind("base.norm:", 0) == 0);
    unsigned line = 0, col = 0;
    REQUIRE(std::sscanf(s.c_str() + 10, "%u:%u", &line, &col) == 2);
    CHECK(s == fmt::format("base.norm:{}:{}", line, col));
    REQUIRE(line >= 1);
    REQUIRE(line <= lines.size());
    REQUIRE(col >= 1);
    REQUIRE(col <= lines[line - 1].size());
    char first = lines[line - 1][col - 1];
    CHECK_MESSAGE((first == '(' || first == '-' || first == '^'), s);
    ++checked;
  }
  CHECK(checked > 2000);
}

TEST_CASE("no two alpha memories have the same slot and tests, and every memory is used") {
  Lowered l;
  lower_base(l, 2000);
  const norm::rt::Network& n = l.net;
  using Test = std::tuple<int, std::vector<std::uint64_t>>;
  std::set<std::tuple<std::uint32_t, std::vector<Test>>> keys;
  for (const norm::rt::AlphaMem& am : n.alpha) {
    std::vector<Test> tests;
    for (std::uint32_t t = am.first_test; t < am.first_test + am.n_tests; ++t) {
      const norm::rt::ConstTest& ct = n.const_tests.at(t);
      std::vector<std::uint64_t> vals;
      for (std::uint32_t v = ct.first; v < ct.first + ct.count; ++v) {
        const norm::rt::Val& x = n.values.at(v);
        vals.push_back(x.bits());
        vals.push_back((static_cast<std::uint64_t>(x.kind) << 32) | x.aux);
      }
      tests.emplace_back(static_cast<int>(ct.rel), std::move(vals));
    }
    keys.emplace(am.slot, std::move(tests));
  }
  CHECK(keys.size() == n.alpha.size());
  // As many memories as the program has distinct (slot, constant tests)
  // in its conditions, worked out from the checked program: a key that
  // mixed up two different tests would give fewer.
  std::vector<std::uint32_t> first_slot;
  std::uint32_t slots = 0;
  for (const norm::ObjectType& t : l.program->types) {
    first_slot.push_back(slots);
    slots += static_cast<std::uint32_t>(t.attrs.size());
  }
  using Written = std::tuple<int, std::vector<std::tuple<int, std::int64_t, double, norm::Index>>>;
  std::set<std::tuple<std::uint32_t, std::vector<Written>>> wanted;
  auto value = [](const norm::Value& v) {
    return std::make_tuple(static_cast<int>(v.kind), v.integer, v.real, v.enum_id);
  };
  std::function<void(const std::vector<norm::Condition>&)> walk = [&](const auto& cs) {
    for (const norm::Condition& c : cs) {
      walk(c.conjunction);
      for (const norm::AttrCondition& ac : c.pattern.attrs) {
        if (c.kind == norm::Condition::Kind::NegatedConjunction) break;
        std::vector<Written> tests;
        for (const norm::ValueTest& t : ac.tests) {
          if (t.is_var) continue;
          std::vector<std::tuple<int, std::int64_t, double, norm::Index>> vals;
          if (t.disjuncts.empty()) vals.push_back(value(t.value));
          for (const norm::Value& d : t.disjuncts) vals.push_back(value(d));
          tests.emplace_back(static_cast<int>(t.rel), std::move(vals));
        }
        wanted.emplace(first_slot.at(c.pattern.type) + ac.attr, std::move(tests));
      }
    }
  };
  for (const norm::Production& pr : l.program->productions) walk(pr.conditions);
  CHECK(wanted.size() == n.alpha.size());
  std::vector<bool> used(n.alpha.size(), false);
  for (const norm::rt::Node& nd : n.nodes) {
    if (nd.amem == norm::rt::kNil) continue;
    REQUIRE(nd.amem < used.size());
    used[nd.amem] = true;
  }
  CHECK(std::count(used.begin(), used.end(), false) == 0);
}
