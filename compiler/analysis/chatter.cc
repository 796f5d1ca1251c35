#include "compiler/analysis/chatter.h"

#include <cmath>
#include <map>
#include <tuple>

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
      const Few<ValueTest>& ts = pat.attrs[a].tests;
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

std::tuple<Index, Index, long long> key_of(const Bound& b) {
  double k = b.k.kind == TypeKind::Int ? static_cast<double>(b.k.integer) : b.k.real;
  return {b.type, b.attr_index, std::llround(k * 1e6)};
}

}  // namespace

std::vector<Chatter> find_chatter(const Program& p, long& work) {
  std::vector<Chatter> out;
  std::vector<Index> ops = p.operators();
  // Per operator, once: its boundaries, whether it keeps a mode, its outputs.
  std::vector<std::vector<Bound>> bs;
  std::vector<bool> keeps;
  std::vector<std::vector<Value>> outs;
  // The boundaries by perceived number and value (to a millionth), so that
  // only operators sharing one are compared (a base of thousands of
  // operators has few such pairs); (operator position, boundary).
  using Key = std::tuple<Index, Index, long long>;
  std::map<Key, std::vector<std::pair<std::size_t, std::size_t>>> by_attr;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Production& pr = p.productions[ops[i]];
    bs.push_back(bounds(p, pr));
    keeps.push_back(keeps_mode(p, pr.conditions));
    outs.push_back(settings(p, pr));
    if (keeps.back()) continue;
    for (std::size_t b = 0; b < bs.back().size(); ++b)
      by_attr[key_of(bs.back()[b])].emplace_back(i, b);
  }
  // (i, j), i above and j below, in operator order: their shared boundaries
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, std::size_t>>> at;
  for (const auto& [key, list] : by_attr)
    for (const auto& [i, x] : list)
      for (const auto& [j, y] : list)
        if (i != j && bs[i][x].above && !bs[j][y].above)
          at[{i, j}].emplace_back(x, y);
  if (at.empty()) return out;
  analysis::Lowering lower(p);
  analysis::Domains domains = analysis::collect_domains(p);
  for (const auto& [ij, pairs] : at) {
    const auto [i, j] = ij;
    if (work <= 0) break;
    Index output = kNone;
    for (std::size_t o = 0; o < outs[i].size() && output == kNone; ++o)
      if (!(outs[i][o] == outs[j][o])) output = static_cast<Index>(o);
    if (output == kNone) continue;
    const Production &a = p.productions[ops[i]], &b = p.productions[ops[j]];
    for (const auto& [xi, yi] : pairs) {
      const Bound &x = bs[i][xi], &y = bs[j][yi];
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
      analysis::SolveResult r = analysis::solve(p, domains, {lower.instance_of(va), lower.instance_of(vb)}, 4, work);
      if (r.model) out.push_back({ops[i], ops[j], x.type, x.attr_index, x.k, x.loc, y.loc, output});
    }
  }
  return out;
}

}  // namespace norm
