// Program -> RETE network. See lower.h.
#include "compiler/rete/lower.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <string_view>
#include <unordered_map>

namespace norm {
namespace {

// One Soar condition: (id ^attr tests), its negation, or a negated
// conjunction of such.
struct Item {
  enum class Kind { Pos, Neg, Ncc } kind = Kind::Pos;
  VarId id = 0;
  Index type = kStateType;
  Index attr = 0;
  const Few<ValueTest>* tests = nullptr;
  Loc loc;
  std::vector<Item> sub;  // Ncc
};

void collect_binds(const Item& it, std::vector<VarId>& out) {
  if (it.tests)
    for (const ValueTest& t : *it.tests)
      if (t.is_var && t.binds) out.push_back(t.var);
  (void)0;  // an NCC's own bindings are local to it
}

// The variables an item needs bound before it: its id and the variables it
// compares with, less those it binds itself.
void collect_needs(const Item& it, std::vector<VarId>& out) {
  std::vector<VarId> own;
  collect_binds(it, own);
  auto need = [&](VarId v) {
    if (v != 0 && std::find(own.begin(), own.end(), v) == own.end()) out.push_back(v);
  };
  if (it.kind != Item::Kind::Ncc) {
    need(it.id);
    for (const ValueTest& t : *it.tests)
      if (t.is_var && !t.binds) need(t.var);
    return;
  }
  // Variables bound by one conjunct may be used by the others.
  std::vector<VarId> sub, local;
  for (const Item& s : it.sub) {
    collect_needs(s, sub);
    if (s.kind == Item::Kind::Pos) collect_binds(s, local);
  }
  for (VarId v : sub)
    if (std::find(local.begin(), local.end(), v) == local.end()) need(v);
}

template <class T>
void raw(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::vector<Item> flatten(const std::vector<Condition>& cs) {
  std::vector<Item> out;
  auto pos = [](const Pattern& pat, const AttrCondition& ac) {
    Item it;
    it.id = pat.id;
    it.type = pat.type;
    it.attr = ac.attr;
    it.tests = &ac.tests;
    it.loc = ac.loc.known() ? ac.loc : pat.loc;
    return it;
  };
  for (const Condition& c : cs) {
    switch (c.kind) {
      case Condition::Kind::Positive:
        for (const AttrCondition& ac : c.pattern.attrs) out.push_back(pos(c.pattern, ac));
        break;
      case Condition::Kind::Negative:
        if (c.pattern.attrs.size() == 1) {
          Item it = pos(c.pattern, c.pattern.attrs[0]);
          it.kind = Item::Kind::Neg;
          out.push_back(std::move(it));
        } else {
          Item it;
          it.kind = Item::Kind::Ncc;
          it.loc = c.loc;
          for (const AttrCondition& ac : c.pattern.attrs) it.sub.push_back(pos(c.pattern, ac));
          out.push_back(std::move(it));
        }
        break;
      case Condition::Kind::NegatedConjunction: {
        Item it;
        it.kind = Item::Kind::Ncc;
        it.loc = c.loc;
        it.sub = flatten(c.conjunction);
        out.push_back(std::move(it));
        break;
      }
    }
  }
  return out;
}

// The network's symbol table: the index of each distinct string in
// `symbols`. Open addressing over (hash, index) pairs that compare against
// the strings themselves, so each string is stored once and a probe reads
// 8 bytes: a large base has hundreds of thousands of symbols (a text and a
// place per condition), and a map of string keys made lowering slower per
// operator as the base grew.
class Symbols {
 public:
  explicit Symbols(std::vector<std::string>& symbols) : symbols_(symbols) { slots_.assign(1024, kEmpty); }

  std::uint32_t intern(std::string_view s) {
    std::size_t h = std::hash<std::string_view>{}(s);
    auto h32 = static_cast<std::uint32_t>(h >> 32) | 1u;  // never 0, so 0 marks an empty slot
    std::size_t mask = slots_.size() - 1;
    for (std::size_t i = home(h32) & mask;; i = (i + 1) & mask) {
      Slot& slot = slots_[i];
      if (slot.hash == 0) {
        slot = {h32, static_cast<std::uint32_t>(symbols_.size())};
        symbols_.emplace_back(s);
        if (2 * symbols_.size() > slots_.size()) grow();
        return static_cast<std::uint32_t>(symbols_.size() - 1);
      }
      if (slot.hash == h32 && symbols_[slot.index] == s) return slot.index;
    }
  }

 private:
  struct Slot {
    std::uint32_t hash, index;
  };
  static constexpr Slot kEmpty{0, 0};

  // A slot's first place follows from the hash it keeps (bits 33-63 of the
  // string's), so that growing the table reads the slots alone: re-hashing
  // the strings read hundreds of thousands of them from all over the heap.
  static std::size_t home(std::uint32_t h32) { return h32 >> 1; }

  void grow() {
    std::vector<Slot> old(2 * slots_.size(), kEmpty);
    old.swap(slots_);
    std::size_t mask = slots_.size() - 1;
    for (const Slot& o : old) {
      if (o.hash == 0) continue;
      std::size_t i = home(o.hash) & mask;
      while (slots_[i].hash != 0) i = (i + 1) & mask;
      slots_[i] = o;
    }
  }

  std::vector<std::string>& symbols_;
  std::vector<Slot> slots_;
};

class Lowerer {
 public:
  Lowerer(const Program& p, const SourceManager* sm, const LowerOptions& o) : p_(p), sm_(sm), o_(o) {}

  rt::Network run() {
    n_.module = p_.module;
    sym("");
    schema();
    rt::Node root;
    root.kind = rt::NodeKind::Root;
    n_.nodes.push_back(root);
    kids_.emplace_back();
    for (std::size_t i = 0; i < p_.productions.size(); ++i) production(static_cast<Index>(i));
    preferences();
    flatten_children();
    return std::move(n_);
  }

 private:
  std::uint32_t sym(std::string_view s) { return syms_.intern(s); }
  // "file:line:col", written into one buffer: a large base has a place
  // per condition, and formatting each one (with a copy of the path) was a
  // tenth of lowering.
  std::uint32_t loc(const Loc& l) {
    if (!l.known()) return rt::kNil;
    loc_text_ = sm_ && l.file < sm_->size() ? std::string_view(sm_->path(l.file)) : std::string_view("?");
    for (std::uint32_t n : {l.line, l.col}) {
      char digits[16];
      char* end = std::to_chars(digits, digits + sizeof digits, n).ptr;
      loc_text_ += ':';
      loc_text_.append(digits, end);
    }
    return sym(loc_text_);
  }
  static rt::VKind kind(TypeKind k) {
    switch (k) {
      case TypeKind::Bool: return rt::VKind::Bool;
      case TypeKind::Int: return rt::VKind::Int;
      case TypeKind::Real: return rt::VKind::Real;
      case TypeKind::Enum: return rt::VKind::Enum;
      case TypeKind::String: return rt::VKind::String;
      case TypeKind::Object: return rt::VKind::Object;
    }
    return rt::VKind::None;
  }
  rt::Val val(const Value& v) {
    switch (v.kind) {
      case TypeKind::Bool: return rt::Val::boolean(v.integer != 0);
      case TypeKind::Int: return rt::Val::int_(v.integer);
      case TypeKind::Real: return rt::Val::real_(v.real);
      case TypeKind::Enum: return rt::Val::enum_(v.enum_id, v.integer);
      case TypeKind::String: return rt::Val::string(sym(v.text));
      case TypeKind::Object: return rt::Val::none();
    }
    return rt::Val::none();
  }
  std::uint32_t slot(Index type, Index attr) const { return n_.types[type].first_slot + attr; }

  void schema() {
    for (const EnumType& e : p_.enums) {
      rt::Enum re;
      re.name = sym(e.name);
      re.first_value = static_cast<std::uint32_t>(n_.enum_values.size());
      re.n_values = static_cast<std::uint32_t>(e.values.size());
      for (const std::string& v : e.values) n_.enum_values.push_back(sym(v));
      n_.enums.push_back(re);
    }
    for (const ObjectType& t : p_.types) {
      rt::ObjType rt_type;
      rt_type.name = sym(t.name);
      rt_type.first_slot = static_cast<std::uint32_t>(n_.slots.size());
      rt_type.n_slots = static_cast<std::uint32_t>(t.attrs.size());
      for (const Attribute& a : t.attrs) {
        rt::Slot s;
        s.name = sym(a.name);
        s.type = static_cast<std::uint32_t>(n_.types.size());
        s.kind = kind(a.type.kind);
        s.dim = static_cast<rt::DimCode>(a.type.dim);
        s.ref = a.type.kind == TypeKind::Enum || a.type.kind == TypeKind::Object ? a.type.id : rt::kNil;
        s.origin = static_cast<rt::Origin>(a.origin);
        s.unique = a.unique;
        s.multiple = a.multiple;
        s.optional = a.optional;
        if (a.initial) {
          s.has_initial = true;
          s.initial = val(*a.initial);
        }
        n_.slots.push_back(s);
      }
      n_.types.push_back(rt_type);
    }
    for (std::uint32_t s = 0; s < n_.types[0].n_slots; ++s)
      if (n_.slots[s].kind == rt::VKind::Object) n_.types[n_.slots[s].ref].link = s;
    for (const Output& o : p_.outputs) {
      rt::Output ro;
      ro.name = sym(o.name);
      ro.kind = kind(o.type.kind);
      ro.dim = static_cast<rt::DimCode>(o.type.dim);
      ro.ref = o.type.kind == TypeKind::Enum ? o.type.id : rt::kNil;
      ro.value = val(o.default_value);
      n_.outputs.push_back(ro);
    }
    n_.tiers = p_.tiers;
  }

  // ---- conditions ----

  struct Scope {
    std::vector<std::uint32_t> depth;  // by variable; kNil: unbound
    std::vector<rt::Field> field;
  };

  std::string var_text(const Production& pr, VarId v) const {
    if (v == 0) return "state";
    const std::string& name = pr.vars[v].name;
    return name.empty() ? fmt::format("<*{}>", v) : "<" + name + ">";
  }
  std::string tests_text(const Production& pr, const Few<ValueTest>& ts) const {
    std::vector<std::string> parts;
    for (const ValueTest& t : ts) {
      std::string s = t.rel == Rel::Eq ? "" : std::string(rel_text(t.rel)) + " ";
      if (t.is_var) {
        s += var_text(pr, t.var) + p_.format_offset(pr.vars[t.var].type, t.offset);
      } else if (!t.disjuncts.empty()) {
        s += "<<";
        for (const Value& d : t.disjuncts) s += " " + p_.format(d);
        s += " >>";
      } else {
        s += p_.format(t.value);
      }
      parts.push_back(s);
    }
    if (parts.size() == 1) return parts[0];
    std::string out = "{";
    for (const std::string& s : parts) out += " " + s;
    return out + " }";
  }
  std::string item_text(const Production& pr, const Item& it) const {
    if (it.kind == Item::Kind::Ncc) {
      std::string out = "-{";
      for (const Item& s : it.sub) out += " " + item_text(pr, s);
      return out + " }";
    }
    std::string out = it.kind == Item::Kind::Neg ? "-(" : "(";
    out += var_text(pr, it.id) + " ^" + p_.types[it.type].attrs[it.attr].name;
    if (!it.tests->empty()) out += " " + tests_text(pr, *it.tests);
    return out + ")";
  }

  int score(const Item& it) const {
    if (it.kind != Item::Kind::Pos) return 1000;  // negations filter: as early as possible
    const Attribute& attr = p_.types[it.type].attrs[it.attr];
    // An equality on a unique attribute (^target true) keeps at most one
    // object: nothing is more selective.
    if (attr.unique)
      for (const ValueTest& t : *it.tests)
        if (!t.is_var && t.rel == Rel::Eq && t.disjuncts.empty() &&
            (t.value.kind != TypeKind::Bool || t.value.integer == 1))
          return 2000;
    int s = 0;
    for (const ValueTest& t : *it.tests) {
      if (!t.is_var) s += t.rel == Rel::Eq ? 6 : 4;
      else if (!t.binds) s += 2;
    }
    if (it.id != 0) s += 1;
    const Attribute& a = p_.types[it.type].attrs[it.attr];
    if (a.multiple) s -= 3;  // binds one of many objects: more tokens below
    return s;
  }

  // Whether `sc` binds every variable collect_needs lists for `it`. reorder
  // asks it of every pair of a production's items, so a plain item's case
  // makes no list: the lists were a third of the front end's allocations.
  bool feasible(const Item& it, const Scope& sc) const {
    if (it.kind == Item::Kind::Ncc) {
      std::vector<VarId> needs;
      collect_needs(it, needs);
      for (VarId v : needs)
        if (sc.depth[v] == rt::kNil) return false;
      return true;
    }
    auto bound = [&](VarId v) {
      if (v == 0 || sc.depth[v] != rt::kNil) return true;
      for (const ValueTest& t : *it.tests)
        if (t.is_var && t.binds && t.var == v) return true;  // it binds v itself
      return false;
    };
    if (!bound(it.id)) return false;
    for (const ValueTest& t : *it.tests)
      if (t.is_var && !t.binds && !bound(t.var)) return false;
    return true;
  }

  // An item that binds the object a unique equality then keeps one of
  // (`(state ^agent <a>)` before `(<a> ^target true)`) ranks just below
  // that equality: the pair goes before tests on the state, so a change of
  // the state (the topology) meets one token, not one per perceived person.
  int lookahead_score(const std::vector<Item>& items, std::size_t i, const Scope& sc) const {
    int s = score(items[i]);
    if (items[i].kind != Item::Kind::Pos) return s;
    std::vector<VarId> b;
    collect_binds(items[i], b);
    if (b.empty()) return s;
    Scope after = sc;
    for (VarId v : b) after.depth[v] = 1;
    for (std::size_t j = 0; j < items.size(); ++j)
      if (j != i && !feasible(items[j], sc) && feasible(items[j], after) && score(items[j]) >= 2000)
        return std::max(s, 1999);
    return s;
  }

  std::vector<Item> reorder(std::vector<Item> items, Scope sc) const {
    if (!o_.reorder) return items;
    std::vector<Item> out;
    while (!items.empty()) {
      std::size_t best = items.size();
      int best_score = 0;
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (!feasible(items[i], sc)) continue;
        int s = lookahead_score(items, i, sc);
        if (best == items.size() || s > best_score) best = i, best_score = s;
      }
      if (best == items.size()) best = 0;  // cannot happen for checked programs
      std::vector<VarId> b;
      collect_binds(items[best], b);
      if (items[best].kind == Item::Kind::Pos)
        for (VarId v : b) sc.depth[v] = 1;  // bound (its level does not matter here)
      if (items[best].kind == Item::Kind::Ncc) items[best].sub = reorder(std::move(items[best].sub), sc);
      out.push_back(std::move(items[best]));
      items.erase(items.begin() + static_cast<std::ptrdiff_t>(best));
    }
    return out;
  }

  std::uint32_t alpha(const Item& it) {
    std::uint32_t s = slot(it.type, it.attr);
    std::vector<std::pair<rt::Rel, std::vector<rt::Val>>> tests;
    for (const ValueTest& t : *it.tests) {
      if (t.is_var) continue;
      std::vector<rt::Val> vals;
      if (!t.disjuncts.empty())
        for (const Value& d : t.disjuncts) vals.push_back(val(d));
      else
        vals.push_back(val(t.value));
      tests.emplace_back(static_cast<rt::Rel>(t.rel), std::move(vals));
    }
    // The memory's key: its slot and tests as fixed-width bytes (one per
    // condition of the base, so not formatted as text).
    std::string& key = alpha_key_;
    key.clear();
    raw(key, s);
    for (const auto& [rel, vals] : tests) {
      raw(key, static_cast<std::uint8_t>(rel));
      raw(key, static_cast<std::uint32_t>(vals.size()));
      for (const rt::Val& v : vals) {
        raw(key, static_cast<std::uint8_t>(v.kind));
        raw(key, v.aux);
        raw(key, v.bits());
      }
    }
    auto found = alpha_index_.find(key);
    if (found != alpha_index_.end()) return found->second;
    rt::AlphaMem am;
    am.slot = s;
    am.first_test = static_cast<std::uint32_t>(n_.const_tests.size());
    for (const auto& [rel, vals] : tests) {
      rt::ConstTest ct;
      ct.rel = rel;
      ct.first = static_cast<std::uint32_t>(n_.values.size());
      ct.count = static_cast<std::uint32_t>(vals.size());
      for (const rt::Val& v : vals) n_.values.push_back(v);
      n_.const_tests.push_back(ct);
    }
    am.n_tests = static_cast<std::uint32_t>(tests.size());
    std::uint32_t id = static_cast<std::uint32_t>(n_.alpha.size());
    n_.alpha.push_back(am);
    alpha_index_.emplace(key, id);
    return id;
  }

  // The join tests of an item whose parent token is at level `p`; variables
  // the item binds are recorded in `bound_here`.
  std::vector<rt::JoinTest> join_tests(const Item& it, const Scope& sc, std::uint32_t p,
                                       std::vector<VarId>& bound_here) {
    std::vector<rt::JoinTest> out;
    auto at = [&](VarId v, rt::JoinTest t) {
      t.other = sc.field[v];
      t.levels_up = static_cast<std::uint16_t>(p - sc.depth[v]);
      out.push_back(t);
    };
    if (it.id != 0) at(it.id, {rt::Rel::Eq, rt::Field::Id, rt::Field::Value, 0});
    for (const ValueTest& t : *it.tests) {
      if (!t.is_var) continue;
      if (std::find(bound_here.begin(), bound_here.end(), t.var) != bound_here.end()) {
        out.push_back({static_cast<rt::Rel>(t.rel), rt::Field::Value, rt::Field::Value, rt::kSelf, t.offset});
      } else if (sc.depth[t.var] == rt::kNil) {
        bound_here.push_back(t.var);  // binds (first occurrence)
      } else {
        at(t.var, {static_cast<rt::Rel>(t.rel), rt::Field::Value, rt::Field::Value, 0, t.offset});
      }
    }
    return out;
  }

  std::uint32_t add_node(rt::Node nd) {
    std::uint32_t id = static_cast<std::uint32_t>(n_.nodes.size());
    if (nd.parent != rt::kNil) {
      const rt::Node& par = n_.nodes[nd.parent];
      if (rt::holds_tokens(nd.kind))
        nd.depth = (par.kind == rt::NodeKind::Join ? n_.nodes[par.parent].depth : par.depth) + 1;
      else
        nd.depth = par.depth;
      kids_[nd.parent].push_back(id);
    }
    n_.nodes.push_back(nd);
    kids_.emplace_back();
    return id;
  }

  bool same_tests(const rt::Node& nd, const std::vector<rt::JoinTest>& ts) const {
    if (nd.n_tests != ts.size()) return false;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const rt::JoinTest& a = n_.join_tests[nd.first_test + i];
      if (a.rel != ts[i].rel || a.field != ts[i].field || a.other != ts[i].other ||
          a.levels_up != ts[i].levels_up || a.offset != ts[i].offset)
        return false;
    }
    return true;
  }

