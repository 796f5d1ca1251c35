// The search for a working memory that satisfies a set of formulas. For a
// given number of objects of each multiple input (smallest first), the
// quantifiers are expanded over those objects and the ground formula is
// solved as a finite-domain constraint problem: each attribute of each
// object is a variable, and the formula is evaluated three-valued on every
// partial assignment to prune. The value domains are exact: order and
// equality tests cannot tell a value from another in the same gap between
// constants, so a few points per gap stand for all values.
//
// How many objects are enough: a formula whose existentials are not under a
// universal (the ∃*∀* case) has a model with only the witnesses of the
// existentials one satisfying assignment uses, if it has one at all (the
// universal parts stay true on the smaller memory): the existentials of a
// conjunction add up, those of a disjunction's branches do not. So the
// search is complete up to that number; past `max_objects`, or with ∀∃
// alternation, it reports `capped`.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "compiler/analysis/formula.h"
#include "compiler/analysis/match.h"

namespace norm::analysis {
namespace {

// A set of domain positions: value i of a term's domain is bit i, and the
// bit after the last value stands for "absent".
struct Bits {
  // Up to 128 positions in place (every bool and enum domain, most real
  // ones): a search copies its domains at every split.
  class Words {
   public:
    void assign(std::size_t n, std::uint64_t x) {
      n_ = n;
      if (n > 2) heap_.assign(n, x);
      else heap_.clear();
      small_[0] = small_[1] = x;
    }
    std::size_t size() const { return n_; }
    std::uint64_t& operator[](std::size_t i) { return n_ > 2 ? heap_[i] : small_[i]; }
    std::uint64_t operator[](std::size_t i) const { return n_ > 2 ? heap_[i] : small_[i]; }

   private:
    std::size_t n_ = 0;
    std::uint64_t small_[2] = {0, 0};
    std::vector<std::uint64_t> heap_;
  };
  Words w;
  void resize(std::size_t n) { w.assign((n + 63) / 64, 0); }
  void set(std::size_t i) { w[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void set_first(std::size_t n) {  // positions 0..n-1
    for (std::size_t i = 0; i < n / 64; ++i) w[i] = ~std::uint64_t{0};
    if (n % 64) w[n / 64] |= (std::uint64_t{1} << (n % 64)) - 1;
  }
  bool test(std::size_t i) const { return (w[i >> 6] >> (i & 63)) & 1; }
  bool none() const {
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i]) return false;
    return true;
  }
  bool subset_of(const Bits& m) const {
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i] & ~m.w[i]) return false;
    return true;
  }
  bool intersects(const Bits& m) const {
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i] & m.w[i]) return true;
    return false;
  }
  // this &= m; true when something was removed.
  bool narrow(const Bits& m) {
    bool changed = false;
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::uint64_t x = w[i] & m.w[i];
      changed = changed || x != w[i];
      w[i] = x;
    }
    return changed;
  }
  template <typename F>
  bool each(F&& f) const {  // stops when f returns true
    for (std::size_t i = 0; i < w.size(); ++i)
      for (std::uint64_t x = w[i]; x; x &= x - 1)
        if (f(i * 64 + static_cast<std::size_t>(__builtin_ctzll(x)))) return true;
    return false;
  }
};

struct Slot {  // one term's value in a model
  bool present = true;
  Value value;
};

enum class Tv : std::uint8_t { False, True, Unknown };

// A hash table from a 64-bit key (a node's address, a term) to a value, by
// open addressing: a search fills a few dozen entries and clears them, and
// a node-based map allocated for each one.
template <typename V>
class FlatTable {
 public:
  void clear() {
    std::fill(used_.begin(), used_.end(), false);
    size_ = 0;
  }
  V* find(std::uint64_t key) {
    if (slots_.empty()) return nullptr;
    for (std::size_t i = home(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (!used_[i]) return nullptr;
      if (slots_[i].first == key) return &slots_[i].second;
    }
  }
  V& at(std::uint64_t key) { return *find(key); }  // (the key must be there)
  // The value for `key`, made from `init` when absent; true when made.
  std::pair<V*, bool> try_emplace(std::uint64_t key, V init) {
    if (V* v = find(key)) return {v, false};
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    while (used_[i]) i = (i + 1) & (slots_.size() - 1);
    used_[i] = true;
    slots_[i] = {key, std::move(init)};
    ++size_;
    return {&slots_[i].second, true};
  }

 private:
  std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1);
  }
  void grow() {
    std::vector<std::pair<std::uint64_t, V>> old;
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (used_[i]) old.push_back(std::move(slots_[i]));
    slots_.assign(std::max<std::size_t>(64, 2 * slots_.size()), {});
    used_.assign(slots_.size(), false);
    size_ = 0;
    for (auto& [k, v] : old) try_emplace(k, std::move(v));
  }
  std::vector<std::pair<std::uint64_t, V>> slots_;
  std::vector<bool> used_;
  std::size_t size_ = 0;
};

std::uint64_t key_of(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

}  // namespace

// A formula's expansion over one list of object types, with what the
// expansion did besides (the budget it took, the objects it may need, the
// alternations it found), which a hit replays.
// An atom's terms in one search (the second is the first's but for
// two-term comparisons) and its mask, once asked for (from the search's
// masks or the memo).
constexpr std::uint32_t kNoNumber = 0xffffffffu;
struct AtomInfo {
  std::size_t first = 0, second = 0;
  const Bits* mask = nullptr;
  std::uint32_t number = kNoNumber;  // in the cache's numbering, once known
};

struct SolveCache::Memo {
  // A search's tables, kept between the searches of one cache: made anew
  // for each, they were allocated and grown every time, and at 800
  // operators (tables of thousands of entries, beyond malloc's mmap
  // threshold) the page faults of that were a fifth of the analysis.
  FlatTable<AtomInfo> spare_atoms;
  FlatTable<std::size_t> spare_term_ids;

