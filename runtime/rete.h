// The RETE matcher: working-memory elements go in and out one at a time,
// and every change is propagated through the network incrementally
// (Doorenbos 1995: tree-based removal, negative nodes, negated conjunctions
// with partner nodes). Productions learn of their matches through a
// listener. Everything lives in index-linked pools that are reused, so a
// steady state allocates nothing.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "runtime/network.h"

namespace norm::rt {

using WmeId = std::uint32_t;
using TokenId = std::uint32_t;

struct Wme {
  std::uint32_t id = 0;    // the object
  std::uint32_t slot = 0;  // its attribute
  Val value;
  std::uint64_t timetag = 0;
  std::uint32_t items = kNil;   // its alpha-memory entries
  std::uint32_t tokens = kNil;  // tokens that hold it
  std::uint32_t negs = kNil;    // negative-node results it causes
  std::uint32_t next_free = kNil;
  std::uint32_t cls = kNil;  // its value's class in its slot's flip table (kNil: none)
  bool live = false;
};

struct Token {
  std::uint32_t parent = kNil;  // the token one level up (kNil: the root token)
  WmeId wme = kNil;             // kNil for negative, NCC and pass-through levels
  std::uint32_t node = 0;
  std::uint32_t prev = kNil, next = kNil;  // in its node's list
  std::uint32_t first_child = kNil, prev_sib = kNil, next_sib = kNil;
  std::uint32_t wme_prev = kNil, wme_next = kNil;
  std::uint32_t results = kNil;  // Negative: blocking results; Ncc: partner results
  std::uint32_t n_results = 0;
  std::uint32_t owner = kNil;                  // NccPartner results: the Ncc token they block
  std::uint32_t res_prev = kNil, res_next = kNil;
  std::uint32_t beta = kNil;  // its entries in the beta index (Rete::BetaItem::tok_next)
  bool live = false;
  NodeKind kind = NodeKind::Root;  // its node's, so that deleting it reads no node record
};

class MatchListener {
 public:
  virtual ~MatchListener() = default;
  // A production node gained (added) or is about to lose (!added) a token.
  virtual void on_match(std::uint32_t production, TokenId token, bool added) = 0;
};

class Rete {
 public:
  // `net` must be validated and outlive the matcher.
  explicit Rete(const Network& net, MatchListener* listener);

  WmeId add(std::uint32_t id, std::uint32_t slot, const Val& v);
  void remove(WmeId w);
  // A new value for an element. When nothing below the slot's alpha
  // memories reads the value itself (only constant tests look at it), the
  // element is changed in place and only the alpha memories whose test
  // flips see a change: the cost follows the change, not the network.
  // Otherwise it is a remove and an add. Returns the element's id.
  WmeId modify(WmeId w, const Val& v) {
    Wme& wm = wmes_[w];
    if (!slot_tested_[wm.slot]) {  // no memory tests the attribute (^cycle, often): no token holds w
      wm.value = v;
      return w;
    }
    return modify_tested(w, v);
  }

  const Wme& wme(WmeId w) const { return wmes_[w]; }
  const Token& token(TokenId t) const { return tokens_[t]; }
  // The element that binds `var`'s level: the ancestor of `t` at `depth`.
  const Wme* at_depth(TokenId t, std::uint32_t depth) const;
  Val binding(TokenId t, const Var& var) const;

  // Tokens of a token node, newest first; `passing` counts only those not
  // blocked (negative and NCC nodes hold blocked ones too).
  TokenId first_token(std::uint32_t node) const { return node_state_[node].head; }
  TokenId oldest_token(std::uint32_t node) const { return node_state_[node].tail; }
  std::uint32_t token_count(std::uint32_t node) const { return node_state_[node].count; }
  std::uint32_t passing_count(std::uint32_t node) const;
  // Elements in an alpha memory.
  std::uint32_t alpha_count(std::uint32_t amem) const { return amem_state_[amem].count; }
  std::uint32_t live_wmes() const { return live_wmes_; }
  std::uint32_t wme_capacity() const { return static_cast<std::uint32_t>(wmes_.size()); }
  // Activates what hangs below the root token (productions with only
  // negated conditions match an empty memory). Call once, after construction.
  void start();
  std::uint32_t live_tokens() const { return live_tokens_; }
  // Tokens made and deleted since the start: the work the changes caused.
  std::uint64_t token_activity() const { return token_activity_; }
  std::uint64_t alpha_tests() const { return alpha_tests_; }  // memories' constant tests run, so far

  // Whether the join/negative node's tests pass for a parent token and an
  // element (for explanations).
  bool join_passes(std::uint32_t node, TokenId parent, WmeId w) const;
  bool alpha_passes(std::uint32_t amem, const Val& v) const;  // counted in alpha_tests()

