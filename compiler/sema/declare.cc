// Pass 1: collect every declared name, one namespace per kind, and report
// duplicates with a note at the first declaration.
#include <fmt/format.h>

#include "compiler/sema/context.h"
#include "compiler/diag/suggest.h"
#include "compiler/sema/units.h"

namespace norm::sema {

std::vector<std::string> Context::keys(const std::map<std::string, Declared, std::less<>>& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

void Context::duplicate(const char* what, const ast::Name& name, const Loc& first) {
  Diagnostic& d = diags.error("duplicate-name", name.loc,
                              fmt::format("{} `{}` is declared twice", what, name.text));
  d.notes.push_back({first, "first declared here"});
}

namespace {

template <class Table>
bool declare(Context& cx, Table& table, const char* what, const ast::Name& name, Index index) {
  auto [it, fresh] = table.try_emplace(name.text, Declared{index, name.loc});
  if (!fresh) cx.duplicate(what, name, it->second.loc);
  return fresh;
}

}  // namespace

void declare_names(Context& cx) {
  Program& p = cx.program;
  cx.each<ast::Enum>([&](const ast::Enum& e) {
    if (!declare(cx, cx.enums, "enum", e.name, static_cast<Index>(p.enums.size()))) return;
    EnumType t{e.name.text, {}, e.name.loc};
    std::map<std::string, Loc, std::less<>> seen;
    for (const ast::Name& v : e.values) {
      auto [it, fresh] = seen.try_emplace(v.text, v.loc);
      if (!fresh) {
        cx.duplicate("enum value", v, it->second);
        continue;
      }
      t.values.push_back(v.text);
    }
    if (e.values.empty())
      cx.diags.error("empty-enum", e.name.loc,
                     fmt::format("enum `{}` has no values", e.name.text));
    p.enums.push_back(std::move(t));
  });
  cx.each<ast::Const>([&](const ast::Const& c) {
    if (declare(cx, cx.consts, "constant", c.name, kNone)) cx.const_decls[c.name.text] = &c;
    // A constant is typed where it is used, but its unit must be one even
    // when nothing uses it yet.
    const ast::Quantity& q = c.value.number;
    if (c.value.kind == ast::Value::Kind::Number && !q.unit.empty() && !parse_unit(q.unit))
      cx.diags.error("unknown-unit", q.unit_loc,
                     fmt::format("unknown unit `{}`{}", q.unit, did_you_mean(q.unit, unit_names())));
  });
  Index input = 1;
  cx.each<ast::Schema>([&](const ast::Schema& s) {
    if (s.kind == ast::Schema::Kind::Input && declare(cx, cx.inputs, "input", s.name, input)) ++input;
  });
  Index behavior = 0;
  cx.each<ast::Behavior>([&](const ast::Behavior& b) {
    if (declare(cx, cx.behaviors, "behavior", b.name, behavior)) ++behavior;
  });
  cx.each<ast::Production>([&](const ast::Production& pr) {
    declare(cx, cx.productions,
            pr.kind == ast::Production::Kind::Operator ? "operator" : "rule", pr.name, kNone);
  });
  cx.each<ast::Test>([&](const ast::Test& t) {
    auto [it, fresh] = cx.tests.try_emplace(t.name, Declared{kNone, t.loc});
    if (!fresh) {
      Diagnostic& d = cx.diags.error("duplicate-name", t.loc,
                                     fmt::format("test \"{}\" is declared twice", t.name));
      d.notes.push_back({it->second.loc, "first declared here"});
    }
  });
  const ast::Tiers* first_tiers = nullptr;
  cx.each<ast::Tiers>([&](const ast::Tiers& t) {
    if (first_tiers) {
      Diagnostic& d = cx.diags.error("duplicate-name", t.loc, "`tiers` is declared twice");
      d.notes.push_back({first_tiers->loc, "first declared here"});
      return;
    }
    first_tiers = &t;
    for (const ast::Name& n : t.order)
      if (declare(cx, cx.tiers, "tier", n, static_cast<Index>(p.tiers.size())))
        p.tiers.push_back(n.text);
  });
}

}  // namespace norm::sema