  // What it holds is of one program and one Domains: the first search's.
  const Program* program = nullptr;
  const Domains* constants = nullptr;
  std::vector<Index> rules;  // rules_of(*program), for each model's elaboration
  struct Expansion {
    NodeP ground;
    std::map<Index, int> need, inner;
    bool alternation = false;
    long cost = 0;
  };
  struct Formula {
    NodeP keep;  // alive as long as the cache
    // By the list of object types (a handful: one per number of agents);
    // a deque, so that an expansion stays where it is.
    std::deque<std::pair<std::vector<Index>, Expansion>> by_objects;
  };
  std::unordered_map<const Node*, Formula> formulas;
  std::map<std::vector<Index>, NodeP> uniqueness;
  std::map<std::tuple<int, int, Index, std::size_t>, std::vector<Value>> domains;
  // An atom's mask over one domain: by the atom's address, a short list
  // (one entry per domain it met, rarely more than two) in a deque, so a
  // mask stays where it is. A map keyed by the pair cost a node and a
  // hash of two pointers per mask; pairwise searches ask for hundreds of
  // thousands.
  struct Mask {
    const std::vector<Value>* domain;
    std::uint32_t next;  // the atom's next entry + 1, or 0
    Bits bits;
  };
  std::deque<Mask> masks;
  // Atoms met by the cache are numbered; mask_first[number] is the atom's
  // first entry + 1, or 0.
  FlatTable<std::uint32_t> atom_number;
  std::vector<std::uint32_t> mask_first;
  std::uint32_t number_of(const Node* atom) {
    auto [no, fresh] = atom_number.try_emplace(key_of(atom), static_cast<std::uint32_t>(mask_first.size()));
    if (fresh) mask_first.push_back(0);
    return *no;
  }
  // The distinct atoms of a cached expansion, in the order a walk meets
  // them, with what numbering them reads: every search over a pair of
  // operators indexes the atoms of both operators' expansions, and reading
  // these lists, contiguous, costs less than walking the trees (and their
  // nodes, spread over the heap) again.
  struct Listed {
    const Node* node;
    Term a, b;  // b == a unless the atom compares two terms
    bool compares;
    std::uint32_t number;
  };
  FlatTable<std::uint32_t> atom_list;  // by the expansion's address: its list + 1
  std::vector<std::vector<Listed>> atom_lists;
};

SolveCache::SolveCache() : memo(std::make_unique<Memo>()) {}
SolveCache::~SolveCache() = default;

namespace {

class Ground {
 public:
  // With `memo`, expansions, domains and masks are shared with the other
  // searches of the same cache.
  Ground(const Program& p, const Domains& d, SolveCache::Memo* memo) : p_(p), d_(d), memo_(memo) {
    for (const Attribute& a : p.types[kStateType].attrs)
      if (a.type.kind == TypeKind::Object) multiple_[a.type.id] = a.multiple;
    if (memo_) std::swap(atoms_, memo_->spare_atoms), std::swap(term_ids_, memo_->spare_term_ids);
  }
  ~Ground() {
    if (memo_) std::swap(atoms_, memo_->spare_atoms), std::swap(term_ids_, memo_->spare_term_ids);
  }
  Ground(const Ground&) = delete;
  Ground& operator=(const Ground&) = delete;

  std::vector<Index> multiple_types() const {
    std::vector<Index> out;
    for (const auto& [t, m] : multiple_)
      if (m) out.push_back(t);
    return out;
  }

  // Objects: the state, one per single input, then `counts[i]` of the i-th
  // multiple type.
  void set_objects(const std::vector<Index>& multi, const std::vector<int>& counts) {
    obj_type_.assign(1, kStateType);
    for (const auto& [t, m] : multiple_)
      if (!m) obj_type_.push_back(t);
    for (std::size_t i = 0; i < multi.size(); ++i)
      for (int k = 0; k < counts[i]; ++k) obj_type_.push_back(multi[i]);
  }

  // Objects of each multiple type a model may need (see `expand`).
  using Need = std::map<Index, int>;
  static void add_need(Need& to, const Need& from) {
    for (const auto& [t, k] : from) to[t] += k;
  }
  static void max_need(Need& to, const Need& from) {
    for (const auto& [t, k] : from) to[t] = std::max(to[t], k);
  }

  // Expands quantifiers over the current objects. Sets `need`, per type, to
  // the existential witnesses the formula outside any universal can ask for
  // at once: a conjunction needs its parts' together, a disjunction only its
  // neediest branch's, an existential one more than its body (so negations
  // over many agents, each an existential in its own branch, do not add
  // up); notes any ∀∃ alternation.
  NodeP expand(const NodeP& n, bool under_forall, Need& need) {
    if (!memo_ || under_forall) return expand_here(n, under_forall, need);
    auto f = memo_->formulas.find(n.get());
    if (f == memo_->formulas.end()) return expand_here(n, under_forall, need);
    auto& known = f->second.by_objects;
    auto it = std::find_if(known.begin(), known.end(),
                           [&](const auto& x) { return x.first == obj_type_; });
    const bool fresh = it == known.end();
    if (fresh) it = known.insert(known.end(), {obj_type_, {}});
    SolveCache::Memo::Expansion& e = it->second;
    if (fresh) {  // expand alone, then replay as a hit does
      const long budget0 = budget;
      const bool alternation0 = alternation;
      std::map<Index, int> inner0;
      inner0.swap(inner_existentials);
      alternation = false;
      e.ground = expand_here(n, false, e.need);
      e.inner = inner_existentials;
      e.alternation = alternation;
      e.cost = budget0 - budget;
      budget = budget0;
      alternation = alternation0;
      inner_existentials.swap(inner0);
    }
    budget -= e.cost;
    need = e.need;
    alternation = alternation || e.alternation;
    for (const auto& [t, k] : e.inner) inner_existentials[t] += k;
    if (fresh) list_atoms(e.ground.get());
    return e.ground;
  }

  // Uniqueness among the objects of each multiple type.
  NodeP uniqueness() {
    if (!memo_) return uniqueness_here();
    auto it = memo_->uniqueness.find(obj_type_);
    if (it == memo_->uniqueness.end()) {
      it = memo_->uniqueness.emplace(obj_type_, uniqueness_here()).first;
      list_atoms(it->second.get());
    }
    return it->second;
  }

  const std::vector<Index>& obj_type() const { return obj_type_; }
  std::map<Index, int> inner_existentials;
  bool alternation = false;
  // Branches the search may take before it gives up (reported as capped).
  long budget = 0;
  bool exhausted = false;

 private:
  NodeP expand_here(const NodeP& n, bool under_forall, Need& need) {
    --budget;
    need.clear();
    switch (n->kind) {
      case Node::Kind::True:
      case Node::Kind::False:
      case Node::Kind::Atom: return n;
      case Node::Kind::And:
      case Node::Kind::Or: {
        bool conj = n->kind == Node::Kind::And;
        std::vector<NodeP> kids;
        Need sub;
        for (const NodeP& k : n->kids) {
          kids.push_back(expand(k, under_forall, sub));
          conj ? add_need(need, sub) : max_need(need, sub);
        }
        return conj ? mk_and(std::move(kids)) : mk_or(std::move(kids));
      }
      case Node::Kind::Exists:
      case Node::Kind::Forall: {
        bool ex = n->kind == Node::Kind::Exists;
        // A single input has exactly one object: quantifying over it
        // neither creates objects nor ranges over many.
        auto link = multiple_.find(n->type);
        bool single = link == multiple_.end() || !link->second;
        if (ex && !single && under_forall) {
          alternation = true;
          ++inner_existentials[n->type];
        }
        std::vector<NodeP> kids;
        Need sub;
        for (ObjId x = 0; x < obj_type_.size(); ++x)
          if (obj_type_[x] == n->type) {
            kids.push_back(expand(n->body(x), under_forall || (!ex && !single), sub));
            ex ? max_need(need, sub) : add_need(need, sub);
          }
        if (ex && !single && !under_forall) ++need[n->type];
        return ex ? mk_or(std::move(kids)) : mk_and(std::move(kids));
      }
    }
    return n;
  }

