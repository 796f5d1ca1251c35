// Conditions: Soar patterns checked against the schema. Dotted paths are
// expanded into plain patterns, variables are bound (order-independent, as in
// Soar) and typed, and every pattern must connect to the state.
#include <fmt/format.h>

#include <set>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

class ConditionChecker {
 public:
  ConditionChecker(Context& cx, Production& out) : cx_(cx), p_(cx.program), out_(out) {
    out_.vars.push_back({"", Type{TypeKind::Object, Dim::Number, kStateType}, Loc{}});
  }

  // Checks a list of conditions; `scope` holds the variables visible from
  // outside (for a negated conjunction), and receives the new bindings.
  std::vector<Condition> check(const std::vector<ast::Condition>& conds,
                               std::map<std::string, VarId>& scope) {
    std::vector<const ast::Condition*> positives, negatives;
    for (const ast::Condition& c : conds)
      (c.kind == ast::Condition::Kind::Pattern ? positives : negatives).push_back(&c);

    // Bind: a positive pattern is ready once its id is known (state or a
    // bound variable); binding its value variables may make others ready.
    std::vector<const ast::Condition*> order;
    std::set<const ast::Condition*> done;
    for (int pass = 0; pass < 2; ++pass) {
      // The second pass places what only waits for a comparison's variable
      // that nothing binds; value_test reports it as unbound.
      relax_ = pass == 1;
      for (bool progress = true; progress;) {
        progress = false;
        for (const ast::Condition* c : positives) {
          if (done.count(c) || !ready(*c, scope)) continue;
          bind_values(*c, scope);
          done.insert(c);
          order.push_back(c);
          progress = true;
        }
      }
    }
    relax_ = false;
    std::vector<Condition> result;
    for (const ast::Condition* c : positives)
      if (!done.count(c)) {
        const ast::Var& v = *c->id;
        cx_.diags.error("disconnected-condition", v.loc,
                        fmt::format("condition on <{}> does not connect to the state: no positive "
                                    "condition binds <{}>{}",
                                    v.name, v.name, hint_for(v.name, scope)));
      }
    for (const ast::Condition* c : order) expand(*c, scope, Condition::Kind::Positive, result);
    for (const ast::Condition* c : negatives) {
      if (c->kind == ast::Condition::Kind::NegatedConjunction) {
        std::map<std::string, VarId> inner = scope;
        Condition ncc;
        ncc.kind = Condition::Kind::NegatedConjunction;
        ncc.loc = c->loc;
        ncc.conjunction = check(c->conjunction, inner);
        if (!ncc.conjunction.empty()) result.push_back(std::move(ncc));
        continue;
      }
      if (!c->on_state && (!c->id || !scope.count(c->id->name))) {
        cx_.diags.error("unbound-variable", c->id->loc,
                        fmt::format("<{}> in a negated condition must be bound by a positive "
                                    "condition{}",
                                    c->id->name, hint_for(c->id->name, scope)));
        continue;
      }
      std::map<std::string, VarId> local = scope;  // fresh variables stay local
      bind_values(*c, local);
      expand(*c, local, Condition::Kind::Negative, result);
    }
    return result;
  }

 private:
  std::string hint_for(const std::string& name, const std::map<std::string, VarId>& scope) {
    std::vector<std::string> names;
    for (const auto& [n, v] : scope) names.push_back(n);
    return did_you_mean(name, names);
  }

  // A pattern is placed once its object is known and every variable it
  // compares with (other than by binding it) is bound by an earlier one, so
  // matching left to right never meets an unbound variable.
  bool ready(const ast::Condition& c, const std::map<std::string, VarId>& scope) const {
    if (!(c.on_state || (c.id && scope.count(c.id->name)))) return false;
    if (relax_) return true;
    for (const ast::AttrTest& at : c.attrs)
      for (const ast::SimpleTest& st : at.tests) {
        const ast::Var* v = std::get_if<ast::Var>(&st.operand);
        if (!st.is_disjunction && v && ((st.has_relation && st.rel != ast::Relation::Eq) || st.offset) &&
            !scope.count(v->name))
          return false;
      }
    return true;
  }

