// Doorenbos-style RETE over index-linked pools. See rete.h.
#include "runtime/rete.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "runtime/small_sort.h"

namespace norm::rt {

Rete::Rete(const Network& net, MatchListener* listener) : net_(net), listener_(listener) {
  node_state_.resize(net.nodes.size());
  partner_buffer_.resize(net.nodes.size());
  amem_state_.resize(net.alpha.size());
  slot_amems_.resize(net.slots.size());
  amem_nodes_.resize(net.alpha.size());
  for (std::uint32_t a = 0; a < net.alpha.size(); ++a) slot_amems_[net.alpha[a].slot].push_back(a);
  slot_tested_.resize(net.slots.size());
  for (std::size_t s = 0; s < net.slots.size(); ++s) slot_tested_[s] = slot_amems_[s].empty() ? 0 : 1;
  for (std::uint32_t n = 0; n < net.nodes.size(); ++n)
    if (net.nodes[n].kind == NodeKind::Join || net.nodes[n].kind == NodeKind::Negative)
      amem_nodes_[net.nodes[n].amem].push_back(n);
  for (auto& v : amem_nodes_) std::sort(v.begin(), v.end(), std::greater<>());
  amem_live_.resize(net.alpha.size());
  for (std::size_t a = 0; a < net.alpha.size(); ++a) amem_live_[a].reserve(amem_nodes_[a].size());
  live_dirty_.assign(net.alpha.size(), 1);
  by_id_.resize(net.alpha.size());
  id_test_.assign(net.nodes.size(), kNil);
  for (std::uint32_t n = 0; n < net.nodes.size(); ++n) {
    const Node& nd = net.nodes[n];
    if (nd.kind != NodeKind::Join && nd.kind != NodeKind::Negative) continue;
    if (net.slots[net.alpha[nd.amem].slot].type == 0) continue;  // state elements all have id 0
    for (std::uint32_t t = nd.first_test; t < nd.first_test + nd.n_tests; ++t) {
      const JoinTest& jt = net.join_tests[t];
      if (jt.rel == Rel::Eq && jt.field == Field::Id && jt.levels_up != kSelf && jt.other == Field::Value) {
        id_test_[n] = t;
        break;
      }
    }
  }
  build_hot_nodes();
  dependents_.resize(net.nodes.size());
  std::size_t widest = 0;
  for (std::uint32_t n = 0; n < net.nodes.size(); ++n) {
    if (net.nodes[n].kind == NodeKind::Join) dependents_[net.nodes[n].parent].push_back(n);
    if (net.nodes[n].kind == NodeKind::Negative) dependents_[n].push_back(n);
  }
  amem_of_input_.resize(net.alpha.size());
  for (std::size_t a = 0; a < net.alpha.size(); ++a) amem_of_input_[a] = net.slots[net.alpha[a].slot].type != 0;
  amem_indexed_.resize(net.alpha.size());
  for (std::size_t a = 0; a < net.alpha.size(); ++a)
    for (std::uint32_t n : amem_nodes_[a])
      if (id_test_[n] != kNil) amem_indexed_[a].push_back(n);  // amem_nodes_'s order: deepest first
  build_beta_classes();
  amem_indexed_cls_.resize(net.alpha.size());
  for (std::size_t a = 0; a < net.alpha.size(); ++a)
    for (std::uint32_t n : amem_indexed_[a]) amem_indexed_cls_[a].push_back(class_of_[n]);
  build_dirty_amems();
  for (const auto& v : amem_nodes_) widest = std::max(widest, v.size());
  snapshot_.reserve(widest);
  mine_.reserve(widest);
  root_token_ = new_token(0, kNil, kNil);
  find_value_reads();
  build_slot_index();
  build_real_bounds();
  build_flip_tables();
}

void Rete::build_real_bounds() {
  real_bounds_.assign(net_.alpha.size(), {});
  for (std::uint32_t a = 0; a < net_.alpha.size(); ++a) {
    const AlphaMem& am = net_.alpha[a];
    RealBounds b;
    b.lo = -std::numeric_limits<double>::infinity();
    b.hi = std::numeric_limits<double>::infinity();
    b.valid = am.n_tests > 0;
    for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests && b.valid; ++i) {
      const ConstTest& ct = net_.const_tests[i];
      const Val& c = net_.values[ct.first];
      if (ct.count != 1 || c.kind != VKind::Real || c.aux != 0 || ct.rel == Rel::Ne) {
        b.valid = false;
        break;
      }
      if (ct.rel == Rel::SameType) continue;
      bool lower = ct.rel == Rel::Eq || ct.rel == Rel::Gt || ct.rel == Rel::Ge;
      bool upper = ct.rel == Rel::Eq || ct.rel == Rel::Lt || ct.rel == Rel::Le;
      if (lower) {
        bool open = ct.rel == Rel::Gt;
        if (c.real > b.lo) b.lo = c.real, b.lo_open = open;
        else if (c.real == b.lo) b.lo_open = b.lo_open || open;
      }
      if (upper) {
        bool open = ct.rel == Rel::Lt;
        if (c.real < b.hi) b.hi = c.real, b.hi_open = open;
        else if (c.real == b.hi) b.hi_open = b.hi_open || open;
      }
    }
    real_bounds_[a] = b;
  }
}

void Rete::build_slot_index() {
  slot_index_.resize(net_.slots.size());
  cand_mark_.assign(net_.alpha.size(), 0);
  std::size_t widest = 0;
  for (std::uint32_t slot = 0; slot < net_.slots.size(); ++slot) {
    SlotIndex& ix = slot_index_[slot];
    for (std::uint32_t a : slot_amems_[slot]) {
      const AlphaMem& am = net_.alpha[a];
      bool always = false;
      for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests; ++i) {
        const ConstTest& ct = net_.const_tests[i];
        if (ct.rel == Rel::SameType) continue;  // a verdict on the kind: no change of value flips it
        for (std::uint32_t k = ct.first; k < ct.first + ct.count; ++k) {
          const Val& c = net_.values[k];
          bool ordered = ct.rel != Rel::Eq && ct.rel != Rel::Ne;
          if (c.kind == VKind::String && ordered) always = true;
          else if (c.kind == VKind::Real) ix.reals.push_back({c.real, a});
          else ix.ints.push_back({c.integer, a});
        }
      }
      if (always) ix.always.push_back(a);
    }
    std::sort(ix.reals.begin(), ix.reals.end());
    std::sort(ix.ints.begin(), ix.ints.end());
    widest = std::max(widest, slot_amems_[slot].size());
  }
  cands_.reserve(widest);
}