  NodeP uniqueness_here() const {
    std::vector<NodeP> out;
    for (ObjId x = 0; x < obj_type_.size(); ++x)
      for (ObjId y = 0; y < x; ++y) {
        if (obj_type_[x] != obj_type_[y]) continue;
        const ObjectType& t = p_.types[obj_type_[x]];
        for (Index a = 0; a < t.attrs.size(); ++a) {
          if (!t.attrs[a].unique) continue;
          Term tx{x, a}, ty{y, a};
          std::vector<NodeP> alts = {mk_atom({Atom::Kind::Absent, tx, {}, Rel::Eq, {}, {}}),
                                     mk_atom({Atom::Kind::Absent, ty, {}, Rel::Eq, {}, {}})};
          if (t.attrs[a].type.kind == TypeKind::Bool) {
            Value yes;
            yes.kind = TypeKind::Bool;
            yes.integer = 1;
            alts.push_back(mk_atom({Atom::Kind::NotIn, tx, {}, Rel::Eq, {}, {yes}}));
            alts.push_back(mk_atom({Atom::Kind::NotIn, ty, {}, Rel::Eq, {}, {yes}}));
          } else {
            alts.push_back(mk_atom({Atom::Kind::CmpTerm, tx, ty, Rel::Ne, {}, {}}));
          }
          out.push_back(mk_or(std::move(alts)));
        }
      }
    return mk_and(std::move(out));
  }

