// A small JSON reader for perception frames (`norm run --facts`) and run
// records (`norm experiment merge`): objects, arrays, strings, numbers,
// true/false/null, plus the NaN and Infinity that Python's json module
// writes (so that they reach the schema check and get a clear error
// instead of a parse failure). Errors carry the column. The reader is
// linear in its input and bounded: a text over `max_bytes`, more than
// `max_values` values or nesting deeper than `max_depth` is refused before
// the tree grows, with the limit named.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace norm::cli {

struct JsonMember;

struct Json {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool boolean = false;
  double number = 0;
  bool integral = false;  // written without a fraction or exponent
  std::string text;
  std::vector<Json> items;
  std::vector<JsonMember> members;  // in file order
};

// A key and its value (`first`, `second`, as a pair's, so that
// `for (auto& [k, v] : j.members)` reads naturally).
struct JsonMember {
  std::string first;
  Json second;
};

struct JsonLimits {
  std::size_t max_bytes = std::size_t{32} << 20;  // one frame or record line: 32 MiB
  std::size_t max_values = 2'000'000;             // values of every kind, nested ones included
  int max_depth = 64;
};

// Parses one JSON value filling the whole text; on failure returns false
// with `error` ("column 12: expected `:` after an object key"). A `\u`
// escape must be four hex digits naming a character other than NUL
// (surrogate pairs joined into one character, lone halves refused).
// `out` is overwritten; its storage is reused, so a reader of many lines
// that passes the same Json each time allocates little after the first.
bool parse_json(const std::string& text, Json& out, std::string& error, const JsonLimits& limits = {});
// One line after another into one tree, which keeps its storage from line
// to line (a reader of many similar lines allocates little after the
// first) but is made anew after every kResetBytes of text, so that what it
// keeps stays bounded.
class JsonLines {
 public:
  explicit JsonLines(const JsonLimits& limits = {}) : limits_(limits) {}
  bool parse(const std::string& line, std::string& error);
  const Json& value() const { return tree_; }

 private:
  static constexpr std::size_t kResetBytes = std::size_t{4} << 20;
  JsonLimits limits_;
  Json tree_;
  std::size_t since_reset_ = 0;
};

// JSON text of a string (quotes and escapes).
std::string json_quote(const std::string& s);

}  // namespace norm::cli