// Each table costs a test per class and memory when the agent is made: the
// tests of all tables together are bounded (kMaxFlipTests, a fraction of a
// second), so a network however large or hand-made cannot make that slow;
// an attribute beyond the bound keeps the index.
void Rete::build_flip_tables() {
  flip_.assign(net_.slots.size(), {});
  std::size_t budget = kMaxFlipTests;
  for (std::uint32_t slot = 0; slot < net_.slots.size(); ++slot)
    if (!slot_amems_[slot].empty() && !build_flip_table(slot, flip_[slot], budget)) flip_[slot] = {};
}

// The classes of a slot's kind and every memory's verdict on each, from one
// value of the class (the constant itself, or one strictly between two):
// verdict_tests, the interpreter's own tests, decides every bit.
bool Rete::build_flip_table(std::uint32_t slot, FlipTable& t, std::size_t& budget) const {
  const Slot& s = net_.slots[slot];
  t.kind = s.kind;
  t.aux = s.kind == VKind::Enum ? s.ref : 0;
  if (t.kind == VKind::None) return false;
  const std::vector<std::uint32_t>& amems = slot_amems_[slot];
  for (std::uint32_t a : amems) {
    const AlphaMem& am = net_.alpha[a];
    for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests; ++i) {
      const ConstTest& ct = net_.const_tests[i];
      if (ct.rel == Rel::SameType) continue;  // decided by the kind alone
      bool ordered = ct.rel != Rel::Eq && ct.rel != Rel::Ne;
      for (std::uint32_t k = ct.first; k < ct.first + ct.count; ++k) {
        const Val& c = net_.values[k];
        if (c.kind != t.kind || c.aux != t.aux) continue;  // another kind: the same verdict for all
        if (ordered && (c.kind == VKind::String || c.kind == VKind::Object)) return false;
        if (c.kind == VKind::Real) t.reals.push_back(c.real);
        else t.ints.push_back(c.integer);
      }
    }
  }
  std::sort(t.reals.begin(), t.reals.end());
  t.reals.erase(std::unique(t.reals.begin(), t.reals.end()), t.reals.end());  // -0 == 0: one constant
  std::sort(t.ints.begin(), t.ints.end());
  t.ints.erase(std::unique(t.ints.begin(), t.ints.end()), t.ints.end());
  std::size_t n = t.kind == VKind::Real ? t.reals.size() : t.ints.size();
  std::size_t classes = 2 * n + 1;
  t.words = static_cast<std::uint32_t>((amems.size() + 63) / 64);
  if (classes * t.words > kMaxFlipWords || classes * amems.size() > budget) return false;
  budget -= classes * amems.size();
  t.bits.assign(classes * t.words, 0);
  // A value of class c, or none when the class is empty (two adjacent
  // constants: no value of the kind lies between them).
  auto sample = [&](std::size_t c, Val& v) {
    v.kind = t.kind;
    v.aux = t.aux;
    std::size_t p = c / 2;
    if (t.kind == VKind::Real) {
      const double inf = std::numeric_limits<double>::infinity();
      if (c % 2) return v.real = t.reals[p], true;
      if (n == 0) return v.real = 0, true;
      if (p == 0) return v.real = std::nextafter(t.reals[0], -inf), std::isfinite(v.real);
      if (p == n) return v.real = std::nextafter(t.reals[n - 1], inf), std::isfinite(v.real);
      double lo = t.reals[p - 1], hi = t.reals[p], mid = lo / 2 + hi / 2;
      v.real = mid > lo && mid < hi ? mid : std::nextafter(lo, hi);
      return v.real < hi;
    }
    const std::int64_t top = std::numeric_limits<std::int64_t>::max();
    if (c % 2) return v.integer = t.ints[p], true;
    if (n == 0) return v.integer = 0, true;
    if (p == 0) return t.ints[0] != -top - 1 && (v.integer = t.ints[0] - 1, true);
    if (p == n) return t.ints[n - 1] != top && (v.integer = t.ints[n - 1] + 1, true);
    return t.ints[p - 1] + 1 < t.ints[p] && (v.integer = t.ints[p - 1] + 1, true);  // (no overflow: [p-1] < [p])
  };
  for (std::size_t c = 0; c < classes; ++c) {
    Val v;
    if (!sample(c, v)) continue;  // never a value's class: its bits are never read
    for (std::size_t i = 0; i < amems.size(); ++i)
      if (verdict_tests(amems[i], v)) t.bits[c * t.words + i / 64] |= std::uint64_t{1} << (i % 64);
  }
  return true;
}

namespace {

// Below the first constant: 0; on constant p: 2p + 1; just above it: 2p + 2.
// Values arrive in no order a predictor could learn, so nothing branches on
// the data: halving steps (a mask, not a jump) down to 16 constants, then a
// count of those below x, whose compares do not wait on one another (each
// halving step waits on the load before it).
template <class T>
std::uint32_t class_among(const std::vector<T>& cs, T x) {
  const T* first = cs.data();
  std::size_t len = cs.size();
  while (len > 16) {
    std::size_t half = len / 2;
    first += half & (std::size_t{0} - (first[half - 1] < x));
    len -= half;
  }
  std::size_t below = 0;
  for (std::size_t i = 0; i < len; ++i) below += first[i] < x;
  auto p = static_cast<std::uint32_t>(static_cast<std::size_t>(first - cs.data()) + below);  // the first not below x
  return 2 * p + (p < cs.size() && cs[p] == x);
}

}  // namespace

std::uint32_t Rete::flip_class(const FlipTable& t, const Val& v) {
  return t.kind == VKind::Real ? class_among(t.reals, v.real) : class_among(t.ints, v.integer);
}

// The memories whose verdict differs between the two classes, in slot order.
// (from kNil: w is new, in no memory yet.)
void Rete::flip_by_table(const FlipTable& t, std::uint32_t slot, WmeId w, std::uint32_t from, std::uint32_t to) {
  if (from == to) return;
  const std::uint64_t* was = from == kNil ? nullptr : &t.bits[std::size_t{from} * t.words];
  const std::uint64_t* now = &t.bits[std::size_t{to} * t.words];
  const std::uint32_t* amems = slot_amems_[slot].data();
  for (std::uint32_t i = 0; i < t.words; ++i)
    for (std::uint64_t x = (was ? was[i] : 0) ^ now[i]; x != 0; x &= x - 1) {
      int bit = std::countr_zero(x);
      std::uint32_t amem = amems[i * 64 + static_cast<std::uint32_t>(bit)];
      if (now[i] >> bit & 1) alpha_insert(amem, w);
      else alpha_drop(amem, w);
    }
}