 public:
  // Solves the ground formula; fills `model` on success. A DPLL-style
  // search: conjunctions narrow the terms' domains, disjunctions that are
  // already decided by the domains are dropped or reduced (unit
  // propagation), the others are split; comparisons between two terms are
  // solved last over the narrowed domains.
  bool solve(const NodeP& f, std::map<std::pair<ObjId, Index>, Slot>& model) {
    terms_.clear();
    atoms_.clear();
    term_ids_.clear();
    compared_.clear();
    index_atoms(f);
    compared_.resize(terms_.size(), false);
    std::size_t n = terms_.size();
    vals_.assign(n, nullptr);
    masks_.clear();
    Branch root;
    root.dom.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      // Points per gap: one, plus one for every term of the same kind that
      // is compared with another term (so any order among those fits).
      const Type& ti = type_of(terms_[i]);
      std::size_t same = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const Type& tt = type_of(terms_[j]);
        same += compared_[j] && tt.kind == ti.kind && tt.dim == ti.dim;
      }
      vals_[i] = &domain(ti, same + 1);
      std::size_t nv = vals_[i]->size();
      root.dom[i].resize(nv + 1);
      root.dom[i].set_first(nv);
      if (p_.types[obj_type_[terms_[i].obj]].attrs[terms_[i].attr].may_be_absent()) root.dom[i].set(nv);
    }
    root.pending.push_back(f);
    if (!search(root)) return false;
    model.clear();
    for (std::size_t i = 0; i < n; ++i) {
      Slot s;
      s.present = assign_[i] >= 0;
      if (s.present) s.value = exact_[i] ? *exact_[i] : (*vals_[i])[static_cast<std::size_t>(assign_[i])];
      model[{terms_[i].obj, terms_[i].attr}] = s;
    }
    return true;
  }

 private:
  static constexpr int kUnassigned = -2;

  const Type& type_of(const Term& t) const { return p_.types[obj_type_[t.obj]].attrs[t.attr].type; }

  // Terms are numbered in the order they are first met.
  std::size_t term_id(const Term& t) {
    auto key = (static_cast<std::uint64_t>(t.obj) << 32) | t.attr;
    auto [id, fresh] = term_ids_.try_emplace(key, terms_.size());
    if (fresh) terms_.push_back(t);
    return *id;
  }

  // Numbers the terms and atoms of a formula in the order a walk meets
  // them (the search's order follows it), reading a cached expansion's
  // list of atoms instead of its tree.
  void index_atoms(const NodeP& n) {
    if (n->kind == Node::Kind::Atom) return index_atom(n.get());
    if (memo_)
      if (const std::uint32_t* list = memo_->atom_list.find(key_of(n.get()))) {
        for (const SolveCache::Memo::Listed& x : memo_->atom_lists[*list - 1])
          index_atom(x.node, x.a, x.b, x.compares, x.number);
        return;
      }
    for (const NodeP& k : n->kids) index_atoms(k);
  }

  void index_atom(const Node* n) {
    bool cmp = n->atom.kind == Atom::Kind::CmpTerm;
    index_atom(n, n->atom.a, cmp ? n->atom.b : n->atom.a, cmp, kNoNumber);
  }

  void index_atom(const Node* n, const Term& ta, const Term& tb, bool compares, std::uint32_t number) {
    if (atoms_.find(key_of(n))) return;
    std::size_t a = term_id(ta);
    std::size_t b = compares ? term_id(tb) : a;
    compared_.resize(terms_.size(), false);
    if (compares) compared_[a] = compared_[b] = true;
    atoms_.try_emplace(key_of(n), AtomInfo{a, b, nullptr, number});
  }

  // Records the distinct atoms under a cached expansion, in walk order.
  void list_atoms(const Node* root) {
    if (root->kind == Node::Kind::Atom || memo_->atom_list.find(key_of(root))) return;
    std::vector<SolveCache::Memo::Listed> list;
    FlatTable<bool> seen;
    auto walk = [&](auto& self, const Node* n) -> void {
      if (n->kind != Node::Kind::Atom) {
        for (const NodeP& k : n->kids) self(self, k.get());
      } else if (seen.try_emplace(key_of(n), true).second) {
        bool cmp = n->atom.kind == Atom::Kind::CmpTerm;
        list.push_back({n, n->atom.a, cmp ? n->atom.b : n->atom.a, cmp, memo_->number_of(n)});
      }
    };
    walk(walk, root);
    memo_->atom_lists.push_back(std::move(list));
    memo_->atom_list.try_emplace(key_of(root), static_cast<std::uint32_t>(memo_->atom_lists.size()));
  }

  // Value position -> the value index (-1: absent).
  int value_at(std::size_t t, std::size_t bit) const {
    return bit >= vals_[t]->size() ? -1 : static_cast<int>(bit);
  }

  // The positions of a term's domain where a unary atom holds, once.
  const Bits& mask(const Node* n) {
    AtomInfo& info = atoms_.at(key_of(n));
    if (info.mask) return *info.mask;
    std::size_t t = info.first;
    if (memo_) {
      if (info.number == kNoNumber) info.number = memo_->number_of(n);
      std::uint32_t& head = memo_->mask_first[info.number];
      for (std::uint32_t e = head; e != 0; e = memo_->masks[e - 1].next)
        if (memo_->masks[e - 1].domain == vals_[t]) return *(info.mask = &memo_->masks[e - 1].bits);
      memo_->masks.push_back({vals_[t], head, mask_here(n, t)});
      head = static_cast<std::uint32_t>(memo_->masks.size());
      return *(info.mask = &memo_->masks.back().bits);
    }
    auto it = masks_.find(n);
    if (it == masks_.end()) it = masks_.emplace(n, mask_here(n, t)).first;
    return *(info.mask = &it->second);
  }

  Bits mask_here(const Node* n, std::size_t t) const {
    std::size_t nv = vals_[t]->size();
    Bits m;
    m.resize(nv + 1);
    for (std::size_t v = 0; v <= nv; ++v)
      if (holds(n->atom, t, value_at(t, v))) m.set(v);
    return m;
  }

  struct Branch {
    std::vector<Bits> dom;  // per term: the positions still possible
    std::vector<NodeP> pending;          // to process
    std::vector<NodeP> open;             // undecided disjunctions
    std::vector<const Node*> binary;     // comparisons between two terms
  };

  bool holds(const Atom& a, std::size_t t, int v) const {
    bool present = v >= 0;
    const Value* value = present ? &(*vals_[t])[static_cast<std::size_t>(v)] : nullptr;
    switch (a.kind) {
      case Atom::Kind::Present: return present;
      case Atom::Kind::Absent: return !present;
      case Atom::Kind::In:
      case Atom::Kind::NotIn: {
        if (!present) return false;
        bool in = false;
        for (const Value& x : a.values) in = in || compare(*value, Rel::Eq, x);
        return a.kind == Atom::Kind::In ? in : !in;
      }
      case Atom::Kind::Cmp: return present && compare(*value, a.rel, a.value);
      case Atom::Kind::CmpTerm: return true;
    }
    return true;
  }

  // What the domains already say about a formula.
  Tv status(const Branch& b, const NodeP& n) {
    switch (n->kind) {
      case Node::Kind::True: return Tv::True;
      case Node::Kind::False: return Tv::False;
      case Node::Kind::Atom: {
        // (plain variables: clang 14 cannot capture structured bindings)
        const AtomInfo& ids = atoms_.at(key_of(n.get()));
        const std::size_t ta = ids.first, tb = ids.second;
        if (n->atom.kind == Atom::Kind::CmpTerm) {
          // An offset moves the comparison off the domains' sample points:
          // only the bounds of the two domains may decide it here (the
          // exact solver in finish() does the rest).
          if (n->atom.offset != 0) return offset_status(b, ta, tb, n->atom);
          bool any = false, all = true;
          b.dom[ta].each([&](std::size_t bx) {
            int x = value_at(ta, bx);
            b.dom[tb].each([&](std::size_t by) {
              int y = value_at(tb, by);
              bool r = x >= 0 && y >= 0 &&
                       compare((*vals_[ta])[static_cast<std::size_t>(x)], n->atom.rel,
                               (*vals_[tb])[static_cast<std::size_t>(y)]);
              any = any || r;
              all = all && r;
              return false;
            });
            return false;
          });
          return all ? Tv::True : any ? Tv::Unknown : Tv::False;
        }
        const Bits& m = mask(n.get());
        if (b.dom[ta].subset_of(m)) return Tv::True;
        return b.dom[ta].intersects(m) ? Tv::Unknown : Tv::False;
      }
      case Node::Kind::And: {
        Tv r = Tv::True;
        for (const NodeP& k : n->kids) {
          Tv x = status(b, k);
          if (x == Tv::False) return Tv::False;
          if (x == Tv::Unknown) r = Tv::Unknown;
        }
        return r;
      }
      case Node::Kind::Or: {
        Tv r = Tv::False;
        for (const NodeP& k : n->kids) {
          Tv x = status(b, k);
          if (x == Tv::True) return Tv::True;
          if (x == Tv::Unknown) r = Tv::Unknown;
        }
        return r;
      }
      default: return Tv::Unknown;
    }
  }

  // Processes pending formulas and simplifies open disjunctions until
  // nothing changes. False: the branch is inconsistent.
  bool propagate(Branch& b) {
    for (bool changed = true; changed;) {
      changed = false;
      while (!b.pending.empty()) {
        NodeP n = std::move(b.pending.back());
        b.pending.pop_back();
        switch (n->kind) {
          case Node::Kind::True: break;
          case Node::Kind::False: return false;
          case Node::Kind::And:
            for (const NodeP& k : n->kids) b.pending.push_back(k);
            break;
          case Node::Kind::Or: b.open.push_back(std::move(n)); break;
          case Node::Kind::Atom: {
            if (n->atom.kind == Atom::Kind::CmpTerm) {
              b.binary.push_back(n.get());
              break;
            }
            std::size_t t = atoms_.at(key_of(n.get())).first;
            bool narrowed = b.dom[t].narrow(mask(n.get()));
            if (b.dom[t].none()) return false;
            changed = changed || narrowed;
            break;
          }
          default: return false;
        }
      }
      // Drop decided disjunctions; a disjunction with one live option is
      // that option.
      budget -= static_cast<long>(b.open.size());
      if (budget < 0) {
        exhausted = true;
        return false;
      }
      std::vector<NodeP> still;
      for (NodeP& o : b.open) {
        std::vector<NodeP> live;
        bool done = false;
        for (const NodeP& k : o->kids) {
          Tv x = status(b, k);
          if (x == Tv::True) {
            done = true;
            break;
          }
          if (x == Tv::Unknown) live.push_back(k);
        }
        if (done) continue;
        if (live.empty()) return false;
        if (live.size() == 1) {
          b.pending.push_back(live[0]);
          changed = true;
          continue;
        }
        if (live.size() < o->kids.size()) {
          still.push_back(mk_or(std::move(live)));
        } else {
          still.push_back(std::move(o));
        }
      }
      b.open = std::move(still);
      if (!b.pending.empty()) changed = true;
    }
    return true;
  }

  bool search(Branch b) {
    if (--budget < 0) {
      exhausted = true;
      return false;
    }
    if (!propagate(b)) return false;
    if (b.open.empty()) return finish(b);
    std::size_t best = 0;
    for (std::size_t i = 1; i < b.open.size(); ++i)
      if (b.open[i]->kids.size() < b.open[best]->kids.size()) best = i;
    NodeP o = b.open[best];
    b.open.erase(b.open.begin() + static_cast<std::ptrdiff_t>(best));
    for (const NodeP& k : o->kids) {
      Branch c = b;
      c.pending.push_back(k);
      if (search(std::move(c))) return true;
    }
    return false;
  }

  // Every disjunction is decided: assign values, searching only over the
  // terms that two-term comparisons tie together.
  bool finish(const Branch& b) {
    std::size_t n = terms_.size();
    assign_.assign(n, kUnassigned);
    exact_.assign(n, std::nullopt);
    // Terms tied to others by an offset comparison, with everything
    // compared with them, are solved exactly (difference constraints); the
    // rest by enumerating their domains.
    std::vector<std::size_t> group(n);
    for (std::size_t t = 0; t < n; ++t) group[t] = t;
    auto root = [&](std::size_t t) {
      while (group[t] != t) t = group[t] = group[group[t]];
      return t;
    };
    for (const Node* a : b.binary) {
      const AtomInfo& xy = atoms_.at(key_of(a));
      group[root(xy.first)] = root(xy.second);
    }
    std::vector<bool> exact_group(n, false);
    for (const Node* a : b.binary)
      if (a->atom.offset != 0) exact_group[root(atoms_.at(key_of(a)).first)] = true;
    std::map<std::size_t, std::vector<std::size_t>> exact_terms;
    std::map<std::size_t, std::vector<const Node*>> exact_atoms;
    std::vector<std::size_t> tied;
    for (const Node* a : b.binary) {
      const AtomInfo& xy = atoms_.at(key_of(a));
      const std::size_t x = xy.first, y = xy.second;
      std::size_t g = root(x);
      if (exact_group[g]) exact_atoms[g].push_back(a);
      for (std::size_t t : {x, y}) {
        std::vector<std::size_t>& list = exact_group[g] ? exact_terms[g] : tied;
        if (std::find(list.begin(), list.end(), t) == list.end()) list.push_back(t);
      }
    }
    for (const auto& [g, terms] : exact_terms)
      if (!solve_differences(b, terms, exact_atoms[g])) return false;
    for (std::size_t t = 0; t < n; ++t)
      if (assign_[t] == kUnassigned && std::find(tied.begin(), tied.end(), t) == tied.end()) {
        std::size_t first = 0;
        b.dom[t].each([&](std::size_t bit) {
          first = bit;
          return true;
        });
        assign_[t] = value_at(t, first);
      }
    return assign_tied(b, tied, 0);
  }

  bool assign_tied(const Branch& b, const std::vector<std::size_t>& tied, std::size_t i) {
    if (i == tied.size()) return true;
    std::size_t t = tied[i];
    // Only the comparisons whose other term is already assigned are checked
    // here: each comparison is checked once, when its later term is placed.
    std::vector<const Node*> here;
    for (const Node* a : b.binary) {
      auto ids = atoms_.at(key_of(a));
      if (ids.first != t && ids.second != t) continue;
      std::size_t other = ids.first == t ? ids.second : ids.first;
      // (a term compared with itself is checked as soon as it is placed)
      if (other == t || assign_[other] != kUnassigned) here.push_back(a);
    }
    bool found = b.dom[t].each([&](std::size_t bit) {
      if (--budget < 0) {
        exhausted = true;
        return true;  // stop; reported as not found below
      }
      int v = value_at(t, bit);
      assign_[t] = v;
      for (const Node* a : here) {
        auto ids = atoms_.at(key_of(a));
        int vx = assign_[ids.first], vy = assign_[ids.second];
        if (vx < 0 || vy < 0 ||
            !compare((*vals_[ids.first])[static_cast<std::size_t>(vx)], a->atom.rel,
                     (*vals_[ids.second])[static_cast<std::size_t>(vy)]))
          return false;
      }
      return assign_tied(b, tied, i + 1);
    });
    if (found && budget >= 0) return true;
    assign_[t] = kUnassigned;
    return false;
  }

  // ---- offset comparisons: difference constraints, solved exactly ----
  //
  // A term's narrowed domain is a union of runs of consecutive positions,
  // and a run stands for an interval of values (a constant for itself, a
  // point in a gap for the whole open gap: unary tests cannot tell the
  // points of one gap apart). For each choice of a run per term, the
  // comparisons `a rel b + c` and the runs' bounds are difference
  // constraints x_v - x_u <= c (or < c), which have a solution exactly when
  // their graph has no negative cycle (Bellman-Ford, with `<` as c minus an
  // infinitesimal; integers: `< c` is `<= c - 1`). `<>` is `<` or `>`.
  struct Interval {
    bool has_lo = false, lo_open = false, has_hi = false, hi_open = false;
    double lo = 0, hi = 0;
  };
  struct Edge {  // x_v - x_u <= c, or < c when strict
    std::size_t u, v;
    double c;
    int strict;
  };

  std::vector<double> constants_of(const Type& ty) const {
    std::vector<double> cs;
    if (ty.kind == TypeKind::Int)
      for (std::int64_t x : d_.ints) cs.push_back(static_cast<double>(x));
    else
      for (const Value& c : d_.reals[static_cast<int>(ty.dim)]) cs.push_back(c.real);
    return cs;
  }

  // The lower (or upper) bound of what position `bit` of term t stands for.
  void position_bound(std::size_t t, std::size_t bit, const std::vector<double>& cs, bool lower,
                      Interval& iv) const {
    const Value& v = (*vals_[t])[bit];
    double x = v.kind == TypeKind::Int ? static_cast<double>(v.integer) : v.real;
    auto it = std::lower_bound(cs.begin(), cs.end(), x);
    bool constant = it != cs.end() && *it == x;
    if (lower) {
      iv.has_lo = constant || it != cs.begin();
      iv.lo = constant ? x : iv.has_lo ? *(it - 1) : 0;
      iv.lo_open = !constant;
    } else {
      iv.has_hi = it != cs.end();
      iv.hi = iv.has_hi ? *it : 0;
      iv.hi_open = !constant;
    }
  }

  // The runs of term t's domain as intervals (absence is left out: every
  // term here is compared, and a comparison needs both values).
  std::vector<Interval> intervals(const Branch& b, std::size_t t) const {
    std::vector<Interval> out;
    std::vector<double> cs = constants_of(type_of(terms_[t]));
    std::size_t nv = vals_[t]->size();
    for (std::size_t i = 0; i < nv; ++i) {
      if (!b.dom[t].test(i)) continue;
      std::size_t j = i;
      while (j + 1 < nv && b.dom[t].test(j + 1)) ++j;
      Interval iv;
      position_bound(t, i, cs, true, iv);
      position_bound(t, j, cs, false, iv);
      out.push_back(iv);
      i = j;
    }
    return out;
  }

  // The interval that contains every value of term t's domain (absence
  // aside); false when no value is left.
  bool hull(const Branch& b, std::size_t t, Interval& iv) const {
    std::size_t nv = vals_[t]->size(), lo = nv, hi = 0;
    for (std::size_t i = 0; i < nv; ++i)
      if (b.dom[t].test(i)) lo = std::min(lo, i), hi = i;
    if (lo == nv) return false;
    std::vector<double> cs = constants_of(type_of(terms_[t]));
    position_bound(t, lo, cs, true, iv);
    position_bound(t, hi, cs, false, iv);
    return true;
  }

  // `a rel b + c` from the domains' bounds alone: True or False only when
  // the bounds settle it strictly (equal bounds are left Unknown).
  Tv offset_status(const Branch& b, std::size_t ta, std::size_t tb, const Atom& a) const {
    Interval x, y;
    if (!hull(b, ta, x) || !hull(b, tb, y)) return Tv::False;  // a value must be present
    const bool absent = b.dom[ta].test(vals_[ta]->size()) || b.dom[tb].test(vals_[tb]->size());
    const double inf = std::numeric_limits<double>::infinity();
    double xlo = x.has_lo ? x.lo : -inf, xhi = x.has_hi ? x.hi : inf;
    double ylo = (y.has_lo ? y.lo : -inf) + a.offset, yhi = (y.has_hi ? y.hi : inf) + a.offset;
    bool below = xhi < ylo, above = xlo > yhi;  // every x below every y + c, or above
    Tv r = Tv::Unknown;
    switch (a.rel) {
      case Rel::Lt:
      case Rel::Le: r = below ? Tv::True : above ? Tv::False : Tv::Unknown; break;
      case Rel::Gt:
      case Rel::Ge: r = above ? Tv::True : below ? Tv::False : Tv::Unknown; break;
      case Rel::Eq: r = below || above ? Tv::False : Tv::Unknown; break;
      case Rel::Ne: r = below || above ? Tv::True : Tv::Unknown; break;
      default: break;
    }
    return r == Tv::True && absent ? Tv::Unknown : r;
  }

  bool solve_differences(const Branch& b, const std::vector<std::size_t>& terms,
                         const std::vector<const Node*>& atoms) {
    std::vector<std::vector<Interval>> opts;
    for (std::size_t t : terms) {
      opts.push_back(intervals(b, t));
      if (opts.back().empty()) return false;
    }
    std::vector<const Node*> ne;
    for (const Node* a : atoms)
      if (a->atom.rel == Rel::Ne) ne.push_back(a);
    std::vector<std::size_t> pick(terms.size(), 0);
    for (;;) {
      for (std::uint64_t side = 0; side < (std::uint64_t{1} << std::min<std::size_t>(ne.size(), 20)); ++side) {
        if (--budget < 0) {
          exhausted = true;
          return false;
        }
        if (try_differences(terms, opts, pick, atoms, ne, side)) return true;
      }
      std::size_t k = 0;
      while (k < pick.size() && ++pick[k] == opts[k].size()) pick[k++] = 0;
      if (k == pick.size()) return false;
    }
  }

  bool try_differences(const std::vector<std::size_t>& terms, const std::vector<std::vector<Interval>>& opts,
                       const std::vector<std::size_t>& pick, const std::vector<const Node*>& atoms,
                       const std::vector<const Node*>& ne, std::uint64_t side) {
    const std::size_t m = terms.size();
    const Type ty = type_of(terms_[terms[0]]);
    const bool integer = ty.kind == TypeKind::Int;
    auto node = [&](std::size_t t) {
      return static_cast<std::size_t>(std::find(terms.begin(), terms.end(), t) - terms.begin()) + 1;
    };
    std::vector<Edge> edges;
    auto add = [&](std::size_t u, std::size_t v, double c, bool strict) {
      if (integer) c = strict ? std::ceil(c) - 1 : std::floor(c), strict = false;
      edges.push_back({u, v, c, strict ? 1 : 0});
    };
    for (std::size_t k = 0; k < m; ++k) {  // node 0 is zero
      const Interval& iv = opts[k][pick[k]];
      if (iv.has_hi) add(0, k + 1, iv.hi, iv.hi_open);
      if (iv.has_lo) add(k + 1, 0, -iv.lo, iv.lo_open);
    }
    for (const Node* a : atoms) {
      std::size_t x = node(atoms_.at(key_of(a)).first), y = node(atoms_.at(key_of(a)).second);
      double off = a->atom.offset;
      Rel r = a->atom.rel;
      if (r == Rel::Ne) {
        std::size_t i = static_cast<std::size_t>(std::find(ne.begin(), ne.end(), a) - ne.begin());
        r = i < 20 && ((side >> i) & 1) ? Rel::Gt : Rel::Lt;
      }
      if (r == Rel::Le || r == Rel::Lt || r == Rel::Eq) add(y, x, off, r == Rel::Lt);   // x - y <= off
      if (r == Rel::Ge || r == Rel::Gt || r == Rel::Eq) add(x, y, -off, r == Rel::Gt);  // y - x <= -off
    }
    // Shortest paths from a virtual source joined to every node by 0.
    std::vector<double> dc(m + 1, 0);
    std::vector<int> ds(m + 1, 0);
    auto tol = [](double a, double c) { return 1e-9 * (1 + std::fabs(a) + std::fabs(c)); };
    auto shorter = [&](double c1, int s1, double c2, int s2) {
      if (c1 < c2 - tol(c1, c2)) return true;
      if (c1 > c2 + tol(c1, c2)) return false;
      return s1 > s2;
    };
    bool settled = false;
    for (std::size_t it = 0; it <= m + 1 && !settled; ++it) {
      settled = true;
      for (const Edge& e : edges)
        if (shorter(dc[e.u] + e.c, ds[e.u] + e.strict, dc[e.v], ds[e.v])) {
          dc[e.v] = dc[e.u] + e.c;
          ds[e.v] = ds[e.u] + e.strict;
          settled = false;
        }
    }
    if (!settled) return false;  // a negative cycle: no solution with these runs
    double slack = 1;
    for (const Edge& e : edges) {
      double gap = dc[e.u] + e.c - dc[e.v];
      if (gap > tol(dc[e.u] + e.c, dc[e.v])) slack = std::min(slack, gap);
    }
    const double eps = integer ? 0 : slack / (2.0 * static_cast<double>(m + 2));
    std::vector<Value> vals(m);
    for (std::size_t k = 0; k < m; ++k) {
      double x = (dc[k + 1] - dc[0]) - static_cast<double>(ds[k + 1] - ds[0]) * eps;
      vals[k].kind = ty.kind;
      vals[k].dim = ty.dim;
      if (integer) vals[k].integer = std::llround(x);
      else vals[k].real = x;
    }
    // The numbers themselves must pass (rounding could break a strict
    // bound): if they do not, the search says it gave up rather than guess.
    for (const Node* a : atoms) {
      const Value& x = vals[node(atoms_.at(key_of(a)).first) - 1];
      const Value& y = vals[node(atoms_.at(key_of(a)).second) - 1];
      if (!compare(x, a->atom.rel, shifted(y, a->atom.offset))) {
        exhausted = true;
        budget = -1;
        return false;
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      const Interval& iv = opts[k][pick[k]];
      double x = integer ? static_cast<double>(vals[k].integer) : vals[k].real;
      if ((iv.has_lo && (iv.lo_open ? !(x > iv.lo) : !(x >= iv.lo))) ||
          (iv.has_hi && (iv.hi_open ? !(x < iv.hi) : !(x <= iv.hi)))) {
        exhausted = true;
        budget = -1;
        return false;
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      std::size_t t = terms[k];
      exact_[t] = vals[k];
      assign_[t] = 0;  // present (the value is exact_[t])
    }
    return true;
  }

  const std::vector<Value>& domain(const Type& t, std::size_t points) const {
    auto key = std::make_tuple(static_cast<int>(t.kind), static_cast<int>(t.dim), t.id, points);
    auto& store = memo_ ? memo_->domains : domains_;
    auto it = store.find(key);
    if (it == store.end()) it = store.emplace(key, value_domain(t, points)).first;
    return it->second;
  }

  std::vector<Value> value_domain(const Type& t, std::size_t points) const {
    std::vector<Value> out;
    auto real = [&](double x) {
      Value v;
      v.kind = TypeKind::Real;
      v.dim = t.dim;
      v.real = x;
      out.push_back(v);
    };
    switch (t.kind) {
      case TypeKind::Bool:
        for (int b = 0; b < 2; ++b) {
          Value v;
          v.kind = TypeKind::Bool;
          v.integer = b;
          out.push_back(v);
        }
        break;
      case TypeKind::Enum:
        for (std::size_t i = 0; i < p_.enums[t.id].values.size(); ++i) {
          Value v;
          v.kind = TypeKind::Enum;
          v.enum_id = t.id;
          v.integer = static_cast<std::int64_t>(i);
          out.push_back(v);
        }
        break;
      case TypeKind::String: {
        for (const std::string& s : d_.strings) {
          Value v;
          v.kind = TypeKind::String;
          v.text = s;
          out.push_back(v);
        }
        for (std::size_t i = 0; i < points; ++i) {
          Value v;
          v.kind = TypeKind::String;
          v.text = fmt::format("other-{}", i + 1);
          out.push_back(v);
        }
        break;
      }
      case TypeKind::Real: {
        const auto& cs = d_.reals[static_cast<int>(t.dim)];
        double step = 1.0;
        if (cs.empty()) {
          for (std::size_t i = 0; i < points; ++i) real(static_cast<double>(i));
          break;
        }
        for (std::size_t i = points; i > 0; --i) real(cs.front().real - step * static_cast<double>(i));
        for (std::size_t c = 0; c < cs.size(); ++c) {
          real(cs[c].real);
          if (c + 1 < cs.size()) {
            double a = cs[c].real, b = cs[c + 1].real;
            for (std::size_t i = 1; i <= points; ++i)
              real(a + (b - a) * static_cast<double>(i) / static_cast<double>(points + 1));
          }
        }
        for (std::size_t i = 1; i <= points; ++i) real(cs.back().real + step * static_cast<double>(i));
        break;
      }
      case TypeKind::Int: {
        std::set<std::int64_t> vals;
        auto n = static_cast<std::int64_t>(points);
        if (d_.ints.empty())
          for (std::int64_t i = 0; i < n; ++i) vals.insert(i);
        for (std::size_t c = 0; c < d_.ints.size(); ++c) {
          std::int64_t a = d_.ints[c];
          vals.insert(a);
          if (c == 0)
            for (std::int64_t i = 1; i <= n; ++i) vals.insert(a - i);
          std::int64_t hi = c + 1 < d_.ints.size() ? d_.ints[c + 1] : a + n + 1;
          for (std::int64_t i = 1; i <= n && a + i < hi; ++i) vals.insert(a + i);
        }
        for (std::int64_t x : vals) {
          Value v;
          v.kind = TypeKind::Int;
          v.integer = x;
          out.push_back(v);
        }
        break;
      }
      case TypeKind::Object: break;
    }
    return out;
  }

  const Program& p_;
  const Domains& d_;
  SolveCache::Memo* memo_;
  std::map<Index, bool> multiple_;
  std::vector<Index> obj_type_;
  std::vector<Term> terms_;
  FlatTable<AtomInfo> atoms_;                // by the atom's address
  FlatTable<std::size_t> term_ids_;          // (object, attribute) -> its term
  std::vector<const std::vector<Value>*> vals_;
  std::vector<int> assign_;
  std::vector<std::optional<Value>> exact_;  // finish(): values the difference solver chose
  std::vector<bool> compared_;
  std::map<const Node*, Bits> masks_;
  mutable std::map<std::tuple<int, int, Index, std::size_t>, std::vector<Value>> domains_;
};

// Every vector of counts with each entry in [0, max] and the given total.
void counts_with_total(std::size_t types, int total, int max, std::vector<int>& cur,
                       std::vector<std::vector<int>>& out) {
  if (cur.size() == types) {
    if (total == 0) out.push_back(cur);
    return;
  }
  for (int c = 0; c <= std::min(total, max); ++c) {
    cur.push_back(c);
    counts_with_total(types, total - c, max, cur, out);
    cur.pop_back();
  }
}

// ^previous-since is present exactly when ^previous is, and is at most ^time.
NodeP previous_axiom(const Program& p) {
  const ObjectType& st = p.types[kStateType];
  Term prev{kStateObject, st.find("previous")}, since{kStateObject, st.find("previous-since")},
      time{kStateObject, st.find("time")};
  return mk_or({mk_and({mk_atom({Atom::Kind::Absent, prev, {}, Rel::Eq, {}, {}}),
                        mk_atom({Atom::Kind::Absent, since, {}, Rel::Eq, {}, {}})}),
                mk_and({mk_atom({Atom::Kind::Present, prev, {}, Rel::Eq, {}, {}}),
                        mk_atom({Atom::Kind::CmpTerm, since, time, Rel::Le, {}, {}})})});
}

}  // namespace

