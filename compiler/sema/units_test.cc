#include "compiler/sema/units.h"

#include <doctest/doctest.h>

#include <numbers>

#include "tests/unit/test_util.h"

using namespace norm;

TEST_CASE("units parse to a dimension and a scale to SI") {
  CHECK(parse_unit("m")->dim == Dim::Length);
  CHECK(parse_unit("m/s")->dim == Dim::Speed);
  CHECK(parse_unit("m/s^2")->dim == Dim::Acceleration);
  CHECK(parse_unit("Hz")->dim == Dim::Frequency);
  CHECK(parse_unit("deg")->to_si == doctest::Approx(std::numbers::pi / 180));
  CHECK_FALSE(parse_unit("km").has_value());
  CHECK_FALSE(parse_unit("M").has_value());  // units are case-sensitive
  CHECK(dim_from_name("speed") == Dim::Speed);
  CHECK_FALSE(dim_from_name("velocity").has_value());
}

TEST_CASE("the unit checker converts values and rejects wrong dimensions") {
  auto ok = test::compile(std::string(test::kSchema) + R"(
const turn = 90 deg
memory { ^heading angle = turn }
operator far (state ^agent <a>) (<a> ^target true ^distance > 4 m) --> slowed
)");
  REQUIRE(ok.program);
  const auto& st = ok.program->types[0];
  const auto& heading = st.attrs[st.find("heading")];
  REQUIRE(heading.initial);
  CHECK(heading.initial->real == doctest::Approx(std::numbers::pi / 2));

  auto wrong = test::compile(std::string(test::kSchema) +
                             "operator far (state ^agent <a>) (<a> ^distance > 0.4 m/s) --> slowed\n");
  CHECK(wrong.codes() == std::vector<std::string>{"unit-mismatch"});
  CHECK(wrong.diags[0].message == "`0.4 m/s` is a speed, but ^distance is a length (m)");

  auto missing = test::compile(std::string(test::kSchema) +
                               "operator far (state ^agent <a>) (<a> ^distance > 4) --> slowed\n");
  CHECK(missing.codes() == std::vector<std::string>{"missing-unit"});
  CHECK(missing.diags[0].fixit == "4 m");

  auto unknown = test::compile(std::string(test::kSchema) +
                               "operator far (state ^agent <a>) (<a> ^distance > 4 mm) --> slowed\n");
  CHECK(unknown.codes() == std::vector<std::string>{"unknown-unit"});
  CHECK(unknown.diags[0].message == "unknown unit `mm`; did you mean `m`?");

  auto integer = test::compile(std::string(test::kSchema) +
                               "operator x (state ^agent <a>) (<a> ^id 1.5) --> slowed\n");
  CHECK(integer.codes() == std::vector<std::string>{"type-mismatch"});
}