// Calls f(memory) in memory order for every memory of `slot` whose verdict
// may differ between `from` and `to` (values of one kind).
template <class F>
void Rete::each_flip_candidate(std::uint32_t slot, const Val& from, const Val& to, F&& f) {
  if (++cand_stamp_ == 0) std::fill(cand_mark_.begin(), cand_mark_.end(), 0), cand_stamp_ = 1;
  cands_.clear();
  auto take = [&](std::uint32_t a) {
    if (cand_mark_[a] == cand_stamp_) return;
    cand_mark_[a] = cand_stamp_;
    cands_.push_back(a);
  };
  const SlotIndex& ix = slot_index_[slot];
  if (to.kind == VKind::Real) {
    double lo = std::min(from.real, to.real), hi = std::max(from.real, to.real);
    auto it = std::lower_bound(ix.reals.begin(), ix.reals.end(), lo, [](const auto& e, double x) { return e.first < x; });
    for (; it != ix.reals.end() && it->first <= hi; ++it) take(it->second);
  } else {
    std::int64_t lo = std::min(from.integer, to.integer), hi = std::max(from.integer, to.integer);
    auto it =
        std::lower_bound(ix.ints.begin(), ix.ints.end(), lo, [](const auto& e, std::int64_t x) { return e.first < x; });
    for (; it != ix.ints.end() && it->first <= hi; ++it) take(it->second);
  }
  for (std::uint32_t a : ix.always) take(a);
  sort_small(cands_);  // the order of the full scan: the same tokens, in the same order
  for (std::uint32_t a : cands_) f(a);
}

// A join's element is "read" when a test compares its value (its own tests,
// or a test below that reaches up to its level), or a production binds a
// variable to it. Found by walking up from each reader to the level it
// names.
void Rete::find_value_reads() {
  const Network& n = net_;
  slot_value_read_.assign(n.slots.size(), 0);
  auto mark_level = [&](std::uint32_t from, std::uint32_t depth) {
    for (std::uint32_t x = from; x != kNil; x = n.nodes[x].parent) {
      const Node& nd = n.nodes[x];
      if (!holds_tokens(nd.kind) || nd.depth != depth) continue;
      if (nd.parent != kNil && n.nodes[nd.parent].kind == NodeKind::Join)
        slot_value_read_[n.alpha[n.nodes[nd.parent].amem].slot] = 1;
      return;
    }
  };
  for (std::uint32_t i = 0; i < n.nodes.size(); ++i) {
    const Node& nd = n.nodes[i];
    if (nd.kind != NodeKind::Join && nd.kind != NodeKind::Negative) continue;
    std::uint32_t level = nd.kind == NodeKind::Join ? n.nodes[nd.parent].depth : nd.depth - 1;
    for (std::uint32_t t = nd.first_test; t < nd.first_test + nd.n_tests; ++t) {
      const JoinTest& jt = n.join_tests[t];
      if (jt.field == Field::Value || jt.levels_up == kSelf) slot_value_read_[n.alpha[nd.amem].slot] = 1;
      if (jt.levels_up != kSelf && jt.other == Field::Value && jt.levels_up <= level)
        mark_level(nd.parent, level - jt.levels_up);
    }
  }
  for (const Production& p : n.productions)
    for (std::uint32_t v = p.first_var; v < p.first_var + p.n_vars; ++v)
      if (n.vars[v].depth != kNil && n.vars[v].field == Field::Value) mark_level(p.node, n.vars[v].depth);
}

void Rete::build_hot_nodes() {
  hot_.assign(net_.nodes.size(), {});
  for (std::uint32_t n = 0; n < net_.nodes.size(); ++n) {
    const Node& nd = net_.nodes[n];
    HotNode& h = hot_[n];
    h.kind = nd.kind;
    h.amem = nd.amem;
    h.first_child = nd.first_child;
    h.n_children = nd.n_children;
    h.first_test = nd.first_test;
    h.n_tests = nd.n_tests;
    h.parent = nd.parent;
    h.id_test = id_test_[n];
    if (h.id_test != kNil) {
      h.id_levels = net_.join_tests[h.id_test].levels_up;
      h.id_other = net_.join_tests[h.id_test].other;
    }
  }
}

void Rete::start() { activate_children(0, root_token_); }

// The live lists are rebuilt lazily: a memory that empties or fills marks
// the alpha memories of its nodes, and the next element for one of them
// rebuilds its list (in the static deepest-first order).
void Rete::mark_dirty(std::uint32_t memory) {
  for (std::uint32_t a : dirty_amems_[memory]) live_dirty_[a] = 1;
}

// By token node: the alpha memories whose plain live lists hold one of the
// nodes whose memory it is (each once). With the beta index the indexed
// nodes are not in those lists (the objects' lists of classes stand for
// them), so a memory whose dependents are all indexed marks nothing.
void Rete::build_dirty_amems() {
  dirty_amems_.assign(net_.nodes.size(), {});
  for (std::uint32_t m = 0; m < net_.nodes.size(); ++m) {
    std::vector<std::uint32_t>& v = dirty_amems_[m];
    for (std::uint32_t n : dependents_[m])
      if (!(beta_index_ && id_test_[n] != kNil)) v.push_back(net_.nodes[n].amem);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    node_state_[m].marks = v.empty() ? 0 : 1;
  }
  // The nodes a live list is rebuilt from, with their memories, so that a
  // rebuild reads neither the node records nor the indexed nodes (an
  // environment value's memory has hundreds of indexed joins and one or
  // two plain ones).
  amem_scan_.assign(net_.alpha.size(), {});
  for (std::size_t a = 0; a < net_.alpha.size(); ++a)
    for (std::uint32_t n : amem_nodes_[a]) {
      if (beta_index_ && id_test_[n] != kNil) continue;
      const Node& nd = net_.nodes[n];
      amem_scan_[a].push_back({n, nd.kind == NodeKind::Join ? nd.parent : n});
    }
}

// ---- pools ----

namespace {
// A free record of a pool (a vector with a free list threaded through
// `link`), reset; the pool grows only when none is free.
template <class T>
std::uint32_t pool_take(std::vector<T>& pool, std::uint32_t& free, std::uint32_t T::*link) {
  std::uint32_t i;
  if (free != kNil) {
    i = free;
    free = pool[i].*link;
  } else {
    i = static_cast<std::uint32_t>(pool.size());
    pool.emplace_back();
  }
  pool[i] = T{};
  return i;
}
}  // namespace

