#include "compiler/analysis/screen.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <map>

#include "compiler/analysis/match.h"

namespace norm {
namespace {

bool passes_all(const std::vector<const ValueTest*>& tests, const Value& v) {
  for (const ValueTest* t : tests)
    if (!passes_constant(*t, v)) return false;
  return true;
}

}  // namespace

ProposalScreen::ProposalScreen(const Program& p) : p_(p), ops_(p.operators()) {
  checks_.resize(ops_.size());
  for (std::size_t i = 0; i < ops_.size(); ++i)
    for (const Condition& c : p.productions[ops_[i]].conditions) {
      // Only what the matcher reads from one slot: the state's scalar
      // attributes other than derived ones, and any attribute of an object.
      const Pattern& pat = c.pattern;
      if (c.kind != Condition::Kind::Positive || (pat.id == 0) != (pat.type == kStateType))
        continue;
      for (const AttrCondition& ac : pat.attrs) {
        const Attribute& a = p.types[pat.type].attrs[ac.attr];
        if (pat.type == kStateType &&
            (a.type.kind == TypeKind::Object || a.origin == AttrOrigin::Derived))
          continue;
        Check check{pat.type, ac.attr, pat.id, {}};
        for (const ValueTest& t : ac.tests)
          if (!t.is_var) check.tests.push_back(&t);
        // With no constant test the slot must still hold a value.
        checks_[i].push_back(std::move(check));
      }
    }
  build_index();
  for (std::size_t i = 0; i < p.preferences.size(); ++i)
    if (p.preferences[i].when != kNone) conditional_.push_back(i);
}

std::vector<bool> ProposalScreen::active_preferences(const WorkingMemory& wm) const {
  std::vector<bool> out(p_.preferences.size(), true);
  for (std::size_t i : conditional_) out[i] = matches(p_, p_.preferences[i].when, wm);
  return out;
}

void ProposalScreen::build_index() {
  // Each operator's checks by attribute: those on its first variable there
  // merged (one value passes them all), the others left to may_match.
  std::map<std::pair<Index, Index>, std::vector<std::pair<std::size_t, Check>>> by_attr;
  rest_.assign(ops_.size(), {});
  for (std::size_t i = 0; i < ops_.size(); ++i)
    for (const Check& c : checks_[i]) {
      const TypeKind kind = p_.types[c.type].attrs[c.attr].type.kind;
      bool indexable = kind == TypeKind::Bool || kind == TypeKind::Enum || kind == TypeKind::Real;
      for (const ValueTest* t : c.tests) {
        indexable = indexable && t->rel != Rel::SameType;  // reads more than the number
        if (kind == TypeKind::Real) {
          indexable = indexable && (t->disjuncts.empty() ? t->value.kind == TypeKind::Real : true);
          for (const Value& d : t->disjuncts) indexable = indexable && d.kind == TypeKind::Real;
        }
      }
      auto& list = by_attr[{c.type, c.attr}];
      if (indexable && !list.empty() && list.back().first == i && list.back().second.var == c.var) {
        auto& merged = list.back().second.tests;
        merged.insert(merged.end(), c.tests.begin(), c.tests.end());
      } else if (indexable && (list.empty() || list.back().first != i)) {
        list.push_back({i, c});
      } else {
        rest_[i].push_back(c);
      }
    }
  for (auto& [key, checks] : by_attr) {
    if (checks.empty()) continue;
    Indexed x;
    x.type = key.first;
    x.attr = key.second;
    index_attribute(x, checks);
    index_.push_back(std::move(x));
  }
}

void ProposalScreen::index_attribute(Indexed& x,
                                     const std::vector<std::pair<std::size_t, Check>>& checks) {
  const Type& ty = p_.types[x.type].attrs[x.attr].type;
  x.kind = ty.kind;
  // A representative of each class of values: enum and bool values
  // themselves; for reals the constants and a point in each gap.
  std::vector<Value> reps;
  Value v;
  v.kind = ty.kind;
  v.dim = ty.dim;
  v.enum_id = ty.kind == TypeKind::Enum ? ty.id : kNone;
  if (ty.kind == TypeKind::Real) {
    for (const auto& [i, c] : checks)
      for (const ValueTest* t : c.tests) {
        if (t->disjuncts.empty()) x.cuts.push_back(t->value.real);
        for (const Value& d : t->disjuncts) x.cuts.push_back(d.real);
      }
    std::sort(x.cuts.begin(), x.cuts.end());
    x.cuts.erase(std::unique(x.cuts.begin(), x.cuts.end()), x.cuts.end());
    const std::size_t k = x.cuts.size();
    // (nextafter and midpoint: `c - 1` is `c` itself at 1e16, and a sum of
    // two large constants overflows.)
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i <= k; ++i) {
      v.real = k == 0    ? 0
               : i == 0 ? std::nextafter(x.cuts[0], -inf)
               : i == k ? std::nextafter(x.cuts[k - 1], inf)
                        : std::midpoint(x.cuts[i - 1], x.cuts[i]);
      reps.push_back(v);
      if (i < k) {
        v.real = x.cuts[i];
        reps.push_back(v);
      }
    }
  } else {
    std::size_t values = ty.kind == TypeKind::Bool ? 2 : p_.enums[ty.id].values.size();
    for (std::size_t i = 0; i < values; ++i) {
      v.integer = static_cast<std::int64_t>(i);
      reps.push_back(v);
    }
  }
  const Bits all((ops_.size() + 63) / 64, ~std::uint64_t{0});
  x.unchecked = all;
  x.by_class.assign(reps.size(), all);
  auto clear = [](Bits& bits, std::size_t i) { bits[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); };
  for (const auto& [i, c] : checks) {
    clear(x.unchecked, i);
    for (std::size_t r = 0; r < reps.size(); ++r)
      if (!passes_all(c.tests, reps[r])) clear(x.by_class[r], i);
  }
}

