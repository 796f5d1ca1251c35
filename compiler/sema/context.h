// Private to the checker: the state the passes share while they turn the
// modules' ASTs into one Program. Each pass is one function in its own file;
// pipeline.cc orders them.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/diag/diagnostic.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/ast.h"

namespace norm::sema {

struct Module {
  std::string name;  // "std.proxemics", or the path
  std::string path;  // as printed in diagnostics
  ast::File ast;
};

// Where a name was declared, for "first declared here" notes.
struct Declared {
  Index index = kNone;
  Loc loc;
};

struct Context {
  SourceManager& sm;
  DiagnosticBag& diags;
  std::vector<Module> modules;  // imports before their importers; the main file last
  Program program;

  // Namespaces (each name unique within its own).
  std::map<std::string, Declared, std::less<>> enums, consts, inputs, behaviors, tiers, tests;
  // Hashed, not ordered: a large base has one per operator, and each
  // production and each preference looks its names up here (in a tree of
  // 10,000 names, a dozen nodes from all over the heap each time). Nothing
  // lists these names in order.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, Declared, NameHash, std::equal_to<>> productions;
  std::map<std::string, const ast::Const*, std::less<>> const_decls;

  Context(SourceManager& s, DiagnosticBag& d) : sm(s), diags(d) {}

  // Visits every declaration of type T in every module, in order.
  template <typename T, typename F>
  void each(F&& f) const {
    for (const Module& m : modules)
      for (const ast::Decl& d : m.ast.decls)
        if (const T* x = std::get_if<T>(&d)) f(*x);
  }

  static std::vector<std::string> keys(const std::map<std::string, Declared, std::less<>>& m);
  void duplicate(const char* what, const ast::Name& name, const Loc& first);
};

// Resolves a written value against the type it must have. Reports
// type-mismatch, unit-mismatch, missing-unit, unknown-value, unknown-constant
// with `subject` naming the place ("^distance", "output ^max-speed").
std::optional<Value> resolve_value(Context& cx, const ast::Value& v, const Type& expected,
                                   const std::string& subject);
// "a length (m)", "an int", "one of enum `topology`", "an object (`agent`)".
std::string describe_type(const Program& p, const Type& t);
// Resolves a type name: bool, int, string, a dimension, or an enum.
std::optional<Type> resolve_type(Context& cx, const ast::Name& name);

// Program::find_production through the declared names (a map) instead of
// a walk over every production: preferences and tests name operators, so
// the walk made checking a large base quadratic.
inline Index find_production(const Context& cx, std::string_view name, Production::Kind kind) {
  auto it = cx.productions.find(name);
  if (it != cx.productions.end() && it->second.index != kNone &&
      cx.program.productions[it->second.index].kind == kind)
    return it->second.index;
  return cx.program.find_production(name, kind);  // not declared so, or not checked: the walk decides
}

// The passes, in the order pipeline.cc runs them.
void declare_names(Context& cx);
void build_schema(Context& cx);
void check_productions(Context& cx);
void check_preferences(Context& cx);
void check_tests(Context& cx);
void lint(Context& cx);
void apply_pragmas(Context& cx);

// Shared with check_preferences (conditions of `when` clauses).
// `scope` receives the variables that positive conditions bind.
Production check_conditions(Context& cx, Production::Kind kind, const std::string& name,
                            const std::vector<ast::Condition>& conditions, Loc loc,
                            std::map<std::string, VarId>* scope = nullptr);

}  // namespace norm::sema