TokenId Rete::new_token(std::uint32_t node, TokenId parent, WmeId w) {
  TokenId t = pool_take(tokens_, free_token_, &Token::next);
  Token& tk = tokens_[t];
  tk.parent = parent;
  tk.wme = w;
  tk.node = node;
  tk.kind = hot_[node].kind;  // the caller has just read it
  tk.live = true;
  NodeState& ns = node_state_[node];
  tk.next = ns.head;
  if (ns.head != kNil) tokens_[ns.head].prev = t;
  else ns.tail = t;
  ns.head = t;
  if (ns.count++ == 0 && ns.marks) mark_dirty(node);
  if (parent != kNil) {
    Token& p = tokens_[parent];
    tk.next_sib = p.first_child;
    if (p.first_child != kNil) tokens_[p.first_child].prev_sib = t;
    p.first_child = t;
  }
  if (w != kNil) {
    Wme& wm = wmes_[w];
    tk.wme_next = wm.tokens;
    if (wm.tokens != kNil) tokens_[wm.tokens].wme_prev = t;
    wm.tokens = t;
  }
  if (beta_index_)
    for (std::uint32_t k = ns.classes; k < ns.classes + ns.n_classes; ++k) beta_insert(class_ids_[k], t);
  ++live_tokens_;
  ++token_activity_;
  return t;
}

void Rete::set_beta_index(bool on) {
  beta_index_ = on;
  build_dirty_amems();
  std::fill(live_dirty_.begin(), live_dirty_.end(), 1);  // the plain lists take in or leave out the indexed nodes
}

void Rete::set_flip_tables(bool on) {
  if (on) build_flip_tables();
  else flip_.assign(net_.slots.size(), {});
  for (Wme& w : wmes_) w.cls = w.live ? class_in(w.slot, w.value) : kNil;
}

// The classes: one per (memory, where the binding is), in node order.
void Rete::build_beta_classes() {
  class_of_.assign(net_.nodes.size(), kNil);
  std::vector<std::vector<std::uint32_t>> mem_classes(net_.nodes.size());  // by token node
  for (std::uint32_t n = 0; n < net_.nodes.size(); ++n) {
    if (id_test_[n] == kNil) continue;
    const Node& nd = net_.nodes[n];
    const JoinTest& jt = net_.join_tests[id_test_[n]];
    BetaClass want;
    want.from_parent = nd.kind == NodeKind::Negative;
    const std::uint32_t memory = want.from_parent ? n : nd.parent;
    want.levels_up = jt.levels_up;
    want.other = jt.other;
    std::uint32_t c = kNil;
    for (std::uint32_t k : mem_classes[memory]) {
      const BetaClass& b = classes_[k];
      if (b.levels_up == want.levels_up && b.other == want.other && b.from_parent == want.from_parent) c = k;
    }
    if (c == kNil) {
      c = static_cast<std::uint32_t>(classes_.size());
      classes_.push_back(want);
      mem_classes[memory].push_back(c);
    }
    class_of_[n] = c;
    classes_[c].by_amem.push_back({nd.amem, n});
  }
  for (BetaClass& b : classes_) std::sort(b.by_amem.begin(), b.by_amem.end());
  class_ids_.clear();
  for (std::uint32_t m = 0; m < net_.nodes.size(); ++m) {
    node_state_[m].classes = static_cast<std::uint32_t>(class_ids_.size());
    node_state_[m].n_classes = static_cast<std::uint32_t>(mem_classes[m].size()) & 0x7FFFFFFFu;  // fewer than the nodes
    class_ids_.insert(class_ids_.end(), mem_classes[m].begin(), mem_classes[m].end());
  }
}

// Files token t under the object its class's binding holds. A token whose
// binding is not an object can join no element there (an element's id is
// always one) and is not filed.
void Rete::beta_insert(std::uint32_t c, TokenId t) {
  BetaClass& cls = classes_[c];
  TokenId from = cls.from_parent ? tokens_[t].parent : t;
  Val scratch;
  const Val* bound = field(from, cls.levels_up, cls.other, scratch);
  if (!bound || bound->kind != VKind::Object || bound->integer < 0 || bound->integer >= kNil) return;
  const auto key = static_cast<std::uint32_t>(bound->integer);
  std::uint32_t b = pool_take(beta_items_, free_beta_, &BetaItem::next);
  if (key >= cls.heads.size()) cls.heads.resize(key + 1, kNil);  // grows to the largest object id once
  const bool filled = cls.heads[key] == kNil;
  BetaItem& bi = beta_items_[b];
  bi.token = t, bi.cls = c, bi.key = key;
  bi.next = cls.heads[key];
  if (cls.heads[key] != kNil) beta_items_[cls.heads[key]].prev = b;
  cls.heads[key] = b;
  bi.tok_next = tokens_[t].beta;
  tokens_[t].beta = b;
  if (filled) {
    if (key >= obj_classes_.size()) obj_classes_.resize(key + 1);  // grows to the largest object id once
    ObjClasses& oc = obj_classes_[key];
    ++oc.count;
    if (oc.overflow) return;
    if (oc.classes.size() >= kObjListMax) {  // too many to list: count only, until none is left
      oc.overflow = true;
      oc.classes.clear();
      return;
    }
    if (key >= cls.place.size()) cls.place.resize(key + 1, kNil);
    cls.place[key] = static_cast<std::uint32_t>(oc.classes.size());
    oc.classes.push_back(c);
  }
}

void Rete::beta_unlink_all(TokenId t) {
  for (std::uint32_t b = tokens_[t].beta; b != kNil;) {
    BetaItem& bi = beta_items_[b];
    BetaClass& cls = classes_[bi.cls];
    std::uint32_t next = bi.tok_next;
    (bi.prev != kNil ? beta_items_[bi.prev].next : cls.heads[bi.key]) = bi.next;
    if (bi.next != kNil) beta_items_[bi.next].prev = bi.prev;
    if (cls.heads[bi.key] == kNil) {  // out of the object's classes: the last one takes its place
      ObjClasses& oc = obj_classes_[bi.key];
      --oc.count;
      if (oc.overflow) {
        oc.overflow = oc.count != 0;
      } else {
        const std::uint32_t at = cls.place[bi.key], last = oc.classes.back();
        oc.classes[at] = last;
        classes_[last].place[bi.key] = at;
        oc.classes.pop_back();
      }
    }
    bi.next = free_beta_;
    free_beta_ = b;
    b = next;
  }
  tokens_[t].beta = kNil;
}

// The entry of the first of the tokens node x scans that are filed under
// `object` (newest first, as its memory's own list), or kNil.
std::uint32_t Rete::beta_first(std::uint32_t x, std::uint32_t object) const {
  const std::vector<std::uint32_t>& heads = classes_[class_of_[x]].heads;
  return object < heads.size() ? heads[object] : kNil;
}

