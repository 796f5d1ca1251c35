#include "compiler/soar/reader.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>

namespace norm::soar {
namespace {

enum class K : unsigned char {
  LParen, RParen, LBrace, RBrace, Caret, Arrow, Minus, Plus, Bang, Tilde, At, Amp, Dot,
  Eq, Lt, Gt, Le, Ge, Ne, SameType, DisjOpen, DisjClose,
  Var, Int, Float, Symbol, String, Quoted, Flag, End
};

struct Tok {
  K kind = K::End;
  std::string text;
  double number = 0;
  Loc loc;
};

// Characters of a Soar symbol constant as operator code writes them.
bool sym_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '*' || c == '$' ||
         c == '%' || c == '/' || c == '?';
}

class Lexer {
 public:
  Lexer(FileId file, const std::string& text, DiagnosticBag& diags) : file_(file), s_(text), diags_(diags) {}

  std::vector<Tok> run() {
    std::vector<Tok> out;
    for (;;) {
      skip_space();
      Tok t;
      t.loc = here();
      if (i_ >= s_.size()) {
        out.push_back(t);
        return out;
      }
      if (lex_one(t)) {
        t.loc.len = static_cast<std::uint32_t>(std::max<std::size_t>(1, t.loc.len));
        out.push_back(std::move(t));
      }
    }
  }

 private:
  Loc here() const { return Loc{file_, line_, col_, 1}; }
  char peek(std::size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
  void advance(std::size_t n = 1) {
    for (std::size_t k = 0; k < n && i_ < s_.size(); ++k, ++i_) {
      if (s_[i_] == '\n') {
        ++line_;
        col_ = 1;
      } else if ((static_cast<unsigned char>(s_[i_]) & 0xc0) != 0x80) {
        ++col_;
      }
    }
  }
  void skip_space() {
    for (;;) {
      while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) advance();
      if (peek() != '#') return;
      while (i_ < s_.size() && s_[i_] != '\n') advance();
    }
  }
  void punct(Tok& t, K k, std::size_t n) {
    t.kind = k;
    t.text = s_.substr(i_, n);
    t.loc.len = static_cast<std::uint32_t>(n);
    advance(n);
  }
  bool lex_one(Tok& t);
  bool lex_number(Tok& t);
  bool lex_quoted(Tok& t, char close, K kind);

  FileId file_;
  const std::string& s_;
  DiagnosticBag& diags_;
  std::size_t i_ = 0;
  std::uint32_t line_ = 1, col_ = 1;
};

bool Lexer::lex_number(Tok& t) {
  std::size_t j = i_;
  if (s_[j] == '-' || s_[j] == '+') ++j;
  std::size_t digits = j;
  while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
  if (j == digits) return false;
  bool real = false;
  if (j + 1 < s_.size() && s_[j] == '.' && std::isdigit(static_cast<unsigned char>(s_[j + 1]))) {
    real = true;
    for (++j; j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]));) ++j;
  }
  if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
    if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
      real = true;
      for (j = k; j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]));) ++j;
    }
  }
  if (j < s_.size() && sym_char(s_[j]) && s_[j] != '-') return false;  // `2nd`: a symbol
  t.kind = real ? K::Float : K::Int;
  t.text = s_.substr(i_, j - i_);
  t.number = std::strtod(t.text.c_str(), nullptr);
  t.loc.len = static_cast<std::uint32_t>(j - i_);
  advance(j - i_);
  return true;
}

bool Lexer::lex_quoted(Tok& t, char close, K kind) {
  advance();
  std::string text;
  while (i_ < s_.size() && s_[i_] != close) {
    if (s_[i_] == '\\' && i_ + 1 < s_.size()) advance();
    text += s_[i_];
    advance();
  }
  if (i_ >= s_.size()) {
    diags_.error("soar-syntax", t.loc, fmt::format("unterminated `{}`: it has no closing `{}`", close, close));
    return false;
  }
  advance();
  t.kind = kind;
  t.text = std::move(text);
  return true;
}

