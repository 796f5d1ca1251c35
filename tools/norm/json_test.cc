#include "tools/norm/json.h"

#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

using norm::cli::Json;
using norm::cli::JsonLimits;
using norm::cli::parse_json;

namespace {

std::string error_of(const std::string& text, const JsonLimits& limits = {}) {
  Json j;
  std::string e;
  CHECK_FALSE(parse_json(text, j, e, limits));
  return e;
}

std::string string_of(const std::string& text) {
  Json j;
  std::string e;
  REQUIRE_MESSAGE(parse_json(text, j, e), e);
  REQUIRE(j.kind == Json::Kind::String);
  return j.text;
}

// Two trees the same, field by field (the oracle of the reuse test).
bool same(const Json& a, const Json& b) {
  if (a.kind != b.kind || a.text != b.text || a.items.size() != b.items.size() ||
      a.members.size() != b.members.size())
    return false;
  if (a.kind == Json::Kind::Bool && a.boolean != b.boolean) return false;
  if (a.kind == Json::Kind::Number && (a.number != b.number || a.integral != b.integral)) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (!same(a.items[i], b.items[i])) return false;
  for (std::size_t i = 0; i < a.members.size(); ++i)
    if (a.members[i].first != b.members[i].first || !same(a.members[i].second, b.members[i].second)) return false;
  return true;
}

}  // namespace

TEST_CASE("json: \\u escapes are four hex digits, never NUL, surrogates in pairs") {
  CHECK(string_of(R"("caf\u00e9")") == "caf\xc3\xa9");
  CHECK(string_of(R"("\u20AC")") == "\xe2\x82\xac");
  CHECK(string_of(R"("\ud83d\ude00")") == "\xf0\x9f\x98\x80");
  CHECK(error_of(R"("o\uZZZZ")") == "column 3: a \\u escape needs four hex digits");
  CHECK(error_of(R"("\u12")") == "column 2: a \\u escape needs four hex digits");
  CHECK(error_of(R"("a\u0000b")") == "column 3: \\u0000 (a NUL character) is not allowed in a string");
  CHECK(error_of(R"("\udc00")") == "column 2: a lone low surrogate in a \\u escape");
  CHECK(error_of(R"("\ud800x")") == "column 2: a high surrogate in a \\u escape must be followed by a low one");
  CHECK(error_of(R"("\ud800\u0041")") == "column 2: a high surrogate in a \\u escape must be followed by a low one");
}

TEST_CASE("json: the limits are checked as the text is read, each named") {
  JsonLimits small;
  small.max_values = 5;
  CHECK(error_of("[1,2,3,4,5]", small) == "column 10: more than the limit of 5 values");
  small.max_bytes = 4;
  CHECK(error_of("[1, 2]", small) == "column 1: the text is 6 bytes, over the limit of 4");
  std::string deep(70, '[');
  CHECK(error_of(deep).find("nested deeper than the limit of 64") != std::string::npos);
}

TEST_CASE("json: numbers as JSON writes them; out of range becomes infinite") {
  Json j;
  std::string e;
  REQUIRE(parse_json("[-0, 12, 1.5e3, 1e400, -1e400, 1e-400]", j, e));
  CHECK(j.items[1].integral);
  CHECK_FALSE(j.items[2].integral);
  CHECK(j.items[2].number == 1500);
  CHECK(j.items[3].number == HUGE_VAL);
  CHECK(j.items[4].number == -HUGE_VAL);
  CHECK(j.items[5].number == 0);
  CHECK(error_of("1e") == "column 1: bad number");
  CHECK(error_of("-") == "column 1: bad number");
}

// The fast path for plain decimals must give what from_chars (the general
// path, and the oracle here) gives, to the bit.
TEST_CASE("json: plain decimals read exactly as from_chars reads them") {
  std::uint64_t rng = 99;
  auto next = [&] {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return rng >> 11;
  };
  for (int k = 0; k < 200000; ++k) {
    std::string text = (next() % 4 == 0 ? "-" : "") + std::to_string(next() % 1000000);
    int decimals = static_cast<int>(next() % 12);
    if (decimals) {
      std::string frac = std::to_string(next() % 1000000000000ull);
      text += "." + std::string(static_cast<std::size_t>(std::max(0, decimals - static_cast<int>(frac.size()))), '0') +
              frac.substr(0, static_cast<std::size_t>(decimals));
    }
    Json j;
    std::string e;
    REQUIRE(parse_json(text, j, e));
    double want = 0;
    std::from_chars(text.data(), text.data() + text.size(), want);
    CAPTURE(text);
    REQUIRE(std::memcmp(&j.number, &want, sizeof want) == 0);
  }
}

TEST_CASE("json: a tree reused for the next line is that line's tree") {
  const char* lines[] = {
      R"({"a": [1, 2, {"x": "y"}], "b": "text", "c": {"d": true}})",
      R"({"a": 5})",
      R"([{"a": [1]}, "s", null, false])",
      R"({"b": [], "a": {}, "c": [[], [3]]})",
      R"("just a string")",
      R"({"a": [1, 2, {"x": "y", "z": [null]}], "b": "text", "c": {"d": true, "e": 1}})",
  };
  Json reused;
  for (const char* line : lines) {
    Json fresh;
    std::string e1, e2;
    REQUIRE(parse_json(line, fresh, e1));
    REQUIRE(parse_json(line, reused, e2));
    CAPTURE(line);
    CHECK(same(fresh, reused));
  }
}