void Rete::free_token(TokenId t) {
  if (tokens_[t].beta != kNil) beta_unlink_all(t);
  Token& tk = tokens_[t];
  NodeState& ns = node_state_[tk.node];
  (tk.prev != kNil ? tokens_[tk.prev].next : ns.head) = tk.next;
  (tk.next != kNil ? tokens_[tk.next].prev : ns.tail) = tk.prev;
  if (--ns.count == 0 && ns.marks) mark_dirty(tk.node);
  if (tk.parent != kNil) {
    Token& p = tokens_[tk.parent];
    (tk.prev_sib != kNil ? tokens_[tk.prev_sib].next_sib : p.first_child) = tk.next_sib;
    if (tk.next_sib != kNil) tokens_[tk.next_sib].prev_sib = tk.prev_sib;
  }
  if (tk.wme != kNil) {
    Wme& wm = wmes_[tk.wme];
    (tk.wme_prev != kNil ? tokens_[tk.wme_prev].wme_next : wm.tokens) = tk.wme_next;
    if (tk.wme_next != kNil) tokens_[tk.wme_next].wme_prev = tk.wme_prev;
  }
  tk.live = false;
  tk.next = free_token_;
  free_token_ = t;
  --live_tokens_;
  ++token_activity_;
}

// ---- token removal ----

void Rete::delete_children(TokenId t) {
  // Owners (NCC tokens) first: once they are gone, the partner results
  // below them die without unblocking anything.
  for (TokenId c = tokens_[t].first_child; c != kNil;) {
    TokenId next = tokens_[c].next_sib;
    if (tokens_[c].kind == NodeKind::Ncc) delete_token(c);
    c = next;
  }
  while (tokens_[t].first_child != kNil) delete_token(tokens_[t].first_child);
}

void Rete::delete_token(TokenId t) {
  delete_children(t);
  switch (tokens_[t].kind) {
    case NodeKind::Production:
      listener_->on_match(net_.nodes[tokens_[t].node].production, t, false);
      break;
    case NodeKind::Negative:
      for (std::uint32_t r = tokens_[t].results; r != kNil;) {
        NegResult& nr = negs_[r];
        std::uint32_t next = nr.t_next;
        Wme& w = wmes_[nr.wme];
        (nr.w_prev != kNil ? negs_[nr.w_prev].w_next : w.negs) = nr.w_next;
        if (nr.w_next != kNil) negs_[nr.w_next].w_prev = nr.w_prev;
        nr.t_next = free_neg_;
        free_neg_ = r;
        r = next;
      }
      break;
    case NodeKind::Ncc:
      for (TokenId r = tokens_[t].results; r != kNil;) {
        TokenId next = tokens_[r].res_next;
        tokens_[r].owner = kNil;
        tokens_[r].res_prev = tokens_[r].res_next = kNil;
        r = next;
      }
      break;
    case NodeKind::NccPartner: {
      Token& r = tokens_[t];
      if (r.owner != kNil) {
        Token& o = tokens_[r.owner];
        (r.res_prev != kNil ? tokens_[r.res_prev].res_next : o.results) = r.res_next;
        if (r.res_next != kNil) tokens_[r.res_next].res_prev = r.res_prev;
        TokenId owner = r.owner;
        r.owner = kNil;
        if (--o.n_results == 0) activate_children(o.node, owner);
      } else {
        auto& buf = partner_buffer_[r.node];
        buf.erase(std::remove(buf.begin(), buf.end(), t), buf.end());
      }
      break;
    }
    default: break;
  }
  free_token(t);
}

// ---- tests ----

TokenId Rete::ancestor(TokenId t, std::uint32_t levels) const {
  while (levels-- > 0 && t != kNil) t = tokens_[t].parent;
  return t;
}

const Val* Rete::field(TokenId t, std::uint16_t levels_up, Field f, Val& scratch) const {
  TokenId a = ancestor(t, levels_up);
  if (a == kNil || tokens_[a].wme == kNil) return nullptr;
  const Wme& w = wmes_[tokens_[a].wme];
  if (f == Field::Value) return &w.value;
  scratch = Val::object(w.id);
  return &scratch;
}

bool Rete::join_passes(std::uint32_t node, TokenId parent, WmeId wid) const {
  if (join_code_ && join_code_[node]) {
    std::uint8_t r = join_code_[node](wmes_.data(), tokens_.data(), parent, wid);
    if (r != 2) return r != 0;
  }
  const HotNode& nd = hot_[node];
  const Wme& w = wmes_[wid];
  for (std::uint32_t i = nd.first_test; i < nd.first_test + nd.n_tests; ++i) {
    const JoinTest& jt = net_.join_tests[i];
    Val own_id, other_id;
    const Val* lhs = &w.value;
    if (jt.field == Field::Id) {
      own_id = Val::object(w.id);
      lhs = &own_id;
    }
    const Val* rhs = jt.levels_up == kSelf ? &w.value : field(parent, jt.levels_up, jt.other, other_id);
    if (!rhs) return false;
    Val moved;
    if (jt.offset != 0 && (rhs->kind == VKind::Real || rhs->kind == VKind::Int)) {
      moved = *rhs;
      if (moved.kind == VKind::Real) moved.real += jt.offset;
      else moved.integer += static_cast<std::int64_t>(jt.offset);
      rhs = &moved;
    }
    if (!compare(*lhs, jt.rel, *rhs, order_, order_ctx_)) return false;
  }
  return true;
}

bool Rete::alpha_passes(std::uint32_t amem, const Val& v) const {
  ++alpha_tests_;
  return verdict(amem, v);
}

inline bool Rete::verdict(std::uint32_t amem, const Val& v) const {
  if (alpha_code_ && alpha_code_[amem]) return alpha_code_[amem](&v);
  if (v.kind == VKind::Real && v.aux == 0) {
    const RealBounds& b = real_bounds_[amem];
    if (b.valid)
      return (b.lo_open ? v.real > b.lo : v.real >= b.lo) && (b.hi_open ? v.real < b.hi : v.real <= b.hi);
  }
  return verdict_tests(amem, v);
}

bool Rete::verdict_tests(std::uint32_t amem, const Val& v) const {
  const AlphaMem& am = net_.alpha[amem];
  for (std::uint32_t i = am.first_test; i < am.first_test + am.n_tests; ++i) {
    const ConstTest& ct = net_.const_tests[i];
    if (ct.count == 1) {
      if (!compare(v, ct.rel, net_.values[ct.first], order_, order_ctx_)) return false;
      continue;
    }
    bool any = false;
    for (std::uint32_t k = ct.first; k < ct.first + ct.count && !any; ++k)
      any = compare(v, Rel::Eq, net_.values[k], order_, order_ctx_);
    if (!any) return false;
  }
  return true;
}