bool Lexer::lex_one(Tok& t) {
  char c = peek();
  switch (c) {
    case '(': return punct(t, K::LParen, 1), true;
    case ')': return punct(t, K::RParen, 1), true;
    case '{': return punct(t, K::LBrace, 1), true;
    case '}': return punct(t, K::RBrace, 1), true;
    case '^': return punct(t, K::Caret, 1), true;
    case '!': return punct(t, K::Bang, 1), true;
    case '~': return punct(t, K::Tilde, 1), true;
    case '@': return punct(t, K::At, 1), true;
    case '&': return punct(t, K::Amp, 1), true;
    case '.': return punct(t, K::Dot, 1), true;
    case '[': case ']': return punct(t, K::Symbol, 1), true;  // gp's lists: read as symbols, refused in sp
    case '=': return punct(t, K::Eq, 1), true;
    case '|': return lex_quoted(t, '|', K::String);
    case '"': return lex_quoted(t, '"', K::Quoted);
    default: break;
  }
  if (c == '-' && peek(1) == '-' && peek(2) == '>') return punct(t, K::Arrow, 3), true;
  if ((c == '-' || c == '+') && std::isdigit(static_cast<unsigned char>(peek(1))) && lex_number(t)) return true;
  if (c == '-') return punct(t, K::Minus, 1), true;
  if (c == '+') return punct(t, K::Plus, 1), true;
  if (c == '<') {
    if (peek(1) == '<') return punct(t, K::DisjOpen, 2), true;
    if (peek(1) == '>') return punct(t, K::Ne, 2), true;
    if (peek(1) == '=' && peek(2) == '>') return punct(t, K::SameType, 3), true;
    if (peek(1) == '=') return punct(t, K::Le, 2), true;
    std::size_t j = i_ + 1;
    while (j < s_.size() && sym_char(s_[j])) ++j;
    if (j > i_ + 1 && j < s_.size() && s_[j] == '>') {
      t.kind = K::Var;
      t.text = s_.substr(i_ + 1, j - i_ - 1);
      t.loc.len = static_cast<std::uint32_t>(j + 1 - i_);
      advance(j + 1 - i_);
      return true;
    }
    return punct(t, K::Lt, 1), true;
  }
  if (c == '>') {
    if (peek(1) == '>') return punct(t, K::DisjClose, 2), true;
    if (peek(1) == '=') return punct(t, K::Ge, 2), true;
    return punct(t, K::Gt, 1), true;
  }
  if (std::isdigit(static_cast<unsigned char>(c)) && lex_number(t)) return true;
  if (c == ':' || sym_char(c)) {
    std::size_t j = i_ + 1;
    while (j < s_.size() && (sym_char(s_[j]) || s_[j] == ':')) ++j;
    t.kind = c == ':' ? K::Flag : K::Symbol;
    t.text = s_.substr(i_, j - i_);
    t.loc.len = static_cast<std::uint32_t>(j - i_);
    advance(j - i_);
    return true;
  }
  diags_.error("soar-syntax", t.loc, fmt::format("unexpected character `{}`", c));
  advance();
  return false;
}

struct SyntaxError {};

class Parser {
 public:
  Parser(std::vector<Tok> toks, DiagnosticBag& diags) : t_(std::move(toks)), diags_(diags) {}

  std::vector<Production> run() {
    std::vector<Production> out;
    while (cur().kind != K::End) {
      const Tok& cmd = cur();
      if (cmd.kind == K::Symbol && cmd.text == "sp") {
        std::size_t start = p_;
        try {
          out.push_back(production());
        } catch (const SyntaxError&) {
          recover(start);
        }
        continue;
      }
      skip_command();
    }
    return out;
  }

 private:
  const Tok& cur() const { return t_[p_]; }
  const Tok& next(std::size_t k = 1) const { return t_[std::min(p_ + k, t_.size() - 1)]; }
  bool at(K k) const { return cur().kind == k; }
  Tok take() { return t_[p_ < t_.size() - 1 ? p_++ : p_]; }
  [[noreturn]] void fail(const std::string& what) {
    const Tok& t = cur();
    std::string found = t.kind == K::End ? "the end of the file" : fmt::format("`{}`", t.text);
    diags_.error("soar-syntax", t.loc, fmt::format("expected {}, found {}", what, found));
    throw SyntaxError{};
  }
  Tok expect(K k, const char* what) {
    if (!at(k)) fail(what);
    return take();
  }

