// The checked program: what the analysis and the RETE compiler consume.
// Every name is resolved to an index, every number is in SI units, dotted
// paths are expanded into plain Soar patterns, and behaviors are expanded
// into the output settings they stand for. Plain values, no pointers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diag/source.h"
#include "compiler/sema/units.h"
#include "compiler/syntax/few.h"

namespace norm {

using Index = std::uint32_t;
inline constexpr Index kNone = 0xffffffffu;

enum class TypeKind : std::uint8_t { Bool, Int, Real, Enum, String, Object };

struct Type {
  TypeKind kind = TypeKind::Real;
  Dim dim = Dim::Number;  // Real only
  Index id = kNone;       // Enum: enum index; Object: object type index
  friend bool operator==(const Type&, const Type&) = default;
};

// A constant value. Reals are stored in SI units (deg -> rad).
struct Value {
  TypeKind kind = TypeKind::Real;
  Dim dim = Dim::Number;
  double real = 0;      // Real
  std::int64_t integer = 0;  // Int, Bool (0/1), Enum (value index)
  Index enum_id = kNone;     // Enum
  std::string text;          // String
  friend bool operator==(const Value&, const Value&) = default;
};

struct EnumType {
  std::string name;
  std::vector<std::string> values;
  Loc loc;
};

enum class AttrOrigin : std::uint8_t { Input, Derived, Memory, Builtin };

struct Attribute {
  std::string name;
  Type type;
  AttrOrigin origin = AttrOrigin::Input;
  bool unique = false;       // at most one object of its type holds it (bool: holds true)
  bool multiple = false;     // object-valued state attribute with zero or more objects
  std::optional<Value> initial;  // memory attributes
  Loc loc;
  bool optional = false;     // inputs: perception may leave it out

  // Whether a working memory may lack this attribute: optional inputs, and
  // memory attributes without an initial value.
  bool may_be_absent() const {
    return origin == AttrOrigin::Memory ? !initial.has_value() : optional;
  }
};

// Object type 0 is the state; every input declares one more object type,
// reached from the state through the attribute of the same name.
struct ObjectType {
  std::string name;
  std::vector<Attribute> attrs;
  Loc loc;
  Index find(std::string_view attr) const;
};
inline constexpr Index kStateType = 0;

struct Output {
  std::string name;
  Type type;
  Value default_value;
  Loc loc;
};

// ---- conditions ----

enum class Rel : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge, SameType };
const char* rel_text(Rel r);

struct Variable {
  std::string name;  // "" for the anonymous ids that dotted paths introduce
  Type type;
  Loc loc;  // first (binding) occurrence
};
using VarId = Index;  // index into Production::vars; var 0 is always the state

// A test of one attribute's value: `rel operand` or a disjunction. An Eq
// test against a variable that is not yet bound binds it.
struct ValueTest {
  Rel rel = Rel::Eq;
  bool is_var = false;
  VarId var = kNone;       // is_var
  Value value;             // !is_var && disjuncts.empty()
  std::vector<Value> disjuncts;  // << a b c >>
  bool binds = false;      // the first occurrence of `var`
  // is_var: the comparison is with `var + offset` (SI units; an integer for
  // int attributes). A constant's offset is folded into `value`.
  double offset = 0;
  Loc loc;
};

// `v + offset` for a number (Int: the offset is an integer); other kinds unchanged.
inline Value shifted(Value v, double offset) {
  if (v.kind == TypeKind::Real) v.real += offset;
  else if (v.kind == TypeKind::Int) v.integer += static_cast<std::int64_t>(offset);
  return v;
}

struct AttrCondition {
  Index attr = kNone;  // in the pattern's object type
  Few<ValueTest> tests;  // conjunction; empty: any value (only for ids on the way)
  Loc loc;
};

struct Pattern {
  VarId id = 0;
  Index type = kStateType;
  Few<AttrCondition> attrs;
  Loc loc;
};