std::uint32_t Rete::passing_count(std::uint32_t node) const {
  NodeKind k = net_.nodes[node].kind;
  if (k != NodeKind::Negative && k != NodeKind::Ncc) return node_state_[node].count;
  std::uint32_t n = 0;
  for (TokenId t = node_state_[node].head; t != kNil; t = tokens_[t].next) n += tokens_[t].n_results == 0;
  return n;
}

// ---- activation ----

// A token node receives (parent token, element) from a join, or (parent
// token, none) from the token node above it.
void Rete::left_activate(std::uint32_t node, TokenId parent, WmeId w) {
  const Node& nd = net_.nodes[node];  // read below only for productions and NCCs
  switch (hot_[node].kind) {
    case NodeKind::Memory: {
      TokenId t = new_token(node, parent, w);
      activate_children(node, t);
      break;
    }
    case NodeKind::Production: {
      TokenId t = new_token(node, parent, w);
      listener_->on_match(nd.production, t, true);
      break;
    }
    case NodeKind::NccPartner: {
      TokenId r = new_token(node, parent, w);
      partner_result(node, r);
      break;
    }
    case NodeKind::Negative: {
      TokenId t = new_token(node, parent, kNil);
      for_each_match(node, parent, [&](WmeId blocker) { add_neg_result(t, blocker); });
      if (tokens_[t].n_results == 0) activate_children(node, t);
      break;
    }
    case NodeKind::Ncc: {
      TokenId t = new_token(node, parent, kNil);
      // The subnetwork ran first: collect its results for this token.
      auto& buf = partner_buffer_[nd.partner];
      for (std::size_t i = 0; i < buf.size();) {
        TokenId r = buf[i];
        std::uint32_t conj = net_.nodes[nd.partner].conjuncts;
        if (ancestor(r, conj) == parent) {
          Token& rt = tokens_[r];
          rt.owner = t;
          rt.res_next = tokens_[t].results;
          if (tokens_[t].results != kNil) tokens_[tokens_[t].results].res_prev = r;
          tokens_[t].results = r;
          ++tokens_[t].n_results;
          buf[i] = buf.back();
          buf.pop_back();
        } else {
          ++i;
        }
      }
      if (tokens_[t].n_results == 0) activate_children(node, t);
      break;
    }
    case NodeKind::Root:
    case NodeKind::Join: break;
  }
}

void Rete::activate_children(std::uint32_t node, TokenId tok) {
  const HotNode& nd = hot_[node];
  Bound bound;  // the children read the same token: each binding is found once
  for (std::uint32_t c = nd.first_child; c < nd.first_child + nd.n_children; ++c)
    child_activate(net_.children[c], tok, bound);
}

// A token node's child gets a new token. A join whose alpha memory is
// empty can make nothing, and is passed over at the cost of its count
// (what left unlinking buys, without the lists).
void Rete::child_activate(std::uint32_t child, TokenId tok, Bound& bound) {
  const HotNode& nd = hot_[child];
  if (nd.kind != NodeKind::Join) {
    left_activate(child, tok, kNil);
    return;
  }
  if (amem_state_[nd.amem].count == 0) return;
  for_each_match(
      child, tok,
      [&](WmeId w) {
        for (std::uint32_t c = nd.first_child; c < nd.first_child + nd.n_children; ++c)
          left_activate(net_.children[c], tok, w);
      },
      &bound);
}

// The object an id test of a child of token `parent` names: the last one
// looked up again when the (levels, field) is the same. -1: none.
std::int64_t Rete::bound_object(TokenId parent, std::uint32_t node, Bound* cache) const {
  const HotNode& h = hot_[node];
  const std::uint32_t key = (std::uint32_t{h.id_levels} << 1) | (h.id_other == Field::Value ? 1u : 0u);
  if (cache && cache->key == key) return cache->object;
  Val scratch;
  const Val* v = field(parent, h.id_levels, h.id_other, scratch);
  const std::int64_t object = v && v->kind == VKind::Object ? v->integer : -1;
  if (cache) cache->key = key, cache->object = object;
  return object;
}

// Calls f for every element of the node's alpha memory that joins with the
// parent token: through the by-object list when the node tests the
// element's id against a bound object, else over the whole memory.
template <class F>
void Rete::for_each_match(std::uint32_t node, TokenId parent, F&& f, Bound* cache) {
  const HotNode& nd = hot_[node];
  std::uint32_t first;
  bool by_object = false;
  if (nd.id_test != kNil) {
    const std::int64_t obj = bound_object(parent, node, cache);
    if (obj < 0) return;  // nothing can join
    const std::vector<std::uint32_t>& heads = by_id_[nd.amem];
    first = static_cast<std::uint64_t>(obj) < heads.size() ? heads[static_cast<std::size_t>(obj)] : kNil;
    by_object = true;
  } else {
    first = amem_state_[nd.amem].head;
  }
  for (std::uint32_t i = first; i != kNil;) {
    std::uint32_t next = by_object ? items_[i].id_next : items_[i].next;
    WmeId w = items_[i].wme;
    if (join_passes(node, parent, w)) f(w);
    i = next;
  }
}

void Rete::right_activate(std::uint32_t node, WmeId w) {
  const Node& nd = net_.nodes[node];
  // With the beta index, only the tokens filed under w's object: the others
  // fail the id test (and would be passed over below).
  const bool hashed = beta_index_ && id_test_[node] != kNil;
  std::uint32_t b = hashed ? beta_first(node, wmes_[w].id) : kNil;
  auto next_of = [&](TokenId t) -> TokenId {
    if (!hashed) return tokens_[t].next;
    b = beta_items_[b].next;
    return b == kNil ? kNil : beta_items_[b].token;
  };
  TokenId first = hashed ? (b == kNil ? kNil : beta_items_[b].token)
                         : node_state_[nd.kind == NodeKind::Join ? nd.parent : node].head;
  if (nd.kind == NodeKind::Join) {
    for (TokenId t = first; t != kNil;) {
      TokenId next = next_of(t);
      bool open = tokens_[t].n_results == 0;  // blocked negative/NCC tokens pass nothing on
      if (open && join_passes(node, t, w))
        for (std::uint32_t c = nd.first_child; c < nd.first_child + nd.n_children; ++c)
          left_activate(net_.children[c], t, w);
      t = next;
    }
    return;
  }
  // Negative: every token it holds that the element matches is now blocked.
  for (TokenId t = first; t != kNil;) {
    TokenId next = next_of(t);
    if (join_passes(node, tokens_[t].parent, w)) {
      if (tokens_[t].n_results == 0) delete_children(t);
      add_neg_result(t, w);
    }
    t = next;
  }
}