  // Skips a command that is not `sp` (its line, and a braced body). The
  // export's own `soar wait-snc on` (how Soar keeps an operator selected
  // without stacking substates) is skipped without a word: it changes no
  // decision.
  void skip_command() {
    const Tok cmd = take();
    int depth = cmd.kind == K::LBrace ? 1 : 0;
    if (at_wait_snc(cmd)) {
      // the export's own setting: nothing to say
    } else if (cmd.kind == K::Symbol && cmd.text != "gp") {
      diags_.warning("soar-skipped", cmd.loc, fmt::format("`{}` is not a production: skipped", cmd.text));
    } else if (cmd.kind == K::Symbol) {
      diags_.warning("soar-skipped", cmd.loc, "`gp` (a production template) is not read: write it as `sp` productions");
    } else {
      diags_.error("soar-syntax", cmd.loc, fmt::format("expected a command such as `sp`, found `{}`", cmd.text));
    }
    while (!at(K::End) && (depth > 0 || cur().loc.line == cmd.loc.line)) {
      if (at(K::LBrace)) ++depth;
      if (at(K::RBrace)) --depth;
      take();
    }
  }
  // After `cmd`: `wait-snc on`, alone on cmd's line.
  bool at_wait_snc(const Tok& cmd) const {
    auto on_line = [&](std::size_t k) { return next(k).kind != K::End && next(k).loc.line == cmd.loc.line; };
    return cmd.kind == K::Symbol && cmd.text == "soar" && on_line(0) && cur().text == "wait-snc" && on_line(1) &&
           next().text == "on" && !on_line(2);
  }
  // After a syntax error: on to the `}` that closes the production.
  void recover(std::size_t start) {
    p_ = start + 1;
    int depth = 0;
    while (!at(K::End)) {
      K k = take().kind;
      if (k == K::LBrace) ++depth;
      if (k == K::RBrace && --depth <= 0) return;
    }
  }

  Production production();
  Condition condition();
  AttrTest attr_test();
  Test test();
  Sym single(const char* what);
  Action action();
  RhsValue rhs_value();
  bool pref(RhsPref& v);
  std::vector<Sym> path();

  std::vector<Tok> t_;
  DiagnosticBag& diags_;
  std::size_t p_ = 0;
};

Sym to_sym(const Tok& t) {
  Sym s;
  s.text = t.text;
  s.number = t.number;
  s.loc = t.loc;
  switch (t.kind) {
    case K::Var: s.kind = Sym::Kind::Var; break;
    case K::Int: s.kind = Sym::Kind::Int; break;
    case K::Float: s.kind = Sym::Kind::Float; break;
    case K::String: s.kind = Sym::Kind::String; break;
    default: s.kind = Sym::Kind::Symbol; break;
  }
  return s;
}

bool is_value(K k) { return k == K::Var || k == K::Int || k == K::Float || k == K::Symbol || k == K::String; }

Production Parser::production() {
  Production pr;
  pr.loc = take().loc;
  expect(K::LBrace, "`{` after `sp`");
  Tok name = cur();
  if (name.kind != K::Symbol && name.kind != K::Int) fail("the production's name");
  take();
  pr.name = name.text;
  pr.name_loc = name.loc;
  if (at(K::Quoted)) pr.doc = take().text;
  while (at(K::Flag)) pr.flags.push_back(take().text);
  while (!at(K::Arrow)) {
    if (at(K::End) || at(K::RBrace)) fail("a condition or `-->`");
    pr.conditions.push_back(condition());
  }
  if (pr.conditions.empty()) fail("a condition before `-->`");
  take();
  while (!at(K::RBrace)) {
    if (at(K::End)) fail("`}` closing the production");
    pr.actions.push_back(action());
  }
  take();
  return pr;
}

Condition Parser::condition() {
  Condition c;
  c.loc = cur().loc;
  if (at(K::Minus) && next().kind == K::LBrace) {
    take();
    take();
    c.kind = Condition::Kind::Conjunction;
    while (!at(K::RBrace)) {
      if (at(K::End)) fail("`}` closing the negated conjunction");
      c.conjunction.push_back(condition());
    }
    take();
    return c;
  }
  if (at(K::Minus)) {
    take();
    c.kind = Condition::Kind::Negative;
  }
  expect(K::LParen, "`(` starting a condition");
  if (at(K::Symbol) && (cur().text == "state" || cur().text == "impasse")) {
    c.state = cur().text == "state";
    if (!c.state) {
      diags_.error("soar-syntax", cur().loc, "`impasse` conditions are not read: test the substate's `^impasse`");
      throw SyntaxError{};
    }
    take();
  }
  c.id = test();
  while (!at(K::RParen)) {
    if (at(K::Arrow) || at(K::End) || at(K::RBrace) || at(K::LParen)) fail("`)` closing the condition");
    if (!at(K::Caret) && !(at(K::Minus) && next().kind == K::Caret)) fail("`^attribute` or `)`");
    c.attrs.push_back(attr_test());
  }
  take();
  return c;
}

std::vector<Sym> Parser::path() {
  std::vector<Sym> out;
  for (;;) {
    if (!is_value(cur().kind)) fail("an attribute name");
    out.push_back(to_sym(take()));
    if (!at(K::Dot)) return out;
    take();
  }
}

