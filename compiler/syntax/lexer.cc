#include "compiler/syntax/lexer.h"

#include <array>
#include <utility>

namespace norm::syntax {
namespace {

bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool name_char(char c) { return letter(c) || digit(c) || c == '_' || c == '-'; }

// The grammar's keywords; a longer word that starts with one is a name
// (longest match), so a whole NAME is read first and then looked up.
Tok keyword(std::string_view w) {
  static constexpr std::array<std::pair<std::string_view, Tok>, 24> kWords{{
      {"norm", Tok::Norm},       {"import", Tok::Import},   {"const", Tok::Const},
      {"enum", Tok::Enum},       {"input", Tok::Input},     {"output", Tok::Output},
      {"derived", Tok::Derived}, {"memory", Tok::Memory},   {"behavior", Tok::Behavior},
      {"operator", Tok::Operator}, {"rule", Tok::Rule},     {"prefer", Tok::Prefer},
      {"tiers", Tok::Tiers},     {"in", Tok::In},           {"on", Tok::On},
      {"when", Tok::When},       {"state", Tok::State},     {"true", Tok::True},
      {"false", Tok::False},     {"test", Tok::Test},       {"given", Tok::Given},
      {"expect", Tok::Expect},   {"impasse", Tok::Impasse}, {"pragma", Tok::Pragma},
  }};
  if (w.size() < 2 || w.size() > 8) return Tok::Name;
  for (const auto& [text, tok] : kWords)
    if (text == w) return tok;
  return Tok::Name;
}

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  // The next token into `t`; false on a lexical error.
  bool next(Token& t) {
    skip_blank();
    t.begin = static_cast<std::uint32_t>(i_);
    t.line = line_;
    t.col = col_;
    if (i_ >= s_.size()) {
      t.type = Tok::End;
      t.size = t.cps = 0;
      return true;
    }
    std::size_t start = i_;
    if (!token(t.type)) return false;
    t.size = static_cast<std::uint32_t>(i_ - start);
    t.cps = col_ - t.col;
    return true;
  }

 private:
  char at(std::size_t k) const { return k < s_.size() ? s_[k] : '\0'; }
  void advance(std::size_t n) {  // n ASCII characters, none a line break
    i_ += n;
    col_ += static_cast<std::uint32_t>(n);
  }
  void advance_code_point() {
    ++i_;
    while (i_ < s_.size() && (static_cast<unsigned char>(s_[i_]) & 0xC0) == 0x80) ++i_;
    ++col_;
  }

  void skip_blank() {
    while (i_ < s_.size()) {
      char c = s_[i_];
      if (c == '\n') {
        ++i_;
        ++line_;
        col_ = 0;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        advance(1);
      } else if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n' && s_[i_] != '\r') advance_code_point();
      } else {
        return;
      }
    }
  }

  bool token(Tok& type) {
    char c = s_[i_];
    if (letter(c)) {
      std::size_t start = i_;
      std::size_t n = 1;
      while (name_char(at(i_ + n))) ++n;
      advance(n);
      type = keyword(s_.substr(start, n));
      return true;
    }
    if (digit(c) || (c == '-' && digit(at(i_ + 1)))) return number(type);
    if (c == '"') return string(type);
    return punctuation(type);
  }

  // '-'? [0-9]+ ('.' [0-9]+)? ([eE] [+-]? [0-9]+)?: a part that does not
  // complete is not taken (`1.` is a number and a dot).
  bool number(Tok& type) {
    std::size_t n = s_[i_] == '-' ? 1 : 0;
    while (digit(at(i_ + n))) ++n;
    if (at(i_ + n) == '.' && digit(at(i_ + n + 1))) {
      n += 1;
      while (digit(at(i_ + n))) ++n;
    }
    if (at(i_ + n) == 'e' || at(i_ + n) == 'E') {
      std::size_t k = n + 1;
      if (at(i_ + k) == '+' || at(i_ + k) == '-') ++k;
      if (digit(at(i_ + k))) {
        while (digit(at(i_ + k))) ++k;
        n = k;
      }
    }
    advance(n);
    type = Tok::Number;
    return true;
  }

  // '"' (~["\\\r\n] | '\\' ["\\])* '"'; anything else starting with a quote
  // is the grammar's BAD_STRING, an error.
  bool string(Tok& type) {
    advance(1);
    while (i_ < s_.size()) {
      char c = s_[i_];
      if (c == '"') {
        advance(1);
        type = Tok::String;
        return true;
      }
      if (c == '\r' || c == '\n') return false;
      if (c == '\\') {
        if (at(i_ + 1) != '"' && at(i_ + 1) != '\\') return false;
        advance(2);
        continue;
      }
      advance_code_point();
    }
    return false;
  }

  bool punctuation(Tok& type) {
    char c = s_[i_], d = at(i_ + 1);
    auto take = [&](Tok t, std::size_t n) {
      type = t;
      advance(n);
      return true;
    };
    switch (c) {
      case '-': return d == '-' && at(i_ + 2) == '>' ? take(Tok::Arrow, 3) : take(Tok::Minus, 1);
      case '<': return less_than(type);
      case '>':
        if (d == '>') return take(Tok::DisjClose, 2);
        if (d == '=') return take(Tok::Ge, 2);
        return take(Tok::Gt, 1);
      case '=': return take(Tok::Eq, 1);
      case '(': return take(Tok::LParen, 1);
      case ')': return take(Tok::RParen, 1);
      case '{': return take(Tok::LBrace, 1);
      case '}': return take(Tok::RBrace, 1);
      case '^': return take(Tok::Caret, 1);
      case '.': return take(Tok::Dot, 1);
      case ',': return take(Tok::Comma, 1);
      case '/': return take(Tok::Slash, 1);
      case '!': return take(Tok::Bang, 1);
      case '~': return take(Tok::Tilde, 1);
      case '+': return take(Tok::Plus, 1);
      case '*': return take(Tok::Star, 1);
      default: return false;  // BAD_CHAR
    }
  }

  // `<=>`, `<<`, `<=`, `<>`, a variable `<name>`, or `<`: the second
  // character tells them apart, a variable also needs its closing `>`.
  bool less_than(Tok& type) {
    char d = at(i_ + 1);
    std::size_t n = 1;
    type = Tok::Lt;
    if (d == '=' && at(i_ + 2) == '>') {
      type = Tok::SameType, n = 3;
    } else if (d == '<') {
      type = Tok::DisjOpen, n = 2;
    } else if (d == '=') {
      type = Tok::Le, n = 2;
    } else if (d == '>') {
      type = Tok::Ne, n = 2;
    } else if (letter(d)) {
      std::size_t k = 2;
      while (name_char(at(i_ + k))) ++k;
      if (at(i_ + k) == '>') type = Tok::Var, n = k + 1;
    }
    advance(n);
    return true;
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t col_ = 0;
};

}  // namespace

bool lex(std::string_view text, std::size_t max_nesting, std::vector<Token>& out) {
  out.clear();
  out.reserve(text.size() / 4 + 2);
  Lexer lexer(text);
  std::size_t depth = 0;
  for (;;) {
    Token t;
    if (!lexer.next(t)) return false;
    out.push_back(t);
    switch (t.type) {
      case Tok::End: return out.size() > 1;
      case Tok::LParen:
      case Tok::LBrace:
      case Tok::DisjOpen:
        if (++depth > max_nesting) return false;
        break;
      case Tok::RParen:
      case Tok::RBrace:
      case Tok::DisjClose:
        if (depth) --depth;
        break;
      default: break;
    }
  }
}

}  // namespace norm::syntax