void Rete::add_neg_result(TokenId t, WmeId w) {
  std::uint32_t r = pool_take(negs_, free_neg_, &NegResult::t_next);
  NegResult& nr = negs_[r];
  nr.token = t;
  nr.wme = w;
  nr.t_next = tokens_[t].results;
  if (tokens_[t].results != kNil) negs_[tokens_[t].results].t_prev = r;
  tokens_[t].results = r;
  nr.w_next = wmes_[w].negs;
  if (wmes_[w].negs != kNil) negs_[wmes_[w].negs].w_prev = r;
  wmes_[w].negs = r;
  ++tokens_[t].n_results;
}

void Rete::partner_result(std::uint32_t partner, TokenId r) {
  const Node& pn = net_.nodes[partner];
  TokenId owner_parent = ancestor(r, pn.conjuncts);
  // The owner is the NCC token whose parent is owner_parent.
  TokenId owner = kNil;
  if (owner_parent != kNil)
    for (TokenId c = tokens_[owner_parent].first_child; c != kNil; c = tokens_[c].next_sib)
      if (tokens_[c].node == pn.partner) {
        owner = c;
        break;
      }
  if (owner == kNil) {
    partner_buffer_[partner].push_back(r);
    return;
  }
  Token& rt = tokens_[r];
  Token& o = tokens_[owner];
  rt.owner = owner;
  rt.res_next = o.results;
  if (o.results != kNil) tokens_[o.results].res_prev = r;
  o.results = r;
  if (++o.n_results == 1) delete_children(owner);
}

// ---- working memory ----

void Rete::alpha_insert(std::uint32_t a, WmeId w) {
  std::uint32_t it = pool_take(items_, free_item_, &AlphaItem::next);
  AlphaItem& ai = items_[it];
  ai.wme = w;
  ai.amem = a;
  AmemState& as = amem_state_[a];
  ai.next = as.head;
  if (as.head != kNil) items_[as.head].prev = it;
  as.head = it;
  ++as.count;
  ai.wme_next = wmes_[w].items;
  if (wmes_[w].items != kNil) items_[wmes_[w].items].wme_prev = it;
  wmes_[w].items = it;
  if (amem_of_input_[a]) {
    std::vector<std::uint32_t>& heads = by_id_[a];
    std::uint32_t obj = wmes_[w].id;
    if (obj >= heads.size()) heads.resize(obj + 1, kNil);  // grows to the largest object id once
    ai.id_next = heads[obj];
    if (heads[obj] != kNil) items_[heads[obj]].id_prev = it;
    heads[obj] = it;
  }
  // Only nodes whose memory holds tokens (most nodes of a large base sit
  // below a condition that fails). A snapshot: activations may link nodes,
  // which then have already seen w through their left activation.
  // With the beta index, the indexed nodes come from the element's
  // object's list instead, merged in (both are deepest first).
  if (live_dirty_[a]) {
    std::vector<std::uint32_t>& live = amem_live_[a];
    live.clear();
    for (const auto& [n, memory] : amem_scan_[a])
      if (node_state_[memory].count != 0) live.push_back(n);
    live_dirty_[a] = 0;
  }
  const std::vector<std::uint32_t>& plain = amem_live_[a];
  if (beta_index_ && !amem_indexed_[a].empty()) {
    const std::uint32_t obj = wmes_[w].id;
    mine_.clear();
    const std::vector<std::uint32_t>& nodes = amem_indexed_[a];
    const bool listed = obj < obj_classes_.size() && !obj_classes_[obj].overflow;
    if (listed && obj_classes_[obj].classes.size() < nodes.size()) {
      for (std::uint32_t c : obj_classes_[obj].classes) {
        const auto& by = classes_[c].by_amem;
        auto at = std::lower_bound(by.begin(), by.end(), std::make_pair(a, std::uint32_t{0}));
        for (; at != by.end() && at->first == a; ++at) mine_.push_back(at->second);
      }
      std::sort(mine_.begin(), mine_.end(), std::greater<>());  // deepest first, as the memory's list
    } else if (obj < obj_classes_.size()) {
      const std::vector<std::uint32_t>& cls = amem_indexed_cls_[a];
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::vector<std::uint32_t>& heads = classes_[cls[i]].heads;
        if (obj < heads.size() && heads[obj] != kNil) mine_.push_back(nodes[i]);
      }
    }
    if (plain.empty() && mine_.empty()) return;  // no node holds a token w could join
    snapshot_.resize(plain.size() + mine_.size());
    std::merge(plain.begin(), plain.end(), mine_.begin(), mine_.end(), snapshot_.begin(), std::greater<>());
  } else {
    if (plain.empty()) return;
    snapshot_.assign(plain.begin(), plain.end());
  }
  for (std::uint32_t n : snapshot_) right_activate(n, w);
}

WmeId Rete::add(std::uint32_t id, std::uint32_t slot, const Val& v) {
  WmeId w = pool_take(wmes_, free_wme_, &Wme::next_free);
  Wme& wm = wmes_[w];
  wm.id = id;
  wm.slot = slot;
  wm.value = v;
  wm.timetag = ++timetag_;
  wm.live = true;
  ++live_wmes_;
  wm.cls = class_in(slot, v);
  if (wm.cls != kNil) {  // the memories its class passes, in slot order
    flip_by_table(flip_[slot], slot, w, kNil, wm.cls);
    return w;
  }
  for (std::uint32_t a : slot_amems_[slot])
    if (alpha_passes(a, v)) alpha_insert(a, w);
  return w;
}

// Unlinks an entry from its memory's lists (not from its element's list).
void Rete::alpha_unlink(std::uint32_t it) {
  AlphaItem& ai = items_[it];
  AmemState& as = amem_state_[ai.amem];
  (ai.prev != kNil ? items_[ai.prev].next : as.head) = ai.next;
  if (ai.next != kNil) items_[ai.next].prev = ai.prev;
  --as.count;
  if (amem_of_input_[ai.amem]) {
    std::uint32_t obj = wmes_[ai.wme].id;
    (ai.id_prev != kNil ? items_[ai.id_prev].id_next : by_id_[ai.amem][obj]) = ai.id_next;
    if (ai.id_next != kNil) items_[ai.id_next].id_prev = ai.id_prev;
  }
  ai.next = free_item_;
  free_item_ = it;
}

// w's entry in memory a: among the memory's entries for w's object when
// it keeps them by object (an object has an element or a few per slot),
// else among all of its entries.
std::uint32_t Rete::find_item(std::uint32_t a, WmeId w) const {
  const std::vector<std::uint32_t>& heads = by_id_[a];
  const bool by_object = amem_of_input_[a] != 0;
  const std::uint32_t obj = wmes_[w].id;
  std::uint32_t it = by_object ? (obj < heads.size() ? heads[obj] : kNil) : amem_state_[a].head;
  while (it != kNil && items_[it].wme != w) it = by_object ? items_[it].id_next : items_[it].next;
  return it;
}

