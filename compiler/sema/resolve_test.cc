// The resolver: names across imports, the schema, variables and actions.
#include <doctest/doctest.h>

#include "tests/unit/test_util.h"

using namespace norm;
using test::compile;
using test::kSchema;

TEST_CASE("the stdlib resolves and the thesis norms check clean") {
  auto r = compile(R"(import std.perception
import std.proxemics
operator pursuit (state ^environment.topology open ^agent <a>)
  (<a> ^target true ^distance > social-zone) --> (^max-speed walking-speed)
)");
  REQUIRE(r.program);
  CHECK(r.diags.empty());
  const Program& p = *r.program;
  Index op = p.find_production("pursuit", Production::Kind::Operator);
  REQUIRE(op != kNone);
  const Production& pr = p.productions[op];
  // The dotted path became its own pattern on an anonymous variable.
  CHECK(pr.conditions.size() == 3);
  CHECK(pr.actions.size() == 1);
  CHECK(pr.actions[0].value.real == doctest::Approx(1.0));
  CHECK(p.files.size() == 3);
}

TEST_CASE("unknown names get a did-you-mean") {
  auto r = compile(std::string(kSchema) +
                   "operator a (state ^agent <a>) (<a> ^interaction folowing) --> slowd\n");
  CHECK(r.codes() == std::vector<std::string>{"unknown-value", "unknown-behavior"});
  CHECK(r.diags[0].message == "`folowing` is not a value of enum `interaction`; did you mean `following`?");
  CHECK(r.diags[1].message == "unknown behavior `slowd`; did you mean `slowed`?");

  auto m = compile("import std.proxemic\n");
  CHECK(m.codes() == std::vector<std::string>{"unknown-module"});
  CHECK(m.diags[0].message == "no standard module `std.proxemic`; did you mean `std.proxemics`?");
}

TEST_CASE("variables bind in any order and must connect to the state") {
  auto ok = compile(std::string(kSchema) + R"(
operator closer (<b> ^distance < <d>) (state ^agent <a> ^agent <b>) (<a> ^target true ^distance <d>)
--> slowed
)");
  REQUIRE(ok.program);
  auto loose = compile(std::string(kSchema) + "operator x (<a> ^target true) --> slowed\n");
  CHECK(loose.codes() == std::vector<std::string>{"disconnected-condition"});

  auto neg = compile(std::string(kSchema) + "operator x (state ^agent <a>) -(<b> ^target true) --> slowed\n");
  CHECK(neg.codes() == std::vector<std::string>{"unbound-variable"});

  auto act = compile(std::string(kSchema) +
                     "memory { ^last length }\n"
                     "operator x (state <s> ^agent <a>) -{ (state ^agent <b>) (<b> ^distance <d>) } "
                     "--> (<s> ^last <d>)\n");
  CHECK(act.codes() == std::vector<std::string>{"unbound-variable"});

  auto types = compile(std::string(kSchema) +
                       "operator x (state ^agent <a>) (<a> ^distance <d> ^id <d>) --> slowed\n");
  CHECK(types.codes() == std::vector<std::string>{"variable-type-mismatch"});
}

TEST_CASE("actions write only what they may") {
  auto r = compile(std::string(kSchema) + R"(
derived { ^far bool }
memory  { ^count int = 0 }
rule r (state <s> ^agent <a>) (<a> ^distance > 4 m) --> (<s> ^far true) (<s> ^count 1) (^max-speed 1 m/s)
operator o (state <s> ^far true) --> (<s> ^far false) (<s> ^count 2) (<s> ^topology open)
)");
  CHECK(r.codes() == std::vector<std::string>{"not-writable", "not-writable", "not-writable",
                                              "unknown-attribute"});
}

TEST_CASE("duplicates point at the first declaration") {
  auto r = compile("enum e { a, b, a }\nenum e { c }\n");
  REQUIRE(r.diags.size() == 2);
  CHECK(r.diags[0].code == "duplicate-name");
  CHECK(r.diags[0].notes.at(0).message == "first declared here");
  CHECK(r.diags[0].notes.at(0).loc.line == 1);
}