  std::uint32_t shared_or_new(rt::NodeKind k, std::uint32_t parent, std::uint32_t amem,
                              const std::vector<rt::JoinTest>& ts) {
    if (o_.share)
      for (std::uint32_t c : kids_[parent]) {
        const rt::Node& nd = n_.nodes[c];
        if (nd.kind == k && nd.amem == amem && same_tests(nd, ts)) return c;
      }
    rt::Node nd;
    nd.kind = k;
    nd.parent = parent;
    nd.amem = amem;
    nd.first_test = static_cast<std::uint32_t>(n_.join_tests.size());
    nd.n_tests = static_cast<std::uint32_t>(ts.size());
    n_.join_tests.insert(n_.join_tests.end(), ts.begin(), ts.end());
    return add_node(nd);
  }

  std::uint32_t memory_below(std::uint32_t join) {
    if (o_.share)
      for (std::uint32_t c : kids_[join])
        if (n_.nodes[c].kind == rt::NodeKind::Memory) return c;
    rt::Node nd;
    nd.kind = rt::NodeKind::Memory;
    nd.parent = join;
    return add_node(nd);
  }

  struct Cursor {
    std::uint32_t node = 0;
    bool at_join = false;
  };

  // Builds the chain of `items` below `cur`. Positive conditions are
  // recorded in `conds` (text, token node) when `pr_conds` is set.
  Cursor chain(const Production& pr, const std::vector<Item>& items, Cursor cur, Scope& sc,
               std::vector<rt::CondInfo>* conds) {
    std::size_t pending = static_cast<std::size_t>(-1);  // a cond waiting for its token node
    for (const Item& it : items) {
      if (cur.at_join) {
        cur = {memory_below(cur.node), false};
        if (conds && pending != static_cast<std::size_t>(-1)) (*conds)[pending].node = cur.node;
        pending = static_cast<std::size_t>(-1);
      }
      std::uint32_t p = n_.nodes[cur.node].depth;
      rt::CondInfo ci;
      ci.text = sym(item_text(pr, it));
      ci.loc = loc(it.loc);
      if (it.kind == Item::Kind::Ncc) {
        Scope inner = sc;
        Cursor bottom = chain(pr, it.sub, cur, inner, nullptr);
        rt::Node partner;
        partner.kind = rt::NodeKind::NccPartner;
        partner.parent = bottom.node;
        std::uint32_t pid = add_node(partner);
        n_.nodes[pid].conjuncts = n_.nodes[pid].depth - p;
        rt::Node ncc;
        ncc.kind = rt::NodeKind::Ncc;
        ncc.parent = cur.node;
        ncc.partner = pid;
        std::uint32_t nid = add_node(ncc);
        n_.nodes[pid].partner = nid;
        cur = {nid, false};
        ci.node = nid;
        if (conds) conds->push_back(ci);
        continue;
      }
      std::vector<VarId> bound_here;
      std::vector<rt::JoinTest> ts = join_tests(it, sc, p, bound_here);
      std::uint32_t am = alpha(it);
      if (it.kind == Item::Kind::Neg) {
        cur = {shared_or_new(rt::NodeKind::Negative, cur.node, am, ts), false};
        ci.node = cur.node;
        if (conds) conds->push_back(ci);
        continue;  // its bindings are local
      }
      cur = {shared_or_new(rt::NodeKind::Join, cur.node, am, ts), true};
      for (VarId v : bound_here) {
        sc.depth[v] = p + 1;
        sc.field[v] = rt::Field::Value;
      }
      if (conds) {
        pending = conds->size();
        conds->push_back(ci);
      }
    }
    if (conds && pending != static_cast<std::size_t>(-1)) pending_cond_ = pending;
    else pending_cond_ = static_cast<std::size_t>(-1);
    return cur;
  }