  // How strings order (for < on strings): set by the agent.
  void set_string_order(StringOrder order, const void* ctx) { order_ = order, order_ctx_ = ctx; }
  // Native code for the alpha memories' tests (runtime/jit), by alpha
  // memory, null entries interpreted; the array must outlive the matcher.
  using AlphaFn = bool (*)(const Val*);
  void set_alpha_code(const AlphaFn* code) { alpha_code_ = code; }
  // The same for join nodes' tests: 0 fails, 1 passes, 2 interpret.
  using JoinFn = std::uint8_t (*)(const void*, const void*, std::uint32_t, std::uint32_t);
  void set_join_code(const JoinFn* code) { join_code_ = code; }
  // Off: right activations scan whole memories (the plain form, which the
  // tests compare with). Call before start().
  void set_beta_index(bool on);
  void set_flip_tables(bool on);  // AgentOptions::flip_tables

 private:
  // Kept small (20 bytes, no vector): a token's creation and deletion
  // read and write its node's state, and at 10,000 operators the states do
  // not fit in the caches.
  struct NodeState {
    std::uint32_t head = kNil, tail = kNil, count = 0;
    std::uint32_t classes = 0;       // its first class in class_ids_
    std::uint32_t n_classes : 31 = 0;
    std::uint32_t marks : 1 = 0;     // dirty_amems_ of it is not empty
  };
  std::vector<std::vector<std::uint32_t>> partner_buffer_;  // by NccPartner node: results whose owner is not there yet
  struct AmemState {
    std::uint32_t head = kNil, count = 0;
  };
  struct AlphaItem {
    WmeId wme = kNil;
    std::uint32_t amem = 0;
    std::uint32_t prev = kNil, next = kNil;
    std::uint32_t wme_prev = kNil, wme_next = kNil;  // in the element's list of its entries
    std::uint32_t id_prev = kNil, id_next = kNil;  // in the memory's list for the element's object
  };
  struct NegResult {
    TokenId token = kNil;
    WmeId wme = kNil;
    std::uint32_t t_prev = kNil, t_next = kNil, w_prev = kNil, w_next = kNil;
  };

  TokenId new_token(std::uint32_t node, TokenId parent, WmeId w);
  void free_token(TokenId t);
  void delete_token(TokenId t);
  void delete_children(TokenId t);
  void left_activate(std::uint32_t node, TokenId parent, WmeId w);
  void activate_children(std::uint32_t node, TokenId tok);
  // What a token's children and a join's lookups read of a node, with its
  // id test (id_test_) and that test's binding, side by side: one record
  // where they read the node, the index of its id test and the test.
  struct HotNode {
    std::uint32_t amem = kNil, first_child = 0, n_children = 0;
    std::uint32_t first_test = 0, n_tests = 0;
    std::uint32_t parent = kNil;
    std::uint32_t id_test = kNil;  // id_test_
    std::uint16_t id_levels = 0;   // the id test's levels_up and other
    NodeKind kind = NodeKind::Root;
    Field id_other = Field::Value;
  };
  std::vector<HotNode> hot_;
  void build_hot_nodes();
  struct Bound {  // the last object an id test of a token's children named
    std::uint32_t key = kNil;
    std::int64_t object = -1;
  };
  void child_activate(std::uint32_t child, TokenId tok, Bound& bound);
  std::int64_t bound_object(TokenId parent, std::uint32_t node, Bound* cache) const;
  void right_activate(std::uint32_t node, WmeId w);
  void add_neg_result(TokenId t, WmeId w);
  void partner_result(std::uint32_t partner, TokenId r);
  TokenId ancestor(TokenId t, std::uint32_t levels) const;
  const Val* field(TokenId t, std::uint16_t levels_up, Field f, Val& scratch) const;

  const Network& net_;
  MatchListener* listener_;
  StringOrder order_ = nullptr;
  const AlphaFn* alpha_code_ = nullptr;
  const JoinFn* join_code_ = nullptr;
  const void* order_ctx_ = nullptr;

