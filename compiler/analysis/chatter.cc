#include "compiler/analysis/chatter.h"

#include <cmath>
#include <functional>
#include <memory>

#include "compiler/analysis/formula.h"

namespace norm {
namespace {

// One ordering test of an operator against a constant, on a perceived
// number, in a positive condition.
struct Bound {
  std::size_t cond = 0, attr = 0, test = 0;  // where, in the production
  Index type = kNone, attr_index = kNone;
  Value k;
  bool above = false;  // `>` or `>=`
  Loc loc;
};

std::vector<Bound> bounds(const Program& p, const Production& pr) {
  std::vector<Bound> out;
  for (std::size_t c = 0; c < pr.conditions.size(); ++c) {
    const Condition& cond = pr.conditions[c];
    if (cond.kind != Condition::Kind::Positive) continue;
    const Pattern& pat = cond.pattern;
    for (std::size_t a = 0; a < pat.attrs.size(); ++a) {
      const Attribute& at = p.types[pat.type].attrs[pat.attrs[a].attr];
      if (at.origin != AttrOrigin::Input || (at.type.kind != TypeKind::Real && at.type.kind != TypeKind::Int)) continue;
      const std::vector<ValueTest>& ts = pat.attrs[a].tests;
      for (std::size_t t = 0; t < ts.size(); ++t) {
        const ValueTest& vt = ts[t];
        if (vt.is_var || !vt.disjuncts.empty()) continue;
        if (vt.rel != Rel::Lt && vt.rel != Rel::Le && vt.rel != Rel::Gt && vt.rel != Rel::Ge) continue;
        out.push_back({c, a, t, pat.type, pat.attrs[a].attr, vt.value, vt.rel == Rel::Gt || vt.rel == Rel::Ge, vt.loc});
      }
    }
  }
  return out;
}

// Whether a production keeps a mode: it tests what the last decisions left
// (^previous, ^previous-since, a memory attribute) or the clock (^time).
bool keeps_mode(const Program& p, const std::vector<Condition>& cs) {
  for (const Condition& c : cs) {
    if (keeps_mode(p, c.conjunction)) return true;
    if (c.kind == Condition::Kind::NegatedConjunction || c.pattern.type != kStateType) continue;
    for (const AttrCondition& ac : c.pattern.attrs) {
      const Attribute& at = p.types[kStateType].attrs[ac.attr];
      if (at.origin == AttrOrigin::Memory || (at.origin == AttrOrigin::Builtin && at.name != "cycle")) return true;
    }
  }
  return false;
}

// The outputs an operator sets (the defaults for the rest).
std::vector<Value> settings(const Program& p, const Production& pr) {
  std::vector<Value> out;
  for (const Output& o : p.outputs) out.push_back(o.default_value);
  for (const Action& a : pr.actions)
    if (a.kind == Action::Kind::SetOutput && !a.is_var) out[a.target] = a.value;
  return out;
}

bool same_number(const Value& a, const Value& b) {
  if (a.kind == TypeKind::Int) return a.integer == b.integer;
  return std::fabs(a.real - b.real) <= 1e-9 * std::max(1.0, std::fabs(a.real));
}

}  // namespace

std::vector<Chatter> find_chatter(const Program& p, long& work) {
  std::vector<Chatter> out;
  std::vector<Index> ops = p.operators();
  analysis::Lowering lower(p);
  analysis::Domains domains = analysis::collect_domains(p);
  std::vector<std::vector<Bound>> bs;
  std::vector<bool> keeps;
  for (Index op : ops) {
    bs.push_back(bounds(p, p.productions[op]));
    keeps.push_back(keeps_mode(p, p.productions[op].conditions));
  }
  for (std::size_t i = 0; i < ops.size(); ++i)
    for (std::size_t j = 0; j < ops.size(); ++j) {
      if (i == j || keeps[i] || keeps[j] || work <= 0) continue;
      const Production &a = p.productions[ops[i]], &b = p.productions[ops[j]];
      std::vector<Value> sa = settings(p, a), sb = settings(p, b);
      Index output = kNone;
      for (std::size_t o = 0; o < sa.size() && output == kNone; ++o)
        if (!(sa[o] == sb[o])) output = static_cast<Index>(o);
      if (output == kNone) continue;
      for (const Bound& x : bs[i])
        for (const Bound& y : bs[j]) {
          if (!x.above || y.above || x.type != y.type || x.attr_index != y.attr_index || !same_number(x.k, y.k)) continue;
          bool seen = false;
          for (const Chatter& c : out)
            seen = seen || (c.above == ops[i] && c.below == ops[j] && same_number(c.boundary, x.k));
          if (seen) continue;
          // Everything but the boundary can hold for both at once.
          Production va = a, vb = b;
          auto& ta = va.conditions[x.cond].pattern.attrs[x.attr].tests;
          ta.erase(ta.begin() + static_cast<std::ptrdiff_t>(x.test));
          auto& tb = vb.conditions[y.cond].pattern.attrs[y.attr].tests;
          tb.erase(tb.begin() + static_cast<std::ptrdiff_t>(y.test));
          analysis::SolveResult r =
              analysis::solve(p, domains, {lower.instance_of(va), lower.instance_of(vb)}, 4, work);
          if (!r.model) continue;
          out.push_back({ops[i], ops[j], x.type, x.attr_index, x.k, x.loc, y.loc, output});
        }
    }
  return out;
}

}  // namespace norm
