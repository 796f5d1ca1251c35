// The compiled program: a RETE network and everything the decision cycle
// needs, as flat arrays of plain records that refer to each other by index.
// The compiler builds it (compiler/rete/lower.h), `.normc` files store it
// byte for byte (runtime/normc.h), and the runtime runs it without the
// compiler. Nothing here points anywhere.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "norm/value.h"

namespace norm::rt {

inline constexpr std::uint32_t kNil = 0xffffffffu;

enum class Origin : std::uint8_t { Input, Derived, Memory, Builtin };
// Dimensions, as the compiler numbers them: number, length, time, speed,
// acceleration, angle, frequency.
using DimCode = std::uint8_t;

struct Slot {  // one attribute of one object type
  std::uint32_t name = kNil;  // symbol
  std::uint32_t type = 0;     // owning object type
  VKind kind = VKind::Real;
  DimCode dim = 0;
  std::uint32_t ref = kNil;  // Enum: the enum; Object: the object type it links to
  Origin origin = Origin::Input;
  bool unique = false, multiple = false, optional = false, has_initial = false;
  Val initial;  // memory attributes with an initial value
};

struct ObjType {
  std::uint32_t name = kNil;
  std::uint32_t first_slot = 0, n_slots = 0;
  std::uint32_t link = kNil;  // the state slot that holds objects of this type (kNil: the state)
};

struct Enum {
  std::uint32_t name = kNil;
  std::uint32_t first_value = 0, n_values = 0;  // value names: symbols[enum_values[first..]]
};

struct Output {
  std::uint32_t name = kNil;
  VKind kind = VKind::Real;
  DimCode dim = 0;
  std::uint32_t ref = kNil;  // Enum
  Val value;                 // the default
};

// A constant test of an alpha memory: `rel values[first]`, or, when count
// > 1, a disjunction (rel is Eq) over values[first .. first+count).
struct ConstTest {
  Rel rel = Rel::Eq;
  std::uint32_t first = 0, count = 1;
};

struct AlphaMem {
  std::uint32_t slot = 0;
  std::uint32_t first_test = 0, n_tests = 0;  // conjunction over const_tests
};

enum class Field : std::uint8_t { Id, Value };
inline constexpr std::uint16_t kSelf = 0xffff;  // levels_up: the new element itself

// A join test: new_element.field REL ancestor(levels_up).element.other
// (+ offset, for a number: `^time >= <t> + 2 s`; an integer for ints).
struct JoinTest {
  Rel rel = Rel::Eq;
  Field field = Field::Id;
  Field other = Field::Value;
  std::uint16_t levels_up = 0;
  double offset = 0;
};

enum class NodeKind : std::uint8_t { Root, Join, Memory, Negative, Ncc, NccPartner, Production };
const char* node_kind_text(NodeKind k);
// Token nodes hold partial matches; joins only pass them on.
inline bool holds_tokens(NodeKind k) { return k != NodeKind::Join; }

struct Node {
  NodeKind kind = NodeKind::Root;
  std::uint32_t parent = kNil;
  std::uint32_t amem = kNil;                  // Join, Negative
  std::uint32_t first_test = 0, n_tests = 0;  // Join, Negative: join_tests
  std::uint32_t partner = kNil;    // Ncc: its partner; NccPartner: its Ncc node
  std::uint32_t conjuncts = 0;     // NccPartner: token levels from it up to the Ncc's parent
  std::uint32_t production = kNil; // Production
  std::uint32_t depth = 0;         // token nodes: the token's level (root: 0)
  std::uint32_t first_child = 0, n_children = 0;  // into Network::children, in activation order
};

enum class ProdKind : std::uint8_t { Operator, Rule, PreferenceCondition };

struct Var {
  std::uint32_t name = kNil;  // symbol ("" for anonymous path ids)
  std::uint32_t depth = kNil; // token level that binds it (kNil: bound only inside a negation)
  Field field = Field::Value;
};

struct CondInfo {  // for explanations: one Soar condition of a production
  std::uint32_t text = kNil;  // symbol: "(<a> ^distance > 4 m)"
  std::uint32_t node = kNil;  // the token node whose tokens passed it
  std::uint32_t loc = kNil;   // symbol: "file:line:col"
};

enum class ActionKind : std::uint8_t { SetOutput, WriteMemory, WriteDerived };
struct Action {
  ActionKind kind = ActionKind::SetOutput;
  std::uint32_t target = 0;  // output index, or slot
  bool is_var = false;
  std::uint32_t var = kNil;  // index into the production's vars
  Val value;
};

struct Production {
  std::uint32_t name = kNil;
  ProdKind kind = ProdKind::Operator;
  std::uint32_t node = kNil;  // its Production node
  std::uint32_t first_action = 0, n_actions = 0;
  std::uint32_t first_var = 0, n_vars = 0;
  std::uint32_t first_cond = 0, n_conds = 0;
  std::uint32_t tier = kNil;  // operators: tier rank, 0 highest
  std::uint32_t loc = kNil;
  std::uint32_t doc = kNil;
};

enum class PrefKind : std::uint8_t {
  Better, Indifferent, NumericIndifferent, Best, Worst, Reject, Require, Prohibit
};
const char* pref_kind_text(PrefKind k);
struct Preference {
  PrefKind kind = PrefKind::Better;
  std::uint32_t left = 0, right = kNil;  // operator numbers (positions in Network::operators)
  double weight = 0;
  std::uint32_t when = kNil;  // production (PreferenceCondition) or kNil
  std::uint32_t loc = kNil;
};

struct Policies {
  enum class Tie : std::uint8_t { KeepPrevious, First, Error } tie = Tie::KeepPrevious;
  enum class Conflict : std::uint8_t { KeepPrevious, Error } conflict = Conflict::KeepPrevious;
  bool none_keep_previous = false;
  bool none_behavior = false;  // none_actions hold the behavior's settings
  std::uint32_t none_first_action = 0, none_n_actions = 0;
};

struct Network {
  std::string module;
  std::vector<std::string> symbols;
  std::vector<Val> values;  // constants of const tests
  std::vector<Enum> enums;
  std::vector<std::uint32_t> enum_values;
  std::vector<ObjType> types;  // [0] is the state
  std::vector<Slot> slots;
  std::vector<Output> outputs;
  std::vector<ConstTest> const_tests;
  std::vector<AlphaMem> alpha;
  std::vector<JoinTest> join_tests;
  std::vector<Node> nodes;  // [0] is the root
  std::vector<std::uint32_t> children;
  std::vector<Production> productions;
  std::vector<Var> vars;
  std::vector<CondInfo> conds;
  std::vector<Action> actions;
  std::vector<std::uint32_t> operators;  // production index of each operator
  std::vector<std::string> tiers;
  std::vector<Preference> preferences;
  Policies policies;

  const std::string& sym(std::uint32_t s) const { return symbols[s]; }
  std::uint32_t find_symbol(std::string_view s) const;  // kNil when absent
  std::uint32_t find_type(std::string_view name) const;
  std::uint32_t find_slot(std::uint32_t type, std::string_view attr) const;
  std::uint32_t find_output(std::string_view name) const;
  std::uint32_t find_operator(std::string_view name) const;  // operator number
  std::uint32_t find_production(std::string_view name) const;
  // Checks every index and count against the array it refers to, and the
  // shape of the graph (parents before children, token levels). Returns ""
  // when the network is well formed, or what is wrong. The runtime only
  // runs validated networks: a corrupted file cannot make it read out of
  // bounds.
  std::string validate() const;
  // "0.4 m/s", "corridor", "true", "\"text\"".
  std::string format(const Val& v, DimCode dim) const;
};

}  // namespace norm::rt
