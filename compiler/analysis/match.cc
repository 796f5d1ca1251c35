// A from-scratch backtracking matcher over a concrete working memory.
#include "compiler/analysis/match.h"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <functional>

namespace norm {
namespace {

// A variable's binding: an object (index into wm.objects, or kStateObj for
// the state) or a value.
constexpr std::size_t kStateObj = static_cast<std::size_t>(-2);
constexpr std::size_t kUnbound = static_cast<std::size_t>(-1);
struct Binding {
  std::size_t object = kUnbound;
  std::optional<Value> value;
  bool bound() const { return object != kUnbound || value.has_value(); }
};
using Bindings = std::vector<Binding>;

// A candidate for an attribute: an object or a value (not owned).
struct Item {
  std::size_t object = kUnbound;
  const Value* value = nullptr;
};

// A callable passed down the backtracking without being copied or
// allocated (a std::function per step was most of the matcher's time).
class Continuation {
 public:
  template <typename F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, Continuation>)  // copies stay copies
  Continuation(F&& f)  // NOLINT: implicit, as a lambda is passed
      : obj_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o, Bindings& b) { return (*static_cast<std::remove_reference_t<F>*>(o))(b); }) {}
  bool operator()(Bindings& b) const { return call_(obj_, b); }

 private:
  void* obj_;
  bool (*call_)(void*, Bindings&);
};

class Matcher {
 public:
  Matcher(const Program& p, const WorkingMemory& wm) : p_(p), wm_(wm) {}

  // Calls `done` for every extension of `b` that satisfies conds[i..].
  // Returns true to stop early when `done` returns true.
  bool conds(const Production& pr, const std::vector<Condition>& cs, std::size_t i, Bindings& b,
             Continuation done) {
    if (i == cs.size()) return done(b);
    const Condition& c = cs[i];
    switch (c.kind) {
      case Condition::Kind::Positive:
        return pattern(pr, c.pattern, 0, b,
                       [&](Bindings& nb) { return conds(pr, cs, i + 1, nb, done); });
      // (A pattern leaves the bindings as it found them.)
      case Condition::Kind::Negative: {
        bool found = pattern(pr, c.pattern, 0, b, [](Bindings&) { return true; });
        return found ? false : conds(pr, cs, i + 1, b, done);
      }
      case Condition::Kind::NegatedConjunction: {
        bool found = conds(pr, c.conjunction, 0, b, [](Bindings&) { return true; });
        return found ? false : conds(pr, cs, i + 1, b, done);
      }
    }
    return false;
  }

 private:
  // Calls `f` with each candidate for the attribute, in order, until it
  // returns true.
  template <typename F>
  bool each_item(const Pattern& pat, std::size_t obj, Index attr, F&& f) const {
    if (pat.type == kStateType) {
      const Attribute& a = p_.types[kStateType].attrs[attr];
      if (a.type.kind == TypeKind::Object) {
        for (std::size_t o = 0; o < wm_.objects.size(); ++o)
          if (wm_.objects[o].type == a.type.id && f(Item{o, nullptr})) return true;
      } else if (a.origin == AttrOrigin::Derived) {
        for (const Value& v : wm_.derived[attr])
          if (f(Item{kUnbound, &v})) return true;
      } else if (wm_.state[attr]) {
        return f(Item{kUnbound, &*wm_.state[attr]});
      }
      return false;
    }
    const WmObject& o = wm_.objects[obj];
    if (attr < o.attrs.size() && o.attrs[attr]) return f(Item{kUnbound, &*o.attrs[attr]});
    return false;
  }

  bool test(const ValueTest& t, const Item& it, Bindings& b) const {
    if (t.is_var) {
      Binding& v = b[t.var];
      if (t.binds && !v.bound()) {
        if (it.object != kUnbound) v.object = it.object;
        else v.value = *it.value;
        return true;
      }
      if (!v.bound()) return false;
      if (it.object != kUnbound || v.object != kUnbound) {
        bool same = it.object == v.object;
        if (t.rel == Rel::Eq) return same;
        if (t.rel == Rel::Ne) return !same;
        if (t.rel == Rel::SameType) return (it.object != kUnbound) == (v.object != kUnbound);
        return false;
      }
      return compare(*it.value, t.rel, shifted(*v.value, t.offset));
    }
    if (it.object != kUnbound) return false;
    return passes_constant(t, *it.value);
  }

  bool pattern(const Production& pr, const Pattern& pat, std::size_t ai, Bindings& b,
               Continuation done) {
    if (ai == pat.attrs.size()) return done(b);
    std::size_t obj = b[pat.id].object;
    if (pat.id == 0) obj = kStateObj;
    if (obj == kUnbound) return false;
    const AttrCondition& ac = pat.attrs[ai];
    if (ac.tests.size() > 64)  // (beyond the mask below: on a copy)
      return each_item(pat, obj, ac.attr, [&](const Item& it) {
        Bindings nb = b;
        for (const ValueTest& t : ac.tests)
          if (!test(t, it, nb)) return false;
        return pattern(pr, pat, ai + 1, nb, done);
      });
    // In place: the variables a test binds here are unbound again after.
    return each_item(pat, obj, ac.attr, [&](const Item& it) {
      std::uint64_t bound = 0;
      bool ok = true;
      for (std::size_t k = 0; k < ac.tests.size() && ok; ++k) {
        const ValueTest& t = ac.tests[k];
        const bool was = t.is_var && b[t.var].bound();
        ok = test(t, it, b);
        if (t.is_var && !was && b[t.var].bound()) bound |= std::uint64_t{1} << k;
      }
      const bool found = ok && pattern(pr, pat, ai + 1, b, done);
      for (std::size_t k = 0; k < ac.tests.size(); ++k)
        if ((bound >> k) & 1) b[ac.tests[k].var] = Binding{};
      return found;
    });
  }