struct Condition {
  enum class Kind : std::uint8_t { Positive, Negative, NegatedConjunction } kind = Kind::Positive;
  Pattern pattern;                   // Positive, Negative
  std::vector<Condition> conjunction;  // NegatedConjunction (positives and negatives)
  Loc loc;
};

// ---- productions ----

struct Action {
  enum class Kind : std::uint8_t { SetOutput, WriteMemory, WriteDerived } kind = Kind::SetOutput;
  Index target = kNone;  // output index, or the state attribute index
  bool is_var = false;
  VarId var = kNone;
  Value value;
  Index behavior = kNone;  // the behavior this setting came from, if any
  Loc loc;
};

struct Production {
  enum class Kind : std::uint8_t { Operator, Rule, PreferenceCondition } kind = Kind::Operator;
  std::string name;
  std::string doc;
  Index tier = kNone;
  std::vector<Variable> vars;
  std::vector<Condition> conditions;
  std::vector<Action> actions;
  Loc loc;
};

struct Behavior {
  std::string name;
  std::string doc;
  std::vector<std::pair<Index, Value>> settings;  // output index, value
  Loc loc;
};

struct Preference {
  enum class Kind : std::uint8_t {
    Better, Indifferent, NumericIndifferent, Best, Worst, Reject, Require, Prohibit
  } kind = Kind::Better;
  Index left = kNone;   // operator (production index of an Operator)
  Index right = kNone;  // Better / Indifferent: the other operator (left > right)
  double weight = 0;    // NumericIndifferent
  Index when = kNone;   // production (Kind::PreferenceCondition) that must match, or kNone
  Loc loc;
};
const char* preference_kind_text(Preference::Kind k);

struct Policies {
  enum class Tie : std::uint8_t { KeepPrevious, First, Error } tie = Tie::KeepPrevious;
  enum class Conflict : std::uint8_t { KeepPrevious, Error } conflict = Conflict::KeepPrevious;
  bool none_keep_previous = false;  // on none keep-previous
  Index none_behavior = kNone;      // on none BEHAVIOR
  bool none_declared = false;
  Loc tie_loc, conflict_loc, none_loc;
};

struct UnitTest {
  struct Object {
    Index type = kNone;  // object type (an input)
    std::vector<std::pair<Index, Value>> attrs;
    Loc loc;
  };
  struct Step {
    enum class Kind : std::uint8_t { Given, ExpectOperator, ExpectOutput, ExpectImpasse } kind =
        Kind::Given;
    std::vector<Object> objects;
    std::optional<double> time;  // Given: the cycle's ^time (s), when set
    Index target = kNone;  // operator or output index
    Value value;           // ExpectOutput
    enum class Impasse : std::uint8_t { Tie, Conflict, None, ConstraintFailure } impasse =
        Impasse::Tie;
    std::vector<Index> candidates;
    Loc loc;
  };
  std::string name;
  std::vector<Step> steps;
  Loc loc;
};

struct Program {
  std::string module;
  std::string doc;
  std::vector<std::string> files;  // every file that contributed, main file first
  std::vector<EnumType> enums;
  std::vector<ObjectType> types;   // [0] is the state
  std::vector<Output> outputs;
  std::vector<Behavior> behaviors;
  std::vector<Production> productions;  // operators, rules and preference conditions
  std::vector<std::string> tiers;       // highest first
  std::vector<Preference> preferences;
  Policies policies;
  std::vector<UnitTest> tests;

  Index find_production(std::string_view name, Production::Kind kind) const;
  Index find_output(std::string_view name) const;
  std::vector<Index> operators() const;
  // A value as the author would write it: `0.4 m/s`, `open`, `true`.
  std::string format(const Value& v) const;
  std::string format(const Type& t) const;
  // A variable test's offset as written after the variable: "" for none,
  // " + 2 s", " - 0.5 m" (in the SI unit of the compared type `t`).
  std::string format_offset(const Type& t, double offset) const;
};

}  // namespace norm