  void production(Index pi) {
    const Production& pr = p_.productions[pi];
    rt::Production rp;
    rp.name = sym(pr.name);
    rp.kind = pr.kind == Production::Kind::Operator ? rt::ProdKind::Operator
              : pr.kind == Production::Kind::Rule   ? rt::ProdKind::Rule
                                                    : rt::ProdKind::PreferenceCondition;
    rp.tier = pr.tier;
    rp.loc = loc(pr.loc);
    rp.doc = pr.doc.empty() ? rt::kNil : sym(pr.doc);

    Scope sc;
    sc.depth.assign(pr.vars.size(), rt::kNil);
    sc.field.assign(pr.vars.size(), rt::Field::Value);
    std::vector<Item> items = reorder(flatten(pr.conditions), sc);
    std::vector<rt::CondInfo> conds;
    Cursor end = chain(pr, items, {0, false}, sc, &conds);
    std::size_t pending = pending_cond_;
    rt::Node pn;
    pn.kind = rt::NodeKind::Production;
    pn.parent = end.node;
    pn.production = static_cast<std::uint32_t>(n_.productions.size());
    rp.node = add_node(pn);
    if (pending != static_cast<std::size_t>(-1)) conds[pending].node = rp.node;

    rp.first_cond = static_cast<std::uint32_t>(n_.conds.size());
    rp.n_conds = static_cast<std::uint32_t>(conds.size());
    n_.conds.insert(n_.conds.end(), conds.begin(), conds.end());
    rp.first_var = static_cast<std::uint32_t>(n_.vars.size());
    rp.n_vars = static_cast<std::uint32_t>(pr.vars.size());
    for (std::size_t v = 0; v < pr.vars.size(); ++v) {
      rt::Var rv;
      rv.name = sym(v == 0 ? std::string("state") : pr.vars[v].name);
      rv.depth = v == 0 ? rt::kNil : sc.depth[v];
      rv.field = sc.field[v];
      n_.vars.push_back(rv);
    }
    rp.first_action = static_cast<std::uint32_t>(n_.actions.size());
    for (const Action& a : pr.actions) {
      rt::Action ra;
      ra.kind = static_cast<rt::ActionKind>(a.kind);
      ra.target = a.kind == Action::Kind::SetOutput ? a.target : slot(kStateType, a.target);
      ra.is_var = a.is_var;
      ra.var = a.is_var ? a.var : rt::kNil;
      if (!a.is_var) ra.value = val(a.value);
      n_.actions.push_back(ra);
    }
    rp.n_actions = static_cast<std::uint32_t>(pr.actions.size());
    if (pr.kind == Production::Kind::Operator) {
      op_number_.resize(pi + 1, rt::kNil);
      op_number_[pi] = static_cast<std::uint32_t>(n_.operators.size());
      n_.operators.push_back(static_cast<std::uint32_t>(n_.productions.size()));
    }
    n_.productions.push_back(rp);
  }