  std::vector<Wme> wmes_;
  WmeId free_wme_ = kNil;
  std::vector<Token> tokens_;
  TokenId free_token_ = kNil;
  std::vector<AlphaItem> items_;
  std::uint32_t free_item_ = kNil;
  std::vector<NegResult> negs_;
  std::uint32_t free_neg_ = kNil;
  std::vector<NodeState> node_state_;
  std::vector<AmemState> amem_state_;
  // Per slot, the alpha memories to test; per alpha memory, its join and
  // negative nodes, deepest first (Doorenbos: descendants before ancestors,
  // so a new element is not joined twice with itself).
  std::vector<std::vector<std::uint32_t>> slot_amems_;
  std::vector<std::uint8_t> slot_tested_;  // by slot: slot_amems_ is not empty
  std::vector<std::vector<std::uint32_t>> amem_nodes_;
  // Right unlinking (after Doorenbos 1995, 5.2): per alpha memory, only the
  // nodes whose memory (a join's parent, a negative node itself) holds
  // tokens, deepest first. Capacity reserved: no allocation.
  std::vector<std::vector<std::uint32_t>> amem_live_;
  std::vector<std::vector<std::uint32_t>> dependents_;  // by token node: the nodes whose memory it is
  std::vector<std::vector<std::uint32_t>> dirty_amems_;  // by token node: what mark_dirty marks
  void build_dirty_amems();
  // By alpha memory: (node, its token memory) of the nodes its live list is
  // made of (all of amem_nodes_, or with the beta index the plain ones).
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> amem_scan_;
  std::vector<std::uint32_t> snapshot_;
  std::vector<std::uint8_t> live_dirty_;
  // Hashed joins, alpha side: per alpha memory of an object attribute, its
  // entries by object id (ids are small and dense), so a join on `(<a>
  // ^attr ...)` looks only at <a>'s elements. by_id_[amem][object] = head.
  std::vector<std::vector<std::uint32_t>> by_id_;
  std::vector<std::uint32_t> id_test_;  // by node: its `id = <var>` join test, or kNil
  // Hashed joins, beta side: the tokens a node with such a test scans in
  // its right activation (a join's parent memory, a negative node's own
  // tokens) are also filed by the object the variable is bound to, so an
  // element of object X meets only the tokens waiting for X: a change to
  // one person costs the same among 3 people or 50. The nodes that scan one
  // memory with the same binding share one filing (a class): a token is
  // filed once, however many joins hang below its memory.
  struct BetaClass {
    std::uint16_t levels_up = 0;   // where the binding is, from the token (or its parent)
    Field other = Field::Value;
    bool from_parent = false;      // negative nodes: from the token's parent
    std::vector<std::uint32_t> heads;  // by object: the newest token's entry
    std::vector<std::pair<std::uint32_t, std::uint32_t>> by_amem;  // (alpha memory, node) of the nodes it files for, sorted
    std::vector<std::uint32_t> place;  // by object: its place in obj_classes_[object] while its list is not empty
  };
  struct BetaItem {
    TokenId token = kNil;
    std::uint32_t cls = 0, key = 0;
    std::uint32_t prev = kNil, next = kNil;  // in the class's list for the key
    std::uint32_t tok_next = kNil;           // the token's next entry
  };
  std::vector<BetaClass> classes_;
  std::vector<std::uint32_t> class_of_;                 // by node: its class, or kNil
  std::vector<std::uint32_t> class_ids_;  // by token node, from NodeState::classes: the classes that file its tokens
  std::vector<BetaItem> beta_items_;
  std::uint32_t free_beta_ = kNil;
  void build_beta_classes();
  bool beta_index_ = true;
  // Right unlinking by object: an element right-activates only the indexed
  // nodes of its memory whose class holds tokens for its object (deepest
  // first). They are found from whichever side is shorter: the classes
  // that hold tokens for the object (a person few partial matches wait
  // for: none, or one or two), each looked up for the memory's nodes, or
  // the memory's indexed nodes, each asked whether its class holds any.
  // The object's list of classes changes only when a class's list for it
  // fills or empties (O(1)), so a token's cost does not grow with the
  // joins below its memory.
  // By object: the classes whose list for it holds tokens. The list is kept
  // while it is short; past kObjListMax classes only the count is (the
  // followed person, whom thousands of classes hold, is looked up from the
  // memory's side, and keeping that list cost two cache misses a token).
  struct ObjClasses {
    std::vector<std::uint32_t> classes;  // while !overflow: every class holding tokens for it
    std::uint32_t count = 0;             // classes holding tokens for it
    bool overflow = false;               // the list is not kept (until count is 0 again)
  };
  static constexpr std::size_t kObjListMax = 64;
  std::vector<ObjClasses> obj_classes_;
  std::vector<std::uint32_t> mine_;       // alpha_insert's scratch: the object's live indexed nodes
  std::vector<std::vector<std::uint32_t>> amem_indexed_;      // by alpha memory: its indexed nodes, deepest first
  std::vector<std::vector<std::uint32_t>> amem_indexed_cls_;  // and their classes
  std::vector<std::uint8_t> amem_of_input_;  // by alpha memory: its slot is an input object's (filed by object)
  void beta_insert(std::uint32_t cls, TokenId t);
  void beta_unlink_all(TokenId t);
  std::uint32_t beta_first(std::uint32_t node, std::uint32_t object) const;  // a BetaItem, or kNil
  void alpha_unlink(std::uint32_t item);
  template <class F>
  void for_each_match(std::uint32_t node, TokenId parent, F&& f, Bound* cache = nullptr);
  void mark_dirty(std::uint32_t memory);  // it emptied or filled: its nodes' lists need a rebuild
  std::vector<std::uint8_t> slot_value_read_;  // by slot: some node or binding reads element values
  // modify()'s index of the constant tests (by slot): a memory's verdict
  // can flip between an old and a new value of the same kind only if one of
  // its constants lies between the two (inclusive), so a change looks up
  // the constants in that range (sorted bounds: an interval index; an
  // equality's constant is its own bound, a hash of one value) instead of
  // testing every memory of the attribute. Memories whose verdict needs
  // strings' text (ordered string tests) are always tested.
  struct SlotIndex {
    std::vector<std::pair<double, std::uint32_t>> reals;       // (constant, memory), sorted
    std::vector<std::pair<std::int64_t, std::uint32_t>> ints;  // bool, int, enum, string, id constants
    std::vector<std::uint32_t> always;
  };
  std::vector<SlotIndex> slot_index_;
  // A memory whose tests all bound a number (=, <, <=, >, >= against
  // numbers, and the kind test): its verdict on a number is two
  // comparisons, not the general compare per test (`valid` false: other
  // memories, which take the general path).
  struct RealBounds {
    double lo = 0, hi = 0;
    bool lo_open = false, hi_open = false, valid = false;
  };
  std::vector<RealBounds> real_bounds_;
  void build_real_bounds();
  std::vector<std::uint32_t> cand_mark_, cands_;  // modify(): the candidates, deduplicated
  std::uint32_t cand_stamp_ = 0;
  void build_slot_index();
  template <class F>
  void each_flip_candidate(std::uint32_t slot, const Val& from, const Val& to, F&& f);
  // modify()'s flip table (by slot), ahead of the index above: the
  // attribute's constants cut the values of its kind into classes (below
  // the first constant, the first, between it and the second, ...), and a
  // memory's verdict is the same for every value of a class (compare() of a
  // value with a constant is decided by which side of it, or on it, the
  // value lies). Each class holds one bit per memory of the slot, in
  // slot_amems_ order, so a change flips exactly the memories whose bits
  // differ between the old value's class and the new one's: an XOR, in the
  // order of a full scan, and no test run. `words` 0: no table (ordered
  // string tests, which need the strings' text, a table over
  // kMaxFlipWords, or past kMaxFlipTests); values of another kind than the
  // slot's take the index.
  struct FlipTable {
    VKind kind = VKind::None;
    std::uint32_t aux = 0;
    std::uint32_t words = 0;            // 64-bit words per class
    std::vector<double> reals;          // Real: the distinct constants, sorted
    std::vector<std::int64_t> ints;     // the other kinds
    std::vector<std::uint64_t> bits;    // class c's word i at c * words + i
  };
  static constexpr std::size_t kMaxFlipWords = std::size_t{1} << 16;  // 512 KB a slot
  static constexpr std::size_t kMaxFlipTests = std::size_t{1} << 24;  // the tests of all tables, when made
  std::vector<FlipTable> flip_;
  void build_flip_tables();
  bool build_flip_table(std::uint32_t slot, FlipTable& t, std::size_t& budget) const;
  static std::uint32_t flip_class(const FlipTable& t, const Val& v);
  // The class of v in the slot's table; kNil when it has none or v is of another kind.
  std::uint32_t class_in(std::uint32_t slot, const Val& v) const {
    const FlipTable& t = flip_[slot];
    return t.words != 0 && v.kind == t.kind && v.aux == t.aux ? flip_class(t, v) : kNil;
  }
  void flip_by_table(const FlipTable& t, std::uint32_t slot, WmeId w, std::uint32_t from, std::uint32_t to);
  WmeId modify_tested(WmeId w, const Val& v);                     // modify of an attribute some memory tests
  [[gnu::noinline]] WmeId modify_general(WmeId w, const Val& v);  // modify's other cases
  void find_value_reads();
  bool verdict(std::uint32_t amem, const Val& v) const;  // alpha_passes, uncounted
  bool verdict_tests(std::uint32_t amem, const Val& v) const;  // the general path: test by test
  std::uint32_t find_item(std::uint32_t amem, WmeId w) const;  // w's entry in the memory, or kNil
  void alpha_insert(std::uint32_t amem, WmeId w);
  bool alpha_drop(std::uint32_t amem, WmeId w);  // false when w is not in it
  std::vector<TokenId> drop_;                     // alpha_drop's scratch: the tokens to delete
  std::uint64_t timetag_ = 0;
  std::uint32_t live_wmes_ = 0, live_tokens_ = 0;
  std::uint64_t token_activity_ = 0;
  mutable std::uint64_t alpha_tests_ = 0;
  TokenId root_token_ = kNil;
};

}  // namespace norm::rt