  VarId id_var(const ast::Condition& c, std::map<std::string, VarId>& scope) {
    if (c.on_state) {
      if (c.id) {
        auto [it, fresh] = scope.try_emplace(c.id->name, 0);
        if (!fresh && it->second != 0)
          cx_.diags.error("variable-type-mismatch", c.id->loc,
                          fmt::format("<{}> names the state here but is bound to something else "
                                      "elsewhere",
                                      c.id->name));
        if (out_.vars[0].name.empty()) out_.vars[0].name = c.id->name;
      }
      return 0;
    }
    return scope.at(c.id->name);
  }

  // The object type an id variable stands for, or kNone (reported).
  Index object_type(VarId v, const Loc& loc) {
    const Variable& var = out_.vars[v];
    if (var.type.kind != TypeKind::Object) {
      cx_.diags.error("not-an-object", loc,
                      fmt::format("<{}> is {}, not an object: it has no attributes", var.name,
                                  describe_type(p_, var.type)));
      return kNone;
    }
    return var.type.id;
  }

  // Finds an attribute of an object type, with "did you mean".
  Index find_attr(Index type, const ast::Name& name) {
    const ObjectType& t = p_.types[type];
    Index a = t.find(name.text);
    if (a != kNone) return a;
    std::vector<std::string> names;
    for (const Attribute& x : t.attrs) names.push_back(x.name);
    std::string where = type == kStateType ? "the state" : fmt::format("input `{}`", t.name);
    Diagnostic& d =
        cx_.diags.error("unknown-attribute", name.loc,
                        fmt::format("{} has no attribute ^{}{}", where, name.text,
                                    did_you_mean(name.text, names)));
    if (type != kStateType && t.loc.known())
      d.notes.push_back({t.loc, fmt::format("input `{}` is declared here", t.name)});
    if (type == kStateType && p_.find_output(name.text) != kNone)
      d.notes.push_back({Loc{}, fmt::format("^{} is an output: conditions cannot test outputs",
                                            name.text)});
    return kNone;
  }

  // Binding pass over one pattern: walks its paths and binds the variables
  // that appear as plain (or `=`) tests. Errors are reported in expand().
  void bind_values(const ast::Condition& c, std::map<std::string, VarId>& scope) {
    VarId id = id_var(c, scope);
    Index type = out_.vars[id].type.kind == TypeKind::Object ? out_.vars[id].type.id : kNone;
    if (type == kNone) return;
    for (const ast::AttrTest& at : c.attrs) {
      Index t = type;
      for (std::size_t i = 0; i < at.path.size() && t != kNone; ++i) {
        Index a = p_.types[t].find(at.path[i].text);
        if (a == kNone) break;
        const Attribute& attr = p_.types[t].attrs[a];
        if (i + 1 < at.path.size()) {
          t = attr.type.kind == TypeKind::Object ? attr.type.id : kNone;
          continue;
        }
        for (const ast::SimpleTest& st : at.tests) {
          const ast::Var* v = std::get_if<ast::Var>(&st.operand);
          if (st.is_disjunction || !v || (st.has_relation && st.rel != ast::Relation::Eq) || st.offset) continue;
          if (scope.count(v->name)) continue;
          scope[v->name] = static_cast<VarId>(out_.vars.size());
          out_.vars.push_back({v->name, attr.type, v->loc});
        }
      }
    }
  }