std::optional<std::size_t> ProposalScreen::value_class(const Indexed& x, const Value& v) const {
  if (v.kind != x.kind) return std::nullopt;
  if (x.kind != TypeKind::Real) {
    if (v.integer < 0 || static_cast<std::size_t>(v.integer) >= x.by_class.size()) return std::nullopt;
    return static_cast<std::size_t>(v.integer);
  }
  if (std::isnan(v.real)) return std::nullopt;
  auto at = std::lower_bound(x.cuts.begin(), x.cuts.end(), v.real);
  auto i = static_cast<std::size_t>(at - x.cuts.begin());
  return at != x.cuts.end() && *at == v.real ? 2 * i + 1 : 2 * i;
}

bool ProposalScreen::may_match(const std::vector<Check>& checks, const WorkingMemory& wm) const {
  for (const Check& c : checks) {
    if (c.type == kStateType) {
      const std::optional<Value>& v = wm.state[c.attr];
      if (!v || !passes_all(c.tests, *v)) return false;
      continue;
    }
    bool any = false;
    for (const WmObject& o : wm.objects)
      if (o.type == c.type && c.attr < o.attrs.size() && o.attrs[c.attr] &&
          passes_all(c.tests, *o.attrs[c.attr])) {
        any = true;
        break;
      }
    if (!any) return false;
  }
  return true;
}

// An operator passes an attribute when some object's value there passes
// its tests (the matcher binds its variable to one of them), or when it
// has none there.
bool ProposalScreen::indexed_candidates(const WorkingMemory& wm, Bits& bits) const {
  bits.assign((ops_.size() + 63) / 64, ~std::uint64_t{0});
  Bits pass;
  for (const Indexed& x : index_) {
    pass = x.unchecked;
    auto add = [&](const std::optional<Value>& slot) {
      if (!slot) return true;
      std::optional<std::size_t> k = value_class(x, *slot);
      if (!k) return false;
      const Bits& by = x.by_class[*k];
      for (std::size_t w = 0; w < pass.size(); ++w) pass[w] |= by[w];
      return true;
    };
    if (x.type == kStateType) {
      if (!add(wm.state[x.attr])) return false;
    } else {
      for (const WmObject& o : wm.objects)
        if (o.type == x.type && x.attr < o.attrs.size() && !add(o.attrs[x.attr])) return false;
    }
    for (std::size_t w = 0; w < bits.size(); ++w) bits[w] &= pass[w];
  }
  return true;
}

std::vector<Index> ProposalScreen::proposed(const WorkingMemory& wm) const {
  std::vector<Index> out;
  Bits bits;
  auto consider = [&](std::size_t i, const std::vector<Check>& checks) {
    if (!may_match(checks, wm)) return;
    ++matched_;
    if (matches(p_, ops_[i], wm)) out.push_back(ops_[i]);
  };
  const std::size_t before = matched_;
  if (indexed_candidates(wm, bits)) {  // only the operators the index lets by
    for (std::size_t w = 0; w < bits.size(); ++w)
      for (std::uint64_t x = bits[w]; x; x &= x - 1) {
        std::size_t i = w * 64 + static_cast<std::size_t>(__builtin_ctzll(x));
        if (i < ops_.size()) consider(i, rest_[i]);
      }
  } else {
    for (std::size_t i = 0; i < ops_.size(); ++i) consider(i, checks_[i]);
  }
  refused_ += ops_.size() - (matched_ - before);
  return out;
}

}  // namespace norm
