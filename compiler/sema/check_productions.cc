// Pass 3: operators and rules: conditions (conditions.cc), tiers, actions.
#include <fmt/format.h>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

std::vector<std::string> output_names(const Program& p) {
  std::vector<std::string> out;
  for (const Output& o : p.outputs) out.push_back(o.name);
  return out;
}

void set_output(Context& cx, Production& pr, const ast::ActionAttr& aa,
                const std::map<std::string, VarId>& scope);
void write_state(Context& cx, Production& pr, const ast::ActionAttr& aa,
                 const std::map<std::string, VarId>& scope);

// The value an action writes: a constant of the target's type, or a bound
// variable of that type.
bool action_value(Context& cx, Production& pr, Action& a, const ast::ActionAttr& aa, const Type& t,
                  const std::string& subject, const std::map<std::string, VarId>& scope) {
  if (const ast::Var* v = std::get_if<ast::Var>(&aa.value)) {
    auto it = scope.find(v->name);
    if (it == scope.end()) {
      cx.diags.error("unbound-variable", v->loc,
                     fmt::format("<{}> is used in an action but no positive condition binds it",
                                 v->name));
      return false;
    }
    const Variable& var = pr.vars[it->second];
    if (var.type != t) {
      Diagnostic& d = cx.diags.error(
          "variable-type-mismatch", v->loc,
          fmt::format("<{}> is {}, but {} is {}", v->name, describe_type(cx.program, var.type),
                      subject, describe_type(cx.program, t)));
      d.notes.push_back({var.loc, fmt::format("<{}> is bound here", v->name)});
      return false;
    }
    a.is_var = true;
    a.var = it->second;
    return true;
  }
  auto r = resolve_value(cx, std::get<ast::Value>(aa.value), t, subject);
  if (r) a.value = *r;
  return r.has_value();
}

void set_output(Context& cx, Production& pr, const ast::ActionAttr& aa,
                const std::map<std::string, VarId>& scope) {
  Program& p = cx.program;
  Index o = p.find_output(aa.attr.text);
  if (o == kNone) {
    Diagnostic& d = cx.diags.error(
        "unknown-attribute", aa.attr.loc,
        fmt::format("^{} is not an output{}", aa.attr.text, did_you_mean(aa.attr.text, output_names(p))));
    if (p.types[kStateType].find(aa.attr.text) != kNone)
      d.notes.push_back({Loc{}, fmt::format("^{} is a state attribute: write it as (<s> ^{} ...)",
                                            aa.attr.text, aa.attr.text)});
    return;
  }
  Action a;
  a.kind = Action::Kind::SetOutput;
  a.target = o;
  a.loc = aa.loc;
  if (action_value(cx, pr, a, aa, p.outputs[o].type, "output ^" + aa.attr.text, scope))
    pr.actions.push_back(std::move(a));
}

void write_state(Context& cx, Production& pr, const ast::ActionAttr& aa,
                 const std::map<std::string, VarId>& scope) {
  Program& p = cx.program;
  const ObjectType& st = p.types[kStateType];
  Index i = st.find(aa.attr.text);
  if (i == kNone) {
    std::vector<std::string> names;
    for (const Attribute& x : st.attrs)
      if (x.origin == AttrOrigin::Memory || x.origin == AttrOrigin::Derived) names.push_back(x.name);
    cx.diags.error("unknown-attribute", aa.attr.loc,
                   fmt::format("the state has no attribute ^{}{}", aa.attr.text,
                               did_you_mean(aa.attr.text, names)));
    return;
  }
  const Attribute& attr = st.attrs[i];
  bool is_rule = pr.kind == Production::Kind::Rule;
  const char* problem = nullptr;
  if (attr.origin == AttrOrigin::Input) problem = "it is an input: perception writes it";
  else if (attr.origin == AttrOrigin::Builtin) problem = "it is built in";
  else if (is_rule && attr.origin == AttrOrigin::Memory)
    problem = "it is memory (o-support): only operators write memory";
  else if (!is_rule && attr.origin == AttrOrigin::Derived)
    problem = "it is derived (i-support): only rules compute derived attributes";
  if (problem) {
    Diagnostic& d = cx.diags.error(
        "not-writable", aa.attr.loc,
        fmt::format("{} `{}` cannot write ^{}: {}", is_rule ? "rule" : "operator", pr.name,
                    aa.attr.text, problem));
    if (attr.loc.known()) d.notes.push_back({attr.loc, fmt::format("^{} is declared here", attr.name)});
    return;
  }
  Action a;
  a.kind = is_rule ? Action::Kind::WriteDerived : Action::Kind::WriteMemory;
  a.target = i;
  a.loc = aa.loc;
  if (action_value(cx, pr, a, aa, attr.type, "^" + attr.name, scope)) pr.actions.push_back(std::move(a));
}