AttrTest Parser::attr_test() {
  AttrTest a;
  a.loc = cur().loc;
  if (at(K::Minus)) {
    take();
    a.negated = true;
  }
  take();  // ^
  a.path = path();
  while (!at(K::RParen) && !at(K::Caret) && !(at(K::Minus) && next().kind == K::Caret)) {
    if (at(K::Arrow) || at(K::End) || at(K::RBrace) || at(K::LParen)) fail("`)` closing the condition");
    ValueTest v;
    v.test = test();
    if (at(K::Plus)) {
      take();
      v.acceptable = true;
    }
    a.values.push_back(std::move(v));
  }
  return a;
}

Sym Parser::single(const char* what) {
  if (!is_value(cur().kind)) fail(what);
  return to_sym(take());
}

Test Parser::test() {
  Test t;
  t.loc = cur().loc;
  switch (cur().kind) {
    case K::LBrace:
      take();
      t.kind = Test::Kind::Conjunction;
      while (!at(K::RBrace)) {
        if (at(K::End)) fail("`}` closing the conjunctive test");
        t.conjuncts.push_back(test());
      }
      take();
      return t;
    case K::DisjOpen:
      take();
      t.kind = Test::Kind::Disjunction;
      while (!at(K::DisjClose)) t.disjuncts.push_back(single("a constant or `>>`"));
      take();
      if (t.disjuncts.empty()) fail("a constant in `<< >>`");
      return t;
    case K::Lt: case K::Le: case K::Gt: case K::Ge: case K::Ne: case K::SameType: case K::Eq:
      t.kind = Test::Kind::Relation;
      t.rel = take().text;
      t.operand = single("a value after the relation");
      return t;
    default:
      t.operand = single("a value test");
      return t;
  }
}

RhsValue Parser::rhs_value() {
  RhsValue v;
  v.loc = cur().loc;
  if (at(K::LParen)) {
    take();
    v.is_call = true;
    Tok f = take();
    if (f.kind == K::End) fail("a function name");
    v.function = f.text;
    while (!at(K::RParen)) {
      if (at(K::End)) fail("`)` closing the call");
      v.args.push_back(rhs_value());
    }
    take();
    return v;
  }
  v.value = single("a value");
  return v;
}

bool is_pref(K k) {
  return k == K::Plus || k == K::Minus || k == K::Bang || k == K::Tilde || k == K::Gt || k == K::Lt ||
         k == K::Eq || k == K::Amp || k == K::At;
}

// The preference after a right-hand value, and its referent (`> <o2>`,
// `= 0.5`); false when none is written (an acceptable one).
bool Parser::pref(RhsPref& v) {
  if (!is_pref(cur().kind)) return false;
  v.pref = take().text;
  bool may_refer = v.pref == ">" || v.pref == "<" || v.pref == "=" || v.pref == "&";
  if (may_refer && (is_value(cur().kind) || at(K::LParen))) {
    v.referent = rhs_value();
    v.numeric = v.pref == "=" && !v.referent.is_call && v.referent.value.is_number();
    v.binary = !v.numeric;
  }
  return true;
}

Action Parser::action() {
  Action a;
  a.loc = cur().loc;
  expect(K::LParen, "`(` starting an action");
  if (!at(K::Var)) {
    --p_;
    a.is_call = true;
    a.call = rhs_value();
    return a;
  }
  a.id = to_sym(take());
  while (!at(K::RParen)) {
    Action::Attr at_;
    at_.loc = cur().loc;
    expect(K::Caret, "`^attribute` or `)`");
    at_.path = path();
    while (!at(K::RParen) && !at(K::Caret)) {
      RhsPref v;
      v.value = rhs_value();
      // `<o> + =`: several preferences for one value.
      do {
        RhsPref p = v;
        if (!pref(p)) {
          at_.values.push_back(std::move(p));
          break;
        }
        at_.values.push_back(std::move(p));
      } while (is_pref(cur().kind));
    }
    if (at_.values.empty()) fail("a value after the attribute");
    a.attrs.push_back(std::move(at_));
  }
  take();
  return a;
}

}  // namespace

std::vector<Production> read_soar(FileId file, const std::string& text, DiagnosticBag& diags) {
  Lexer lex(file, text, diags);
  Parser parser(lex.run(), diags);
  return parser.run();
}

std::string quote_symbol(const std::string& s) {
  bool plain = !s.empty() && std::isalpha(static_cast<unsigned char>(s[0]));
  for (char c : s) plain = plain && sym_char(c);
  if (plain) return s;
  std::string out = "|";
  for (char c : s) {
    if (c == '|' || c == '\\') out += '\\';
    out += c;
  }
  return out + "|";
}

}  // namespace norm::soar
