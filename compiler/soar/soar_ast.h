// The Soar productions `norm import soar` reads and `norm export soar`
// writes, as plain values: the subset of Soar 9.6's production syntax
// (manual, chapter 3) that operator code is written in. Locations point into
// the .soar file, so every message names FILE:LINE.
#pragma once

#include <string>
#include <vector>

#include "compiler/diag/source.h"

namespace norm::soar {

// A symbol, number, string or variable as written.
struct Sym {
  enum class Kind : unsigned char { Symbol, Int, Float, String, Var } kind = Kind::Symbol;
  std::string text;  // Symbol, String (unquoted), Var (without <>), the digits of a number
  double number = 0;  // Int, Float
  Loc loc;
  bool is_number() const { return kind == Kind::Int || kind == Kind::Float; }
};

// A value test: `open`, `<a>`, `> 4.0`, `<< a b >>`, `{ <x> > 2 }`.
struct Test {
  enum class Kind : unsigned char { Plain, Relation, Disjunction, Conjunction } kind = Kind::Plain;
  std::string rel;              // Relation: < <= > >= <> <=> =
  Sym operand;                  // Plain, Relation
  std::vector<Sym> disjuncts;   // Disjunction
  std::vector<Test> conjuncts;  // Conjunction
  Loc loc;
};

// One value test of an attribute, and whether it tests the acceptable
// preference (`^operator <o> +`).
struct ValueTest {
  Test test;
  bool acceptable = false;
};

// `^a.b.c test test +` or `-^a` (the attribute absent).
struct AttrTest {
  bool negated = false;
  std::vector<Sym> path;  // a.b.c: symbols
  std::vector<ValueTest> values;  // empty: any value
  Loc loc;
};

// `(state <s> ^...)`, `(<x> ^...)`, `-(...)`, `-{ ... }`.
struct Condition {
  enum class Kind : unsigned char { Positive, Negative, Conjunction } kind = Kind::Positive;
  bool state = false;  // written `(state <s> ...)`
  Test id;             // the identifier test (a variable, mostly)
  std::vector<AttrTest> attrs;
  std::vector<Condition> conjunction;  // Conjunction (a negated one)
  Loc loc;
};

// A right-hand value: a symbol, a variable, or `(+ <x> 2.0)`.
struct RhsValue {
  bool is_call = false;
  Sym value;                   // !is_call
  std::string function;        // is_call: + - * / and the named ones
  std::vector<RhsValue> args;  // is_call
  Loc loc;
};

// `value pref [referent]`: `<o> +`, `<o1> > <o2>`, `<o> = 0.3`, `<v> -`.
struct RhsPref {
  RhsValue value;
  std::string pref;  // "" (acceptable), + - ! ~ > < = & @
  bool binary = false;
  RhsValue referent;  // binary: `<o1> > <o2>`; `= 0.3`: the number
  bool numeric = false;  // `= NUMBER`
};

// `(<id> ^attr value pref ...)` or a call `(write ...)`.
struct Action {
  bool is_call = false;
  Sym id;
  struct Attr {
    std::vector<Sym> path;
    std::vector<RhsPref> values;
    Loc loc;
  };
  std::vector<Attr> attrs;
  RhsValue call;  // is_call
  Loc loc;
};

struct Production {
  std::string name;
  std::string doc;
  std::vector<std::string> flags;  // :o-support, :i-support, :default, ...
  std::vector<Condition> conditions;
  std::vector<Action> actions;
  Loc loc;  // of `sp`
  Loc name_loc;
};

}  // namespace norm::soar
