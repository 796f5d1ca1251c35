#include "tools/norm/json.h"

#include "compiler/diag/printable.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace norm::cli {
namespace {

class Parser {
 public:
  Parser(const std::string& t, const JsonLimits& limits) : t_(t), limits_(limits) {}
  bool run(Json& out, std::string& error) {
    bool ok = t_.size() <= limits_.max_bytes ||
              fail("the text is " + std::to_string(t_.size()) + " bytes, over the limit of " +
                   std::to_string(limits_.max_bytes));
    ok = ok && value(out, 0) && (ws(), at_ == t_.size() || fail("unexpected text after the value"));
    if (!ok) error = "column " + std::to_string(err_at_ + 1) + ": " + err_;
    return ok;
  }

 private:
  bool fail(std::string what) {
    if (err_.empty()) {
      err_ = std::move(what);
      err_at_ = at_;
    }
    return false;
  }
  // not std::isdigit: that asks the locale, once a character
  static bool digit(char c) { return static_cast<unsigned char>(c - '0') < 10; }
  // The scanning loops work on local copies of the position and the text's
  // bounds: the compiler keeps them in registers (a store through a char
  // pointer could otherwise alias the members).
  void ws() {
    const char* s = t_.data();
    std::size_t i = at_, n = t_.size();
    while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
    at_ = i;
  }
  // [-]digits[.digits] with at most 15 significant digits and 22 after the
  // point, as the records' metrics are written: the digits as an integer
  // (exact below 2^53) divided by an exact power of ten is the correctly
  // rounded value (Clinger's fast path), so from_chars is not needed.
  static bool exact_decimal(const char* p, const char* end, double& out) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    bool negative = p < end && *p == '-';
    if (negative) ++p;
    std::uint64_t m = 0;
    int digits = 0, after = -1;  // after: digits after the point (-1: no point yet)
    for (; p < end; ++p) {
      if (*p == '.') {
        if (after >= 0) return false;
        after = 0;
        continue;
      }
      if (!digit(*p)) return false;  // an exponent: the general path
      if (m != 0 || *p != '0') ++digits;
      m = m * 10 + static_cast<std::uint64_t>(*p - '0');
      if (after >= 0) ++after;
      if (digits > 15 || after > 22) return false;
    }
    double value = static_cast<double>(m) / kPow10[after < 0 ? 0 : after];
    out = negative ? -value : value;
    return true;
  }
  // Past the digits from `i`.
  static std::size_t digits_from(const char* s, std::size_t i, std::size_t n) {
    while (i < n && digit(s[i])) ++i;
    return i;
  }
  bool word(const char* w) {
    std::size_t n = std::char_traits<char>::length(w);
    if (t_.compare(at_, n, w) != 0) return false;
    at_ += n;
    return true;
  }
  bool value(Json& v, int depth) {
    if (depth > limits_.max_depth)
      return fail("nested deeper than the limit of " + std::to_string(limits_.max_depth));
    if (++values_ > limits_.max_values)
      return fail("more than the limit of " + std::to_string(limits_.max_values) + " values");
    ws();
    if (at_ >= t_.size()) return fail("expected a value, found the end of the line");
    char c = t_[at_];
    // `v` may hold an earlier line's value: its storage is reused, its contents not
    v.text.clear();
    if (c != '[') v.items.clear();
    if (c != '{') v.members.clear();
    v.integral = false;
    if ((c >= '0' && c <= '9') || (c == '-' && !(at_ + 1 < t_.size() && t_[at_ + 1] == 'I'))) return number(v);
    if (c == '{') return object(v, depth);
    if (c == '[') return array(v, depth);
    if (c == '"') {
      v.kind = Json::Kind::String;
      return string(v.text);
    }
    if (word("true")) return v.kind = Json::Kind::Bool, v.boolean = true, true;
    if (word("false")) return v.kind = Json::Kind::Bool, v.boolean = false, true;
    if (word("null")) return v.kind = Json::Kind::Null, true;
    if (word("NaN")) return v.kind = Json::Kind::Number, v.number = std::numeric_limits<double>::quiet_NaN(), true;
    if (word("Infinity")) return v.kind = Json::Kind::Number, v.number = HUGE_VAL, true;
    if (word("-Infinity")) return v.kind = Json::Kind::Number, v.number = -HUGE_VAL, true;
    return fail("expected a value, found `" + printable(std::string(1, c), false) + "`");
  }
  bool number(Json& v) {
    const char* s = t_.data();
    std::size_t start = at_, i = at_, n = t_.size();
    if (s[i] == '-') ++i;
    std::size_t int_start = i;
    i = digits_from(s, i, n);
    bool digits = i > int_start, integral = true;
    if (i < n && s[i] == '.') integral = false, i = digits_from(s, i + 1, n);
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
      integral = false;
      ++i;
      if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
      i = digits_from(s, i, n);
    }
    at_ = i;
    if (!digits) {
      at_ = start;
      return fail("bad number");
    }
    v.kind = Json::Kind::Number;
    v.integral = integral;
    if (exact_decimal(s + start, s + i, v.number)) return true;
    // from_chars: no copy of the digits, no locale; out of range gives
    // errc::result_out_of_range, which strtod would have made +-HUGE_VAL or 0
    auto [end, ec] = std::from_chars(t_.data() + start, t_.data() + at_, v.number);
    if (ec == std::errc::result_out_of_range)
      v.number = std::strtod(std::string(t_, start, at_ - start).c_str(), nullptr);
    else if (ec != std::errc() || end != t_.data() + at_)
      return at_ = start, fail("bad number");
    return true;
  }
  bool string(std::string& out) {
    ++at_;  // "
    while (at_ < t_.size() && t_[at_] != '"') {
      // a run of plain characters at once
      const char* s = t_.data();
      std::size_t run = at_, n = t_.size();
      while (run < n && s[run] != '"' && s[run] != '\\' && static_cast<unsigned char>(s[run]) >= 0x20) ++run;
      if (run > at_) {
        out.append(t_, at_, run - at_);
        at_ = run;
        continue;
      }
      char c = t_[at_++];
      if (static_cast<unsigned char>(c) < 0x20) return --at_, fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= t_.size()) break;
      char e = t_[at_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u':
          if (!unicode_escape(out)) return false;
          break;
        default: return at_ -= 2, fail(std::string("bad escape \\") + printable(std::string(1, e), false));
      }
    }
    if (at_ >= t_.size()) return fail("unterminated string");
    ++at_;
    return true;
  }
  // Four hex digits after `\u`; -1 when they are not.
  long hex4() {
    if (at_ + 4 > t_.size()) return -1;
    long cp = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      char h = t_[at_ + i];
      int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
      if (d < 0) return -1;
      cp = cp * 16 + d;
    }
    at_ += 4;
    return cp;
  }
  // `\u` XXXX (at_ just after the `u`) as UTF-8; a high surrogate must be
  // followed by `\u` and a low one.
  bool unicode_escape(std::string& out) {
    std::size_t start = at_ - 2;
    long cp = hex4();
    if (cp < 0) return at_ = start, fail("a \\u escape needs four hex digits");
    if (cp == 0) return at_ = start, fail("\\u0000 (a NUL character) is not allowed in a string");
    if (cp >= 0xdc00 && cp <= 0xdfff) return at_ = start, fail("a lone low surrogate in a \\u escape");
    if (cp >= 0xd800 && cp <= 0xdbff) {
      long lo = t_.compare(at_, 2, "\\u") == 0 ? (at_ += 2, hex4()) : -1;
      if (lo < 0xdc00 || lo > 0xdfff)
        return at_ = start, fail("a high surrogate in a \\u escape must be followed by a low one");
      cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
    }
    auto byte = [&](long b) { out += static_cast<char>(b); };
    if (cp < 0x80) {
      byte(cp);
    } else if (cp < 0x800) {
      byte(0xc0 | (cp >> 6)), byte(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      byte(0xe0 | (cp >> 12)), byte(0x80 | ((cp >> 6) & 0x3f)), byte(0x80 | (cp & 0x3f));
    } else {
      byte(0xf0 | (cp >> 18)), byte(0x80 | ((cp >> 12) & 0x3f)), byte(0x80 | ((cp >> 6) & 0x3f)),
          byte(0x80 | (cp & 0x3f));
    }
    return true;
  }
  bool array(Json& v, int depth) {
    v.kind = Json::Kind::Array;
    ++at_;
    ws();
    std::size_t n = 0;
    if (at_ < t_.size() && t_[at_] == ']') return v.items.clear(), ++at_, true;
    while (true) {
      if (n == v.items.size()) v.items.emplace_back();
      if (!value(v.items[n++], depth + 1)) return false;
      ws();
      if (at_ < t_.size() && t_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < t_.size() && t_[at_] == ']') return v.items.resize(n), ++at_, true;
      return fail("expected `,` or `]` in an array");
    }
  }
  bool object(Json& v, int depth) {
    v.kind = Json::Kind::Object;
    ++at_;
    ws();
    std::size_t n = 0;
    if (at_ < t_.size() && t_[at_] == '}') return v.members.clear(), ++at_, true;
    while (true) {
      ws();
      if (at_ >= t_.size() || t_[at_] != '"') return fail("expected a key (a string) in an object");
      if (n == v.members.size()) v.members.emplace_back();
      JsonMember& m = v.members[n++];
      m.first.clear();
      if (!string(m.first)) return false;
      ws();
      if (at_ >= t_.size() || t_[at_] != ':') return fail("expected `:` after an object key");
      ++at_;
      if (!value(m.second, depth + 1)) return false;
      ws();
      if (at_ < t_.size() && t_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < t_.size() && t_[at_] == '}') return v.members.resize(n), ++at_, true;
      return fail("expected `,` or `}` in an object");
    }
  }

  const std::string& t_;
  const JsonLimits& limits_;
  std::size_t at_ = 0, err_at_ = 0, values_ = 0;
  std::string err_;
};

}  // namespace

bool parse_json(const std::string& text, Json& out, std::string& error, const JsonLimits& limits) {
  return Parser(text, limits).run(out, error);
}

bool JsonLines::parse(const std::string& line, std::string& error) {
  // A tree holds storage only for text parsed since it was last made anew:
  // made anew every few MiB, its memory stays within a few times that
  // however hostile the lines (each could grow another slot).
  if (since_reset_ > kResetBytes) tree_ = Json{}, since_reset_ = 0;
  since_reset_ += line.size();
  return parse_json(line, tree_, error, limits_);
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace norm::cli
