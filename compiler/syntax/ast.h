// The syntax tree of one .norm file: plain value types with source ranges.
// Nothing here knows about ANTLR; names are unresolved strings. Trees compare
// with == (the two parsers' trees are compared in descent_test.cc). The checker
// (compiler/sema) turns a set of these into a checked Program.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compiler/diag/source.h"
#include "compiler/syntax/few.h"

namespace norm::ast {

struct Name {
  std::string text;
  Loc loc;
  friend bool operator==(const Name&, const Name&) = default;
};

// A number with its unit as written ("0.4 m/s"); unit == "" when none.
struct Quantity {
  double number = 0;
  bool is_integer = false;  // written without '.' or exponent
  std::string number_text;
  std::string unit;
  Loc loc;       // the whole quantity
  Loc unit_loc;  // the unit alone
  friend bool operator==(const Quantity&, const Quantity&) = default;
};

struct Value {
  enum class Kind { Number, Bool, String, Symbol } kind = Kind::Symbol;
  Quantity number;
  bool boolean = false;
  std::string text;  // the string's contents, or the symbol
  Loc loc;
  friend bool operator==(const Value&, const Value&) = default;
};

struct Var {
  std::string name;  // without the angle brackets
  Loc loc;
  friend bool operator==(const Var&, const Var&) = default;
};

enum class Relation { Eq, Ne, Lt, Le, Gt, Ge, SameType };
const char* relation_text(Relation r);

// An optional part kept out of line, so that the many nodes without it stay
// small (a simple test with its offset in place was 448 bytes, and a large
// base has hundreds of thousands). Copies are deep; == compares contents.
template <class T>
class Box {
 public:
  Box() = default;
  Box(const Box& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
  Box(Box&&) noexcept = default;
  Box& operator=(const Box& o) {
    p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
    return *this;
  }
  Box& operator=(Box&&) noexcept = default;
  Box& operator=(T v) {
    p_ = std::make_unique<T>(std::move(v));
    return *this;
  }
  explicit operator bool() const { return p_ != nullptr; }
  const T& operator*() const { return *p_; }
  const T* operator->() const { return p_.get(); }
  friend bool operator==(const Box& a, const Box& b) { return a.p_ ? b.p_ && *a.p_ == *b.p_ : !b.p_; }

 private:
  std::unique_ptr<T> p_;
};

// `operand + number` or `operand - number` on a comparison's right side.
struct Offset {
  bool minus = false;
  Value amount;  // a number with its unit, or a constant's name
  Loc loc;  // the operator and the amount
  friend bool operator==(const Offset&, const Offset&) = default;
};

// One test on an attribute's value: relation and operand, or a disjunction.
struct SimpleTest {
  bool is_disjunction = false;
  Relation rel = Relation::Eq;
  bool has_relation = false;  // written explicitly
  std::variant<Var, Value> operand;
  Box<Offset> offset;  // `<t> + 2 s`; `2 s + <t>` is stored the same way
  std::vector<Value> disjuncts;
  Loc loc;
  friend bool operator==(const SimpleTest&, const SimpleTest&) = default;
};

struct AttrTest {
  Few<Name> path;         // ^environment.density: two names
  Few<SimpleTest> tests;  // more than one: a conjunctive test { ... }
  Loc loc;
  friend bool operator==(const AttrTest&, const AttrTest&) = default;
};

struct Condition {
  enum class Kind { Pattern, NegatedPattern, NegatedConjunction } kind = Kind::Pattern;
  // Pattern: (state <s> ^...) or (<v> ^...)
  bool on_state = false;
  std::optional<Var> id;
  Few<AttrTest> attrs;
  std::vector<Condition> conjunction;  // NegatedConjunction
  Loc loc;
  friend bool operator==(const Condition&, const Condition&) = default;
};

struct ActionAttr {
  Name attr;
  std::variant<Var, Value> value;
  Loc loc;
  friend bool operator==(const ActionAttr&, const ActionAttr&) = default;
};

struct Action {
  enum class Kind { Behavior, Write } kind = Kind::Write;
  Name behavior;
  bool on_state = false;   // (state ^x ...) or (<s> ^x ...) with <s> bound to state
  std::optional<Var> id;   // absent and !on_state: an output setting
  std::vector<ActionAttr> attrs;
  Loc loc;
  friend bool operator==(const Action&, const Action&) = default;
};

struct AttrDecl {
  Name attr;
  Name type;
  std::vector<Name> modifiers;  // "unique"
  std::optional<Value> default_value;
  Loc loc;
  friend bool operator==(const AttrDecl&, const AttrDecl&) = default;
};

struct Import {
  std::string module;  // "std.proxemics", or the path when quoted
  bool is_path = false;
  Loc loc;
  friend bool operator==(const Import&, const Import&) = default;
};

struct Const {
  Name name;
  Value value;
  Loc loc;
  friend bool operator==(const Const&, const Const&) = default;
};

struct Enum {
  Name name;
  std::vector<Name> values;
  Loc loc;
  friend bool operator==(const Enum&, const Enum&) = default;
};

// input NAME [multiple] { ... }, derived { ... }, memory { ... }, output { ... }
struct Schema {
  enum class Kind { Input, Derived, Memory, Output } kind = Kind::Input;
  Name name;  // inputs only
  std::optional<Name> modifier;  // "multiple"
  std::vector<AttrDecl> attrs;
  Loc loc;
  friend bool operator==(const Schema&, const Schema&) = default;
};

struct Setting {
  Name attr;
  Value value;
  Loc loc;
  friend bool operator==(const Setting&, const Setting&) = default;
};

struct Behavior {
  Name name;
  std::string doc;
  std::vector<Setting> settings;
  Loc loc;
  friend bool operator==(const Behavior&, const Behavior&) = default;
};

struct Production {
  enum class Kind { Operator, Rule } kind = Kind::Operator;
  Name name;
  std::optional<Name> tier;
  std::string doc;
  std::vector<Condition> conditions;
  std::vector<Action> actions;
  Loc loc;
  Loc arrow;
  friend bool operator==(const Production&, const Production&) = default;
};

struct Preference {
  enum class Kind { Better, Worse, Indifferent, NumericIndifferent, Unary } kind = Kind::Better;
  Name left;
  Name right;         // binary kinds
  Name unary;         // best, worst, reject, require, prohibit
  Quantity weight;    // NumericIndifferent
  std::vector<Condition> when;
  Loc loc;
  friend bool operator==(const Preference&, const Preference&) = default;
};

struct Tiers {
  std::vector<Name> order;  // highest first
  Loc loc;
  friend bool operator==(const Tiers&, const Tiers&) = default;
};

struct Policy {
  Name situation;  // tie, conflict, none
  Name choice;     // keep-previous, first, error, or a behavior (none)
  Loc loc;
  friend bool operator==(const Policy&, const Policy&) = default;
};

struct GivenObject {
  Name type;
  std::vector<Setting> attrs;
  Loc loc;
  friend bool operator==(const GivenObject&, const GivenObject&) = default;
};

struct TestStep {
  enum class Kind { Given, ExpectOperator, ExpectOutput, ExpectImpasse } kind = TestStep::Kind::Given;
  std::vector<GivenObject> objects;  // Given
  std::optional<Quantity> at;        // Given: `given at 2.5 s`, the cycle's ^time
  Name name;                         // operator, output attribute, or impasse kind
  std::optional<Value> value;        // ExpectOutput
  std::vector<Name> candidates;      // ExpectImpasse { a b }
  Loc loc;
  friend bool operator==(const TestStep&, const TestStep&) = default;
};

struct Test {
  std::string name;
  std::vector<TestStep> steps;
  Loc loc;
  friend bool operator==(const Test&, const Test&) = default;
};

// pragma warning CODE off|note|warning|error
struct Pragma {
  Name kind;  // "warning"
  Name code;
  Name level;
  Loc loc;
  friend bool operator==(const Pragma&, const Pragma&) = default;
};

using Decl = std::variant<Import, Const, Enum, Schema, Behavior, Production, Preference, Tiers,
                          Policy, Test, Pragma>;

struct File {
  FileId file = kNoFile;
  std::optional<Name> module;  // norm NAME "doc"
  std::string doc;
  std::vector<Decl> decls;
  friend bool operator==(const File&, const File&) = default;
};

}  // namespace norm::ast
