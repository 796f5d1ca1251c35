#include "compiler/syntax/parse.h"

#include <doctest/doctest.h>

using namespace norm;

namespace {

std::optional<ast::File> parse(const std::string& text, DiagnosticBag& bag) {
  static SourceManager sm;  // kept alive: the AST refers to file ids only
  FileId id = sm.add("t.norm", text);
  return parse_file(sm, id, bag);
}

}  // namespace

TEST_CASE("the AST keeps every construct with its source place") {
  DiagnosticBag bag;
  auto f = parse(R"(norm a.b "doc"
import std.proxemics
import "other.norm"
const d = -0.4 m/s^2
enum e { x, y z }
input agent multiple { ^target bool unique ^d length optional }
operator op in comfort "the doc"
  (state <s> ^agent <a> ^env.top << x y >>)
  (<a> ^d { > 1.2 m <= d <x> })
  -(<a> ^target true)
  -{ (state ^agent <b>) (<b> ^d < <x>) }
--> slowed (^max-speed 1 m/s) (<s> ^last <x>)
prefer op > other when (state ^agent <q>)
prefer op = 0.5
prefer op best
prefer op !
tiers a > b > c
on tie first
test "t" { given (agent ^target true) expect op expect ^max-speed 1 m/s expect impasse tie { a b } }
)",
                 bag);
  REQUIRE(f);
  CHECK(bag.all().empty());
  CHECK(f->module->text == "a.b");
  CHECK(f->doc == "doc");
  REQUIRE(f->decls.size() == 13);

  auto& imp = std::get<ast::Import>(f->decls[0]);
  CHECK(imp.module == "std.proxemics");
  CHECK_FALSE(imp.is_path);
  CHECK(std::get<ast::Import>(f->decls[1]).is_path);

  auto& c = std::get<ast::Const>(f->decls[2]);
  CHECK(c.value.number.number == doctest::Approx(-0.4));
  CHECK(c.value.number.unit == "m/s^2");
  CHECK(c.loc.line == 4);

  auto& e = std::get<ast::Enum>(f->decls[3]);
  CHECK(e.values.size() == 3);

  auto& in = std::get<ast::Schema>(f->decls[4]);
  CHECK(in.modifier->text == "multiple");
  CHECK(in.attrs[1].modifiers[0].text == "optional");

  auto& op = std::get<ast::Production>(f->decls[5]);
  CHECK(op.name.text == "op");
  CHECK(op.tier->text == "comfort");
  CHECK(op.doc == "the doc");
  REQUIRE(op.conditions.size() == 4);
  CHECK(op.conditions[0].on_state);
  CHECK(op.conditions[0].id->name == "s");
  CHECK(op.conditions[0].attrs[1].path.size() == 2);
  CHECK(op.conditions[0].attrs[1].tests[0].is_disjunction);
  CHECK(op.conditions[1].attrs[0].tests.size() == 3);  // conjunctive test
  CHECK(op.conditions[1].attrs[0].tests[0].rel == ast::Relation::Gt);
  CHECK(op.conditions[2].kind == ast::Condition::Kind::NegatedPattern);
  CHECK(op.conditions[3].kind == ast::Condition::Kind::NegatedConjunction);
  CHECK(op.conditions[3].conjunction.size() == 2);
  REQUIRE(op.actions.size() == 3);
  CHECK(op.actions[0].kind == ast::Action::Kind::Behavior);
  CHECK_FALSE(op.actions[1].id.has_value());
  CHECK(op.actions[2].id->name == "s");
  CHECK(op.loc.line == 7);
  CHECK(op.name.loc.col == 10);

  auto& p1 = std::get<ast::Preference>(f->decls[6]);
  CHECK(p1.kind == ast::Preference::Kind::Better);
  CHECK(p1.when.size() == 1);
  CHECK(std::get<ast::Preference>(f->decls[7]).kind == ast::Preference::Kind::NumericIndifferent);
  CHECK(std::get<ast::Preference>(f->decls[8]).unary.text == "best");
  CHECK(std::get<ast::Preference>(f->decls[9]).unary.text == "require");
  CHECK(std::get<ast::Tiers>(f->decls[10]).order.size() == 3);
  CHECK(std::get<ast::Policy>(f->decls[11]).choice.text == "first");
  auto& t = std::get<ast::Test>(f->decls[12]);
  CHECK(t.steps.size() == 4);
  CHECK(t.steps[3].candidates.size() == 2);
}

TEST_CASE("columns count code points, not bytes") {
  DiagnosticBag bag;
  auto f = parse("const é = 1\n", bag);  // é is not a name character
  CHECK_FALSE(f);
  REQUIRE(!bag.all().empty());
  CHECK(bag.all()[0].code == "bad-character");
  CHECK(bag.all()[0].loc.col == 7);
}

TEST_CASE("one typo gives one error") {
  DiagnosticBag bag;
  auto f = parse(R"(enum e { a b }
operator x (state ^e a) slowed
operator y (state ^e b) --> slowed
operator z (state ^e b) --> slowed
)",
                 bag);
  CHECK_FALSE(f);
  REQUIRE(bag.all().size() == 1);
  CHECK(bag.all()[0].message == "expected `-->` after the conditions of operator `x`, found `slowed` (the actions follow `-->`: "
        "`... ) --> slowed`)");
}