Domains collect_domains(const Program& p) {
  Domains d;
  bool since_tested = false;
  std::set<std::int64_t> ints;
  std::set<std::string> strings;
  std::map<int, std::set<double>> reals;
  auto add = [&](const Value& v) {
    if (v.kind == TypeKind::Real) reals[static_cast<int>(v.dim)].insert(v.real);
    else if (v.kind == TypeKind::Int) ints.insert(v.integer);
    else if (v.kind == TypeKind::String) strings.insert(v.text);
  };
  std::function<void(const std::vector<Condition>&)> walk = [&](const std::vector<Condition>& cs) {
    for (const Condition& c : cs) {
      walk(c.conjunction);
      for (const AttrCondition& ac : c.pattern.attrs) {
        if (c.kind != Condition::Kind::NegatedConjunction && c.pattern.type == kStateType &&
            p.types[kStateType].attrs[ac.attr].origin == AttrOrigin::Builtin &&
            p.types[kStateType].attrs[ac.attr].name == "previous-since")
          since_tested = true;
        for (const ValueTest& t : ac.tests) {
          if (!t.is_var && t.disjuncts.empty()) add(t.value);
          for (const Value& v : t.disjuncts) add(v);
        }
      }
    }
  };
  for (const Production& pr : p.productions) {
    walk(pr.conditions);
    for (const Action& a : pr.actions)
      if (!a.is_var && pr.kind == Production::Kind::Rule) add(a.value);
  }
  for (const auto& [dim, vals] : reals)
    for (double x : vals) {
      Value v;
      v.kind = TypeKind::Real;
      v.dim = static_cast<Dim>(dim);
      v.real = x;
      d.reals[dim].push_back(v);
    }
  d.ints.assign(ints.begin(), ints.end());
  d.strings.assign(strings.begin(), strings.end());
  if (since_tested) d.previous_axiom = previous_axiom(p);
  return d;
}