// Takes w out of one alpha memory, with the tokens its joins made from it
// and the blocks its negative nodes hold.
bool Rete::alpha_drop(std::uint32_t a, WmeId w) {
  std::uint32_t it = find_item(a, w);
  if (it == kNil) return false;
  AlphaItem& ai = items_[it];
  (ai.wme_prev != kNil ? items_[ai.wme_prev].wme_next : wmes_[w].items) = ai.wme_next;
  if (ai.wme_next != kNil) items_[ai.wme_next].wme_prev = ai.wme_prev;
  alpha_unlink(it);
  // Tokens made by a join on this memory: listed first, then deleted in
  // list order, each if it is still one (deleting one deletes its
  // descendants; the tokens it lets through at negative nodes cannot be
  // made by a join on this memory, which no longer holds w, so a record
  // reused for one fails the test). The same deletions, in the same order,
  // as searching the list afresh after each, without the quadratic walk.
  auto made_here = [&](TokenId t) {
    const Token& tk = tokens_[t];
    if (!tk.live || tk.wme != w) return false;
    std::uint32_t par = hot_[tk.node].parent;
    return par != kNil && hot_[par].kind == NodeKind::Join && hot_[par].amem == a;
  };
  drop_.clear();
  for (TokenId t = wmes_[w].tokens; t != kNil; t = tokens_[t].wme_next)
    if (made_here(t)) drop_.push_back(t);
  for (TokenId t : drop_)
    if (made_here(t)) delete_token(t);
  for (bool again = true; again;) {
    again = false;
    for (std::uint32_t r = wmes_[w].negs; r != kNil; r = negs_[r].w_next) {
      if (net_.nodes[tokens_[negs_[r].token].node].amem != a) continue;
      NegResult& nr = negs_[r];
      TokenId t = nr.token;
      (nr.w_prev != kNil ? negs_[nr.w_prev].w_next : wmes_[w].negs) = nr.w_next;
      if (nr.w_next != kNil) negs_[nr.w_next].w_prev = nr.w_prev;
      Token& tk = tokens_[t];
      (nr.t_prev != kNil ? negs_[nr.t_prev].t_next : tk.results) = nr.t_next;
      if (nr.t_next != kNil) negs_[nr.t_next].t_prev = nr.t_prev;
      nr.t_next = free_neg_;
      free_neg_ = r;
      if (--tk.n_results == 0) activate_children(tk.node, t);
      again = true;
      break;
    }
  }
  return true;
}

// A change of class in a flip table, decided here with little to save and
// restore; the rest (and a change the table cannot give) in modify_general.
// (An attribute no memory tests is modify's, inline.)
WmeId Rete::modify_tested(WmeId w, const Val& v) {
  Wme& wm = wmes_[w];
  const std::uint32_t slot = wm.slot;
  if (!slot_value_read_[slot] && wm.cls != kNil) {
    const std::uint32_t to = class_in(slot, v);
    if (to != kNil) {
      const std::uint32_t from = wm.cls;
      wm.value = v;
      wm.cls = to;
      if (from != to) flip_by_table(flip_[slot], slot, w, from, to);
      return w;
    }
  }
  return modify_general(w, v);
}

WmeId Rete::modify_general(WmeId w, const Val& v) {
  const std::uint32_t slot = wmes_[w].slot;
  if (slot_value_read_[slot]) {
    std::uint32_t id = wmes_[w].id;
    remove(w);
    return add(id, slot, v);
  }
  const Val old = wmes_[w].value;
  wmes_[w].value = v;
  std::uint32_t from = wmes_[w].cls, to = class_in(slot, v);
  wmes_[w].cls = to;
  if (from != kNil && to != kNil) {
    flip_by_table(flip_[slot], slot, w, from, to);
    return w;
  }
  // A memory holds exactly the elements its tests pass, so whether it
  // holds w is its verdict on the old value: no walk over all the
  // memories w is in (at 10,000 operators, hundreds), only the candidates.
  auto retest = [&](std::uint32_t a) {
    bool was = verdict(a, old), now = alpha_passes(a, v);
    if (was && !now) alpha_drop(a, w);
    else if (!was && now) alpha_insert(a, w);
  };
  if (old.kind == v.kind && old.aux == v.aux) each_flip_candidate(slot, old, v, retest);
  else
    for (std::uint32_t a : slot_amems_[slot]) retest(a);
  return w;
}

void Rete::remove(WmeId w) {
  // Out of the alpha memories first, so nothing below joins with it again.
  for (std::uint32_t it = wmes_[w].items; it != kNil;) {
    std::uint32_t next = items_[it].wme_next;
    alpha_unlink(it);
    it = next;
  }
  wmes_[w].items = kNil;
  while (wmes_[w].tokens != kNil) delete_token(wmes_[w].tokens);
  // Tokens it blocked at negative nodes may now pass.
  while (wmes_[w].negs != kNil) {
    std::uint32_t r = wmes_[w].negs;
    NegResult& nr = negs_[r];
    TokenId t = nr.token;
    wmes_[w].negs = nr.w_next;
    if (nr.w_next != kNil) negs_[nr.w_next].w_prev = kNil;
    Token& tk = tokens_[t];
    (nr.t_prev != kNil ? negs_[nr.t_prev].t_next : tk.results) = nr.t_next;
    if (nr.t_next != kNil) negs_[nr.t_next].t_prev = nr.t_prev;
    nr.t_next = free_neg_;
    free_neg_ = r;
    if (--tk.n_results == 0) activate_children(tk.node, t);
  }
  wmes_[w].live = false;
  wmes_[w].next_free = free_wme_;
  free_wme_ = w;
  --live_wmes_;
}

const Wme* Rete::at_depth(TokenId t, std::uint32_t depth) const {
  if (t == kNil) return nullptr;
  std::uint32_t d = net_.nodes[tokens_[t].node].depth;
  if (depth > d) return nullptr;
  TokenId a = ancestor(t, d - depth);
  if (a == kNil || tokens_[a].wme == kNil) return nullptr;
  return &wmes_[tokens_[a].wme];
}

Val Rete::binding(TokenId t, const Var& var) const {
  if (var.depth == kNil) return Val::none();
  const Wme* w = at_depth(t, var.depth);
  if (!w) return Val::none();
  return var.field == Field::Value ? w->value : Val::object(w->id);
}

}  // namespace norm::rt