  void preferences() {
    for (const Preference& pf : p_.preferences) {
      rt::Preference rp;
      rp.kind = static_cast<rt::PrefKind>(pf.kind);
      rp.left = op_number_.at(pf.left);
      rp.right = pf.right == kNone ? rt::kNil : op_number_.at(pf.right);
      rp.weight = pf.weight;
      rp.when = pf.when;
      rp.loc = loc(pf.loc);
      n_.preferences.push_back(rp);
    }
    const Policies& po = p_.policies;
    n_.policies.tie = static_cast<rt::Policies::Tie>(po.tie);
    n_.policies.conflict = static_cast<rt::Policies::Conflict>(po.conflict);
    n_.policies.none_keep_previous = po.none_keep_previous;
    n_.policies.none_first_action = static_cast<std::uint32_t>(n_.actions.size());
    if (po.none_behavior != kNone) {
      n_.policies.none_behavior = true;
      for (const auto& [out, v] : p_.behaviors[po.none_behavior].settings) {
        rt::Action a;
        a.target = out;
        a.value = val(v);
        n_.actions.push_back(a);
      }
    }
    n_.policies.none_n_actions = static_cast<std::uint32_t>(n_.actions.size()) - n_.policies.none_first_action;
  }

  // Children in activation order: an NCC node after the rest of its
  // parent's children, so that its subnetwork has reported its results
  // (held by the partner) when the NCC token is made: a blocked token
  // never activates what is below it, not even for a moment.
  void flatten_children() {
    for (std::size_t i = 0; i < n_.nodes.size(); ++i) {
      std::vector<std::uint32_t>& ks = kids_[i];
      std::stable_partition(ks.begin(), ks.end(),
                            [&](std::uint32_t c) { return n_.nodes[c].kind != rt::NodeKind::Ncc; });
      n_.nodes[i].first_child = static_cast<std::uint32_t>(n_.children.size());
      n_.nodes[i].n_children = static_cast<std::uint32_t>(ks.size());
      n_.children.insert(n_.children.end(), ks.begin(), ks.end());
    }
  }

  const Program& p_;
  const SourceManager* sm_;
  LowerOptions o_;
  rt::Network n_;
  Symbols syms_{n_.symbols};
  std::unordered_map<std::string, std::uint32_t> alpha_index_;  // by key: the memory
  std::string alpha_key_;
  std::vector<std::vector<std::uint32_t>> kids_;
  std::vector<std::uint32_t> op_number_;  // by production: its number among the operators
  std::string loc_text_;
  std::size_t pending_cond_ = static_cast<std::size_t>(-1);
};

}  // namespace

rt::Network lower(const Program& p, const SourceManager* sm, const LowerOptions& opts) {
  return Lowerer(p, sm, opts).run();
}

}  // namespace norm