void check_actions(Context& cx, const ast::Production& src, Production& pr,
                   const std::map<std::string, VarId>& scope) {
  Program& p = cx.program;
  bool is_rule = pr.kind == Production::Kind::Rule;
  // Names after an unknown one are most likely stray text: one error for
  // all of them, reported after the loop (a reference into the bag would not
  // survive the diagnostics reported meanwhile).
  const ast::Name* unknown = nullptr;
  std::size_t more_unknown = 0;
  for (const ast::Action& act : src.actions) {
    if (act.kind == ast::Action::Kind::Behavior) {
      if (is_rule) {
        cx.diags.error("not-writable", act.loc,
                       fmt::format("rule `{}` cannot apply behavior `{}`: rules compute derived "
                                   "attributes; operators set outputs",
                                   pr.name, act.behavior.text));
        continue;
      }
      auto it = cx.behaviors.find(act.behavior.text);
      if (it == cx.behaviors.end()) {
        if (unknown) {
          ++more_unknown;
          continue;
        }
        unknown = &act.behavior;
        continue;
      }
      const Behavior& b = p.behaviors[it->second.index];
      for (const auto& [o, v] : b.settings) {
        Action a;
        a.kind = Action::Kind::SetOutput;
        a.target = o;
        a.value = v;
        a.behavior = it->second.index;
        a.loc = act.loc;
        pr.actions.push_back(std::move(a));
      }
      continue;
    }
    bool to_state = act.on_state;
    if (act.id) {
      auto it = scope.find(act.id->name);
      if (it == scope.end()) {
        cx.diags.error("unbound-variable", act.id->loc,
                       fmt::format("<{}> is used in an action but no positive condition binds it",
                                   act.id->name));
        continue;
      }
      if (it->second != 0) {
        cx.diags.error("not-writable", act.id->loc,
                       fmt::format("actions write the state or the outputs; <{}> is {}",
                                   act.id->name, describe_type(p, pr.vars[it->second].type)));
        continue;
      }
      to_state = true;
    }
    for (const ast::ActionAttr& aa : act.attrs) {
      if (to_state) {
        write_state(cx, pr, aa, scope);
      } else if (is_rule) {
        cx.diags.error("not-writable", aa.attr.loc,
                       fmt::format("rule `{}` cannot set output ^{}: only operators set outputs",
                                   pr.name, aa.attr.text));
      } else {
        set_output(cx, pr, aa, scope);
      }
    }
  }
  if (!unknown) return;
  Diagnostic& d = cx.diags.error("unknown-behavior", unknown->loc,
                                 fmt::format("unknown behavior `{}`{}", unknown->text,
                                             did_you_mean(unknown->text, Context::keys(cx.behaviors))));
  if (more_unknown)
    d.notes.push_back(
        {Loc{}, fmt::format("{} more unknown name{} follow{} it; is a `-->` or a declaration "
                            "keyword missing?",
                            more_unknown, more_unknown == 1 ? "" : "s", more_unknown == 1 ? "s" : "")});
}

}  // namespace

void check_productions(Context& cx) {
  Program& p = cx.program;
  p.productions.reserve(p.productions.size() + cx.productions.size());  // moved once, not at each doubling
  cx.each<ast::Production>([&](const ast::Production& src) {
    if (cx.productions.at(src.name.text).loc != src.name.loc) return;  // duplicate
    Production::Kind kind =
        src.kind == ast::Production::Kind::Operator ? Production::Kind::Operator : Production::Kind::Rule;
    std::map<std::string, VarId> scope;
    Production pr = check_conditions(cx, kind, src.name.text, src.conditions, src.name.loc, &scope);
    pr.doc = src.doc;
    if (src.tier) {
      auto it = cx.tiers.find(src.tier->text);
      if (it == cx.tiers.end()) {
        Diagnostic& d = cx.diags.error(
            "unknown-tier", src.tier->loc,
            fmt::format("unknown tier `{}`{}", src.tier->text,
                        did_you_mean(src.tier->text, Context::keys(cx.tiers))));
        if (cx.tiers.empty()) d.notes.push_back({Loc{}, "declare the tiers with `tiers a > b > c`"});
      } else {
        pr.tier = it->second.index;
      }
    }
    check_actions(cx, src, pr, scope);
    cx.productions[src.name.text].index = static_cast<Index>(p.productions.size());
    p.productions.push_back(std::move(pr));
  });
}

}  // namespace norm::sema