  const Program& p_;
  const WorkingMemory& wm_;
};

bool for_each_instance(const Program& p, const Production& pr, const WorkingMemory& wm,
                       const std::function<bool(Bindings&)>& done) {
  Matcher m(p, wm);
  Bindings b(pr.vars.size());
  b[0].object = kStateObj;
  return m.conds(pr, pr.conditions, 0, b, [&](Bindings& x) { return done(x); });
}

}  // namespace

bool passes_constant(const ValueTest& t, const Value& v) {
  if (!t.disjuncts.empty()) {
    for (const Value& d : t.disjuncts)
      if (compare(v, Rel::Eq, d)) return true;
    return false;
  }
  return compare(v, t.rel, t.value);
}

bool compare(const Value& a, Rel rel, const Value& b) {
  if (rel == Rel::SameType) return a.kind == b.kind && a.dim == b.dim && a.enum_id == b.enum_id;
  if (a.kind != b.kind) return rel == Rel::Ne;
  int c = 0;
  switch (a.kind) {
    case TypeKind::Real: c = a.real < b.real ? -1 : a.real > b.real ? 1 : 0; break;
    case TypeKind::String: c = a.text < b.text ? -1 : a.text > b.text ? 1 : 0; break;
    default: c = a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0; break;
  }
  switch (rel) {
    case Rel::Eq: return c == 0;
    case Rel::Ne: return c != 0;
    case Rel::Lt: return c < 0;
    case Rel::Le: return c <= 0;
    case Rel::Gt: return c > 0;
    case Rel::Ge: return c >= 0;
    case Rel::SameType: return true;
  }
  return false;
}

std::vector<Index> rules_of(const Program& p) {
  std::vector<Index> rules;
  for (Index i = 0; i < p.productions.size(); ++i)
    if (p.productions[i].kind == Production::Kind::Rule) rules.push_back(i);
  return rules;
}

void elaborate(const Program& p, WorkingMemory& wm) { elaborate(p, rules_of(p), wm); }

void elaborate(const Program& p, const std::vector<Index>& rules, WorkingMemory& wm) {
  wm.derived.assign(p.types[kStateType].attrs.size(), {});
  if (rules.empty()) return;  // nothing is derived: every derived attribute stays empty
  for (int round = 0; round < 64; ++round) {
    std::vector<std::vector<Value>> next(wm.derived.size());
    for (Index r : rules) {
      const Production& pr = p.productions[r];
      for_each_instance(p, pr, wm, [&](Bindings& b) {
        for (const Action& a : pr.actions) {
          Value v = a.is_var ? b[a.var].value.value_or(Value{}) : a.value;
          auto& vals = next[a.target];
          if (std::find(vals.begin(), vals.end(), v) == vals.end()) vals.push_back(v);
        }
        return false;
      });
    }
    if (next == wm.derived) return;
    wm.derived = std::move(next);
  }
}

bool matches(const Program& p, Index prod, const WorkingMemory& wm) {
  return for_each_instance(p, p.productions[prod], wm, [](Bindings&) { return true; });
}

std::size_t count_instances(const Program& p, Index prod, const WorkingMemory& wm) {
  std::size_t n = 0;
  for_each_instance(p, p.productions[prod], wm, [&](Bindings&) {
    ++n;
    return false;
  });
  return n;
}

std::vector<std::vector<std::optional<Value>>> instance_values(const Program& p, Index prod,
                                                               const WorkingMemory& wm) {
  std::vector<std::vector<std::optional<Value>>> out;
  for_each_instance(p, p.productions[prod], wm, [&](Bindings& b) {
    std::vector<std::optional<Value>> vals;
    for (const Binding& x : b) vals.push_back(x.object == kUnbound ? x.value : std::nullopt);
    out.push_back(std::move(vals));
    return false;
  });
  return out;
}

std::vector<Index> proposed(const Program& p, const WorkingMemory& wm) {
  std::vector<Index> out;
  for (Index o : p.operators())
    if (matches(p, o, wm)) out.push_back(o);
  return out;
}

std::vector<bool> active_preferences(const Program& p, const WorkingMemory& wm) {
  std::vector<bool> out(p.preferences.size(), true);
  for (std::size_t i = 0; i < p.preferences.size(); ++i)
    if (p.preferences[i].when != kNone) out[i] = matches(p, p.preferences[i].when, wm);
  return out;
}

}  // namespace norm
