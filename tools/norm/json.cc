#include "tools/norm/json.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace norm::cli {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}
  bool run(Json& out, std::string& error) {
    bool ok = value(out, 0) && (ws(), at_ == t_.size() || fail("unexpected text after the value"));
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
  void ws() {
    while (at_ < t_.size() && (t_[at_] == ' ' || t_[at_] == '\t' || t_[at_] == '\r' || t_[at_] == '\n')) ++at_;
  }
  bool word(const char* w) {
    std::size_t n = std::char_traits<char>::length(w);
    if (t_.compare(at_, n, w) != 0) return false;
    at_ += n;
    return true;
  }
  bool value(Json& v, int depth) {
    if (depth > 64) return fail("nested too deeply");
    ws();
    if (at_ >= t_.size()) return fail("expected a value, found the end of the line");
    char c = t_[at_];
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
    if (c == '-' || (c >= '0' && c <= '9')) return number(v);
    return fail(std::string("expected a value, found `") + c + "`");
  }
  bool number(Json& v) {
    std::size_t start = at_;
    if (t_[at_] == '-') ++at_;
    bool digits = false, integral = true;
    while (at_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[at_]))) ++at_, digits = true;
    if (at_ < t_.size() && t_[at_] == '.') {
      integral = false;
      ++at_;
      while (at_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[at_]))) ++at_;
    }
    if (at_ < t_.size() && (t_[at_] == 'e' || t_[at_] == 'E')) {
      integral = false;
      ++at_;
      if (at_ < t_.size() && (t_[at_] == '+' || t_[at_] == '-')) ++at_;
      while (at_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[at_]))) ++at_;
    }
    if (!digits) {
      at_ = start;
      return fail("bad number");
    }
    v.kind = Json::Kind::Number;
    v.integral = integral;
    v.number = std::strtod(t_.substr(start, at_ - start).c_str(), nullptr);
    return true;
  }
  bool string(std::string& out) {
    ++at_;  // "
    while (at_ < t_.size() && t_[at_] != '"') {
      char c = t_[at_++];
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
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
        case 'u': {
          if (at_ + 4 > t_.size()) return fail("bad \\u escape");
          unsigned cp = static_cast<unsigned>(std::strtoul(t_.substr(at_, 4).c_str(), nullptr, 16));
          at_ += 4;
          if (cp < 0x80) out += static_cast<char>(cp);
          else if (cp < 0x800) out += static_cast<char>(0xc0 | (cp >> 6)), out += static_cast<char>(0x80 | (cp & 0x3f));
          else
            out += static_cast<char>(0xe0 | (cp >> 12)), out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f)),
                out += static_cast<char>(0x80 | (cp & 0x3f));
          break;
        }
        default: return fail(std::string("bad escape \\") + e);
      }
    }
    if (at_ >= t_.size()) return fail("unterminated string");
    ++at_;
    return true;
  }
  bool array(Json& v, int depth) {
    v.kind = Json::Kind::Array;
    ++at_;
    ws();
    if (at_ < t_.size() && t_[at_] == ']') return ++at_, true;
    while (true) {
      v.items.emplace_back();
      if (!value(v.items.back(), depth + 1)) return false;
      ws();
      if (at_ < t_.size() && t_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < t_.size() && t_[at_] == ']') return ++at_, true;
      return fail("expected `,` or `]` in an array");
    }
  }
  bool object(Json& v, int depth) {
    v.kind = Json::Kind::Object;
    ++at_;
    ws();
    if (at_ < t_.size() && t_[at_] == '}') return ++at_, true;
    while (true) {
      ws();
      if (at_ >= t_.size() || t_[at_] != '"') return fail("expected a key (a string) in an object");
      std::string key;
      if (!string(key)) return false;
      ws();
      if (at_ >= t_.size() || t_[at_] != ':') return fail("expected `:` after an object key");
      ++at_;
      v.members.emplace_back(std::move(key), Json{});
      if (!value(v.members.back().second, depth + 1)) return false;
      ws();
      if (at_ < t_.size() && t_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < t_.size() && t_[at_] == '}') return ++at_, true;
      return fail("expected `,` or `}` in an object");
    }
  }

  const std::string& t_;
  std::size_t at_ = 0, err_at_ = 0;
  std::string err_;
};

}  // namespace

bool parse_json(const std::string& text, Json& out, std::string& error) {
  out = Json{};
  return Parser(text).run(out, error);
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