namespace {

// The model as a working memory; attributes no formula constrains get a
// default value (they cannot change any outcome).
Model model_of(const Program& p, const std::vector<Index>& obj_type,
               const std::map<std::pair<ObjId, Index>, Slot>& found, const std::vector<Index>& rules) {
  Model m;
  m.wm = WorkingMemory::empty(p);
  std::map<ObjId, std::size_t> wm_index;
  for (ObjId x = 1; x < obj_type.size(); ++x) {
    wm_index[x] = m.wm.objects.size();
    WmObject o;
    o.type = obj_type[x];
    o.attrs.resize(p.types[o.type].attrs.size());
    m.wm.objects.push_back(std::move(o));
  }
  auto fill = [&](ObjId x, Index type, std::vector<std::optional<Value>>& attrs) {
    const ObjectType& t = p.types[type];
    for (Index a = 0; a < t.attrs.size(); ++a) {
      const Attribute& at = t.attrs[a];
      if (at.type.kind == TypeKind::Object || at.origin == AttrOrigin::Derived) continue;
      auto it = found.find({x, a});
      if (it != found.end()) {
        if (it->second.present) attrs[a] = it->second.value;
        continue;
      }
      if (at.initial) attrs[a] = *at.initial;
      else if (!at.may_be_absent()) {
        Value v;
        v.kind = at.type.kind;
        v.dim = at.type.dim;
        v.enum_id = at.type.kind == TypeKind::Enum ? at.type.id : kNone;
        attrs[a] = v;
      }
    }
  };
  fill(kStateObject, kStateType, m.wm.state);
  for (auto& [x, i] : wm_index) fill(x, obj_type[x], m.wm.objects[i].attrs);
  elaborate(p, rules, m.wm);
  return m;
}

}  // namespace

