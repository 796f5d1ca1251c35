// A small JSON reader for perception frames (`norm run --facts`): objects,
// arrays, strings, numbers, true/false/null, plus the NaN and Infinity that
// Python's json module writes (so that they reach the schema check and get
// a clear error instead of a parse failure). Errors carry the column.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace norm::cli {

struct Json {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool boolean = false;
  double number = 0;
  bool integral = false;  // written without a fraction or exponent
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;  // in file order
};

// Parses one JSON value filling the whole text; on failure returns false
// with `error` ("column 12: expected `:` after an object key").
bool parse_json(const std::string& text, Json& out, std::string& error);
// JSON text of a string (quotes and escapes).
std::string json_quote(const std::string& s);

}  // namespace norm::cli
