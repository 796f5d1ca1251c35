// Formula construction and the lowering of productions (continuation-passing:
// each pattern extends the bindings and hands them to the rest).
#include <fmt/format.h>

#include "compiler/analysis/formula.h"
#include "compiler/analysis/match.h"

namespace norm::analysis {
namespace {

std::shared_ptr<Node> make(Node::Kind k) {
  auto n = std::make_shared<Node>();
  n->kind = k;
  return n;
}

Rel negate_rel(Rel r) {
  switch (r) {
    case Rel::Eq: return Rel::Ne;
    case Rel::Ne: return Rel::Eq;
    case Rel::Lt: return Rel::Ge;
    case Rel::Le: return Rel::Gt;
    case Rel::Gt: return Rel::Le;
    case Rel::Ge: return Rel::Lt;
    case Rel::SameType: return Rel::SameType;
  }
  return r;
}

constexpr int kMaxDerivedDepth = 6;

}  // namespace

NodeP mk_true() {
  static NodeP t = make(Node::Kind::True);
  return t;
}
NodeP mk_false() {
  static NodeP f = make(Node::Kind::False);
  return f;
}
NodeP mk_atom(Atom a) {
  auto n = make(Node::Kind::Atom);
  n->atom = std::move(a);
  return n;
}
// The kids are filtered where they are (the vector is this call's own):
// an And or Or takes them without a second vector.
NodeP mk_and(std::vector<NodeP> kids) {
  std::size_t keep = 0;
  for (NodeP& k : kids) {
    if (k->kind == Node::Kind::False) return mk_false();
    if (k->kind == Node::Kind::True) continue;
    kids[keep++] = std::move(k);
  }
  kids.resize(keep);
  if (kids.empty()) return mk_true();
  if (kids.size() == 1) return kids[0];
  auto n = make(Node::Kind::And);
  n->kids = std::move(kids);
  return n;
}
NodeP mk_or(std::vector<NodeP> kids) {
  std::size_t keep = 0;
  for (NodeP& k : kids) {
    if (k->kind == Node::Kind::True) return mk_true();
    if (k->kind == Node::Kind::False) continue;
    kids[keep++] = std::move(k);
  }
  kids.resize(keep);
  if (kids.empty()) return mk_false();
  if (kids.size() == 1) return kids[0];
  auto n = make(Node::Kind::Or);
  n->kids = std::move(kids);
  return n;
}
NodeP mk_exists(Index type, std::function<NodeP(ObjId)> body) {
  auto n = make(Node::Kind::Exists);
  n->type = type;
  n->body = std::move(body);
  return n;
}
NodeP mk_forall(Index type, std::function<NodeP(ObjId)> body) {
  auto n = make(Node::Kind::Forall);
  n->type = type;
  n->body = std::move(body);
  return n;
}

NodeP negate(const NodeP& n) {
  switch (n->kind) {
    case Node::Kind::True: return mk_false();
    case Node::Kind::False: return mk_true();
    case Node::Kind::Atom: {
      Atom a = n->atom;
      switch (a.kind) {
        case Atom::Kind::Present: a.kind = Atom::Kind::Absent; break;
        case Atom::Kind::Absent: a.kind = Atom::Kind::Present; break;
        case Atom::Kind::In: a.kind = Atom::Kind::NotIn; break;
        case Atom::Kind::NotIn: a.kind = Atom::Kind::In; break;
        case Atom::Kind::Cmp:
        case Atom::Kind::CmpTerm: a.rel = negate_rel(a.rel); break;
      }
      // A value atom holds only of a present value, so its negation is
      // "absent, or present with the other value".
      if (a.kind != Atom::Kind::Present && a.kind != Atom::Kind::Absent) {
        Atom absent_a{Atom::Kind::Absent, a.a, {}, Rel::Eq, {}, {}};
        std::vector<NodeP> alts = {mk_atom(absent_a), mk_atom(a)};
        if (a.kind == Atom::Kind::CmpTerm) alts.push_back(mk_atom({Atom::Kind::Absent, a.b, {}, Rel::Eq, {}, {}}));
        return mk_or(std::move(alts));
      }
      return mk_atom(a);
    }
    case Node::Kind::And: {
      std::vector<NodeP> k;
      for (const NodeP& c : n->kids) k.push_back(negate(c));
      return mk_or(std::move(k));
    }
    case Node::Kind::Or: {
      std::vector<NodeP> k;
      for (const NodeP& c : n->kids) k.push_back(negate(c));
      return mk_and(std::move(k));
    }
    case Node::Kind::Exists: {
      auto body = n->body;
      return mk_forall(n->type, [body](ObjId x) { return negate(body(x)); });
    }
    case Node::Kind::Forall: {
      auto body = n->body;
      return mk_exists(n->type, [body](ObjId x) { return negate(body(x)); });
    }
  }
  return mk_false();
}

NodeP Lowering::instance(Index prod) const { return instance_of(p_.productions[prod]); }

NodeP Lowering::instance_of(const Production& pr) const {
  Bind b;
  b.obj.assign(pr.vars.size(), kStateObject);
  b.val.assign(pr.vars.size(), std::nullopt);
  return conds(pr, pr.conditions, 0, b, [](const Bind&) { return mk_true(); }, 0);
}

NodeP Lowering::conds(const Production& pr, const std::vector<Condition>& cs, std::size_t i,
                      const Bind& b, const K& k, int depth) const {
  if (i == cs.size()) return k(b);
  const Condition& c = cs[i];
  auto rest = [this, &pr, &cs, i, k, depth](const Bind& nb) { return conds(pr, cs, i + 1, nb, k, depth); };
  switch (c.kind) {
    case Condition::Kind::Positive: return pattern(pr, c.pattern, 0, b, rest, depth);
    case Condition::Kind::Negative: {
      NodeP sub = pattern(pr, c.pattern, 0, b, [](const Bind&) { return mk_true(); }, depth);
      return mk_and({negate(sub), rest(b)});
    }
    case Condition::Kind::NegatedConjunction: {
      NodeP sub = conds(pr, c.conjunction, 0, b, [](const Bind&) { return mk_true(); }, depth);
      return mk_and({negate(sub), rest(b)});
    }
  }
  return mk_false();
}

NodeP Lowering::value_tests(const Few<ValueTest>& tests, const ValRef& v, const Type& type,
                            Bind& b) const {
  std::vector<NodeP> out;
  bool numeric = type.kind == TypeKind::Real || type.kind == TypeKind::Int;
  // The constraint `v rel w + off` for a value or term w.
  auto relate = [&](Rel rel, const ValRef& w, double off = 0) -> NodeP {
    if (rel == Rel::SameType) return mk_true();  // both have the attribute's static type
    if (!v.is_term && !w.is_term) return compare(v.value, rel, shifted(w.value, off)) ? mk_true() : mk_false();
    if (v.is_term && w.is_term) {
      Atom a{Atom::Kind::CmpTerm, v.term, w.term, rel, {}, {}};
      a.offset = off;
      return mk_atom(std::move(a));
    }
    const ValRef& t = v.is_term ? v : w;
    // t rel c + off, or (c rel t + off  ==  t rel' c - off)
    const Value c = v.is_term ? shifted(w.value, off) : shifted(v.value, -off);
    Rel r = rel;
    if (!v.is_term) {  // c rel t  ==  t rel' c
      switch (rel) {
        case Rel::Lt: r = Rel::Gt; break;
        case Rel::Le: r = Rel::Ge; break;
        case Rel::Gt: r = Rel::Lt; break;
        case Rel::Ge: r = Rel::Le; break;
        default: break;
      }
    }
    if (!numeric && (r == Rel::Eq || r == Rel::Ne))
      return mk_atom({r == Rel::Eq ? Atom::Kind::In : Atom::Kind::NotIn, t.term, {}, Rel::Eq, {}, {c}});
    return mk_atom({Atom::Kind::Cmp, t.term, {}, r, c, {}});
  };
  for (const ValueTest& t : tests) {
    if (t.is_var) {
      if (t.binds && !b.val[t.var]) {
        b.val[t.var] = v;
        continue;
      }
      if (!b.val[t.var]) {
        unknowns.push_back("a variable compared before it is bound");
        return mk_false();
      }
      out.push_back(relate(t.rel, *b.val[t.var], t.offset));
      continue;
    }
    if (!t.disjuncts.empty()) {
      if (!numeric && v.is_term) {
        out.push_back(mk_atom({Atom::Kind::In, v.term, {}, Rel::Eq, {}, t.disjuncts}));
      } else {
        std::vector<NodeP> alts;
        for (const Value& d : t.disjuncts) alts.push_back(relate(Rel::Eq, ValRef{false, {}, d}));
        out.push_back(mk_or(std::move(alts)));
      }
      continue;
    }
    out.push_back(relate(t.rel, ValRef{false, {}, t.value}));
  }
  return mk_and(std::move(out));
}

NodeP Lowering::pattern(const Production& pr, const Pattern& pat, std::size_t ai, const Bind& b,
                        const K& k, int depth) const {
  if (ai == pat.attrs.size()) return k(b);
  const AttrCondition& ac = pat.attrs[ai];
  const Attribute& attr = p_.types[pat.type].attrs[ac.attr];
  ObjId obj = pat.id == 0 ? kStateObject : b.obj[pat.id];

  if (attr.type.kind == TypeKind::Object) {
    // An object-valued state attribute: one of the objects of that type.
    const ValueTest* binder = nullptr;
    for (const ValueTest& t : ac.tests)
      if (t.is_var && t.binds) binder = &t;
    auto check_rest = [&ac, binder](const Bind& nb, ObjId x) {
      for (const ValueTest& t : ac.tests) {
        if (&t == binder || !t.is_var) continue;
        bool same = nb.obj[t.var] == x;
        if (t.rel == Rel::Eq && !same) return false;
        if (t.rel == Rel::Ne && same) return false;
      }
      return true;
    };
    if (!binder) {
      // Every test refers to bound variables: the object is one of them.
      for (const ValueTest& t : ac.tests)
        if (t.is_var && t.rel == Rel::Eq) {
          ObjId x = b.obj[t.var];
          return check_rest(b, x) ? pattern(pr, pat, ai + 1, b, k, depth) : mk_false();
        }
      return mk_exists(attr.type.id, [this, &pr, &pat, ai, b, k, depth, check_rest](ObjId x) {
        return check_rest(b, x) ? pattern(pr, pat, ai + 1, b, k, depth) : mk_false();
      });
    }
    VarId var = binder->var;
    return mk_exists(attr.type.id, [this, &pr, &pat, ai, b, k, depth, check_rest, var](ObjId x) {
      Bind nb = b;
      nb.obj[var] = x;
      if (!check_rest(nb, x)) return mk_false();
      return pattern(pr, pat, ai + 1, nb, k, depth);
    });
  }
  if (attr.origin == AttrOrigin::Derived) return derived(pr, pat, ai, b, k, depth);

  Term term{obj, ac.attr};
  Bind nb = b;
  NodeP tests = value_tests(ac.tests, ValRef{true, term, {}}, attr.type, nb);
  std::vector<NodeP> parts;
  if (attr.may_be_absent()) parts.push_back(mk_atom({Atom::Kind::Present, term, {}, Rel::Eq, {}, {}}));
  parts.push_back(tests);
  parts.push_back(pattern(pr, pat, ai + 1, nb, k, depth));
  return mk_and(std::move(parts));
}

// A derived attribute holds a value when some rule instance writes it: the
// pattern becomes "some rule that writes this attribute has an instance
// whose written value passes the tests".
NodeP Lowering::derived(const Production& pr, const Pattern& pat, std::size_t ai, const Bind& b,
                        const K& k, int depth) const {
  const AttrCondition& ac = pat.attrs[ai];
  if (depth >= kMaxDerivedDepth) {
    unknowns.push_back(fmt::format("derived attribute ^{} depends on itself through rules",
                                   p_.types[kStateType].attrs[ac.attr].name));
    return mk_false();
  }
  const Attribute& attr = p_.types[kStateType].attrs[ac.attr];
  std::vector<NodeP> alts;
  for (const Production& rule : p_.productions) {
    if (rule.kind != Production::Kind::Rule) continue;
    for (const Action& act : rule.actions) {
      if (act.kind != Action::Kind::WriteDerived || act.target != ac.attr) continue;
      Bind rb;
      rb.obj.assign(rule.vars.size(), kStateObject);
      rb.val.assign(rule.vars.size(), std::nullopt);
      const Action* a = &act;
      alts.push_back(conds(
          rule, rule.conditions, 0, rb,
          [this, &pr, &pat, ai, b, k, depth, a, &attr, &ac](const Bind& done) {
            ValRef w;
            if (a->is_var) {
              if (!done.val[a->var]) return mk_false();
              w = *done.val[a->var];
            } else {
              w = ValRef{false, {}, a->value};
            }
            Bind nb = b;
            NodeP t = value_tests(ac.tests, w, attr.type, nb);
            return mk_and({t, pattern(pr, pat, ai + 1, nb, k, depth)});
          },
          depth + 1));
    }
  }
  return mk_or(std::move(alts));
}

}  // namespace norm::analysis