  ValueTest value_test(const ast::SimpleTest& st, const Attribute& attr, const std::string& subject,
                       std::map<std::string, VarId>& scope, bool& ok) {
    ValueTest vt;
    vt.loc = st.loc;
    vt.rel = static_cast<Rel>(st.rel);
    bool ordering = vt.rel == Rel::Lt || vt.rel == Rel::Le || vt.rel == Rel::Gt || vt.rel == Rel::Ge;
    bool numeric = attr.type.kind == TypeKind::Real || attr.type.kind == TypeKind::Int;
    if (ordering && !numeric) {
      cx_.diags.error("bad-comparison", st.loc,
                      fmt::format("`{}` needs a number, but {} is {}", rel_text(vt.rel), subject,
                                  describe_type(p_, attr.type)));
      ok = false;
      return vt;
    }
    double offset = 0;
    if (st.offset) {
      std::optional<double> amount = offset_amount(*st.offset, attr, subject, vt.rel);
      if (!amount) {
        ok = false;
        return vt;
      }
      offset = *amount;
    }
    if (st.is_disjunction) {
      if (attr.type.kind == TypeKind::Object) {
        cx_.diags.error("type-mismatch", st.loc,
                        fmt::format("{} is an object: a disjunction needs values", subject));
        ok = false;
      }
      for (const ast::Value& v : st.disjuncts) {
        if (!ok) break;
        if (auto r = resolve_value(cx_, v, attr.type, subject)) vt.disjuncts.push_back(*r);
        else ok = false;
      }
      return vt;
    }
    if (const ast::Var* v = std::get_if<ast::Var>(&st.operand)) {
      auto it = scope.find(v->name);
      if (it == scope.end()) {
        cx_.diags.error("unbound-variable", v->loc,
                        fmt::format("<{}> is compared before it is bound: no condition binds it{}{}",
                                    v->name, st.offset ? " (an offset comparison tests a variable, it never binds one)" : "",
                                    hint_for(v->name, scope)));
        ok = false;
        return vt;
      }
      vt.is_var = true;
      vt.var = it->second;
      const Variable& var = out_.vars[vt.var];
      vt.offset = offset;
      // (an offset test is never the binding occurrence: bind_values skips it)
      if (var.loc == v->loc && !bound_.count(vt.var)) vt.binds = true;
      bound_.insert(vt.var);
      if (vt.rel != Rel::SameType && var.type != attr.type) {
        Diagnostic& d = cx_.diags.error(
            "variable-type-mismatch", v->loc,
            fmt::format("<{}> is {}, but {} is {}", v->name, describe_type(p_, var.type), subject,
                        describe_type(p_, attr.type)));
        d.notes.push_back({var.loc, fmt::format("<{}> is bound here", v->name)});
        ok = false;
      }
      return vt;
    }
    const ast::Value& val = std::get<ast::Value>(st.operand);
    if (attr.type.kind == TypeKind::Object) {
      Diagnostic& d = cx_.diags.error(
          "type-mismatch", val.loc,
          fmt::format("{} is an object: bind it to a variable and test its attributes", subject));
      d.fixit = fmt::format("^{} <x>  (<x> ^... )", attr.name);
      ok = false;
      return vt;
    }
    if (auto r = resolve_value(cx_, val, attr.type, subject)) vt.value = *r;
    else ok = false;
    if (ok) vt.value = shifted(vt.value, offset);  // `social-zone + 0.5 m`: folded
    return vt;
  }

  // The signed amount of `± amount` on a comparison with `attr`, in SI
  // units (checked; an integer for int attributes); nullopt: reported.
  std::optional<double> offset_amount(const ast::Offset& off, const Attribute& attr,
                                      const std::string& subject, Rel rel) {
    bool numeric = attr.type.kind == TypeKind::Real || attr.type.kind == TypeKind::Int;
    if (!numeric || rel == Rel::SameType) {
      cx_.diags.error("bad-offset", off.loc,
                      rel == Rel::SameType
                          ? std::string("`<=>` compares types: it takes no offset")
                          : fmt::format("an offset needs a number, but {} is {}", subject,
                                        describe_type(p_, attr.type)));
      return std::nullopt;
    }
    std::optional<Value> v = resolve_value(cx_, off.amount, attr.type, "the offset on " + subject);
    if (!v) return std::nullopt;
    double amount = v->kind == TypeKind::Int ? static_cast<double>(v->integer) : v->real;
    return off.minus ? -amount : amount;
  }

  // The attribute tests of a pattern, those that bind a variable before
  // those that compare with it (`^time >= <t> + 2 s ^since <t>`): matching
  // goes left to right, and a comparison must find its variable bound.
  static std::vector<const ast::AttrTest*> binders_first(const ast::Condition& c) {
    auto binds = [](const ast::SimpleTest& st) {
      return !st.is_disjunction && std::holds_alternative<ast::Var>(st.operand) &&
             (!st.has_relation || st.rel == ast::Relation::Eq) && !st.offset;
    };
    std::set<std::string> bound_here;
    for (const ast::AttrTest& at : c.attrs)
      for (const ast::SimpleTest& st : at.tests)
        if (binds(st)) bound_here.insert(std::get<ast::Var>(st.operand).name);
    std::vector<const ast::AttrTest*> first, later;
    for (const ast::AttrTest& at : c.attrs) {
      bool uses = false, own = false;
      for (const ast::SimpleTest& st : at.tests) {
        const ast::Var* v = std::get_if<ast::Var>(&st.operand);
        if (!v) continue;
        if (binds(st)) own = true;
        else uses = uses || bound_here.count(v->name);
      }
      (uses && !own ? later : first).push_back(&at);
    }
    first.insert(first.end(), later.begin(), later.end());
    return first;
  }

