// Pass 6: warnings about a program that is valid but probably not meant.
#include <fmt/format.h>

#include <set>

#include "compiler/sema/context.h"

namespace norm::sema {

void lint(Context& cx) {
  const Program& p = cx.program;
  const sema::Module& root = cx.modules.back();

  // Behaviors of the main file that nothing applies.
  std::set<Index> used;
  for (const Production& pr : p.productions)
    for (const Action& a : pr.actions)
      if (a.behavior != kNone) used.insert(a.behavior);
  if (p.policies.none_behavior != kNone) used.insert(p.policies.none_behavior);
  for (std::size_t b = 0; b < p.behaviors.size(); ++b)
    if (!used.count(static_cast<Index>(b)) && p.behaviors[b].loc.file == root.ast.file)
      cx.diags.warning("unused-behavior", p.behaviors[b].loc,
                       fmt::format("behavior `{}` is never applied", p.behaviors[b].name));

  for (const Production& pr : p.productions)
    if (pr.kind == Production::Kind::Operator && pr.actions.empty())
      cx.diags.warning("no-actions", pr.loc,
                       fmt::format("operator `{}` has no actions: selecting it leaves every output "
                                   "at its default",
                                   pr.name));

  // A constant with the name of an enum value: in places of that enum the
  // value wins, which is easy to misread.
  for (const auto& [name, c] : cx.const_decls)
    for (const EnumType& e : p.enums)
      for (const std::string& v : e.values)
        // (not the built-in `operator` enum of ^previous: a constant may share an operator's name)
        if (e.loc.known() && v == name) {
          Diagnostic& d = cx.diags.warning(
              "shadowed-value", c->name.loc,
              fmt::format("constant `{}` has the name of a value of enum `{}`; where a `{}` is "
                          "expected, the enum value is meant",
                          name, e.name, e.name));
          d.notes.push_back({e.loc, fmt::format("enum `{}` is declared here", e.name)});
        }
}

}  // namespace norm::sema