SolveResult solve(const Program& p, const Domains& d, const std::vector<NodeP>& formulas,
                  int max_objects, long& work, SolveCache* cache) {
  SolveResult r;
  SolveCache::Memo* memo = cache ? cache->memo.get() : nullptr;
  if (memo && !memo->program) {
    memo->program = &p;
    memo->constants = &d;
    memo->rules = rules_of(p);
  }
  if (memo && (memo->program != &p || memo->constants != &d)) memo = nullptr;  // another's cache
  if (memo) {
    // Made only when absent: a Formula holds a deque, which allocates even empty.
    auto keep = [&](const NodeP& f) {
      auto [it, fresh] = memo->formulas.try_emplace(f.get());
      if (fresh) it->second.keep = f;
    };
    for (const NodeP& f : formulas) keep(f);
    if (d.previous_axiom) keep(d.previous_axiom);
  }
  Ground g(p, d, memo);
  std::vector<Index> multi = g.multiple_types();
  NodeP all = mk_and(std::vector<NodeP>(formulas.begin(), formulas.end()));
  if (d.previous_axiom) all = mk_and({all, d.previous_axiom});

  // How many objects of each type the existentials can ask for (probe with
  // one object of each type).
  g.set_objects(multi, std::vector<int>(multi.size(), 1));
  Ground::Need needs;
  g.expand(all, false, needs);
  int need = 0, inner = 0;
  for (Index t : multi) {
    need = std::max(need, needs[t]);
    inner = std::max(inner, g.inner_existentials[t]);
  }
  bool alternation = g.alternation;
  // With alternation (an existential under a universal) no bound is known:
  // the search tries as many objects as all existentials together could
  // ask for, within max_objects, and says so when it finds nothing.
  int limit = std::min(alternation ? need + inner : need, max_objects);
  const long start = std::max<long>(1, std::min<long>(20000, work));
  g.budget = start;

  std::map<std::pair<ObjId, Index>, Slot> found;
  bool ok = false;
  for (int total = 0; total <= limit * static_cast<int>(multi.size()) && !ok; ++total) {
    std::vector<std::vector<int>> options;
    std::vector<int> cur;
    counts_with_total(multi.size(), total, limit, cur, options);
    for (const auto& counts : options) {
      g.set_objects(multi, counts);
      NodeP ground = mk_and({g.expand(all, false, needs), g.uniqueness()});
      if (g.budget < 0) {  // the expansion alone spent the budget
        g.exhausted = true;
        break;
      }
      if (ground->kind == Node::Kind::False) continue;
      if (g.solve(ground, found)) {
        ok = true;
        break;
      }
    }
  }
  work -= start - g.budget + 1;  // the steps this search took
  if (!ok) {
    r.capped = alternation || need > max_objects || g.exhausted;
    return r;
  }
  const std::vector<Index> own_rules = memo ? std::vector<Index>{} : rules_of(p);
  r.model = model_of(p, g.obj_type(), found, memo ? memo->rules : own_rules);
  return r;
}

}  // namespace norm::analysis