  // Emits the resolved pattern(s) of one AST pattern. A dotted path adds an
  // anonymous variable and one pattern per step; under a negation the whole
  // expansion becomes one negated conjunction.
  void expand(const ast::Condition& c, std::map<std::string, VarId>& scope, Condition::Kind kind,
              std::vector<Condition>& result) {
    VarId id = id_var(c, scope);
    Index type = object_type(id, c.id ? c.id->loc : c.loc);
    if (type == kNone) return;
    bound_.insert(id);
    std::vector<Condition> parts;
    Condition head;
    head.kind = Condition::Kind::Positive;
    head.loc = c.loc;
    head.pattern = Pattern{id, type, {}, c.loc};
    for (const ast::AttrTest* atp : binders_first(c)) {
      const ast::AttrTest& at = *atp;
      Pattern* pat = &head.pattern;
      Index t = type;
      bool ok = true;
      for (std::size_t i = 0; i + 1 < at.path.size(); ++i) {
        Index a = find_attr(t, at.path[i]);
        if (a == kNone) {
          ok = false;
          break;
        }
        const Attribute& attr = p_.types[t].attrs[a];
        if (attr.type.kind != TypeKind::Object) {
          cx_.diags.error("not-an-object", at.path[i + 1].loc,
                          fmt::format("^{} is {}, not an object: `.{}` cannot follow it", attr.name,
                                      describe_type(p_, attr.type), at.path[i + 1].text));
          ok = false;
          break;
        }
        VarId anon = static_cast<VarId>(out_.vars.size());
        out_.vars.push_back({"", attr.type, at.path[i].loc});
        ValueTest bind;
        bind.is_var = true;
        bind.var = anon;
        bind.binds = true;
        bound_.insert(anon);
        bind.loc = at.path[i].loc;
        pat->attrs.push_back({a, {bind}, at.path[i].loc});
        Condition step;
        step.kind = Condition::Kind::Positive;
        step.loc = at.loc;
        step.pattern = Pattern{anon, attr.type.id, {}, at.loc};
        parts.push_back(std::move(step));
        pat = &parts.back().pattern;
        t = attr.type.id;
      }
      if (!ok) continue;
      const ast::Name& last = at.path.back();
      Index a = find_attr(t, last);
      if (a == kNone) continue;
      const Attribute& attr = p_.types[t].attrs[a];
      AttrCondition ac{a, {}, at.loc};
      std::string subject = "^" + attr.name;
      for (const ast::SimpleTest& st : at.tests) {
        ValueTest vt = value_test(st, attr, subject, scope, ok);
        if (ok) ac.tests.push_back(std::move(vt));
      }
      if (ok) pat->attrs.push_back(std::move(ac));
    }
    std::vector<Condition> all;
    all.push_back(std::move(head));
    for (Condition& x : parts) all.push_back(std::move(x));
    if (kind == Condition::Kind::Positive) {
      for (Condition& x : all) result.push_back(std::move(x));
    } else if (all.size() == 1) {
      all[0].kind = Condition::Kind::Negative;
      result.push_back(std::move(all[0]));
    } else {
      Condition ncc;
      ncc.kind = Condition::Kind::NegatedConjunction;
      ncc.loc = c.loc;
      ncc.conjunction = std::move(all);
      result.push_back(std::move(ncc));
    }
  }

  Context& cx_;
  Program& p_;
  Production& out_;
  std::set<VarId> bound_;
  bool relax_ = false;
};

}  // namespace

Production check_conditions(Context& cx, Production::Kind kind, const std::string& name,
                            const std::vector<ast::Condition>& conditions, Loc loc,
                            std::map<std::string, VarId>* scope_out) {
  Production out;
  out.kind = kind;
  out.name = name;
  out.loc = loc;
  ConditionChecker checker(cx, out);
  std::map<std::string, VarId> scope;
  out.conditions = checker.check(conditions, scope);
  if (scope_out) *scope_out = std::move(scope);
  return out;
}

}  // namespace norm::sema
