// One function per grammar rule of grammar/Norm.g4, in its order. Where the
// grammar is ambiguous the choice is ANTLR's, the first alternative: an
// optional part is taken when it can be (`<< 1 m >>` is one quantity with
// its unit, `{ <t> -2 s }` one test with an offset). Every function returns
// false to decline; nothing is reported here (see descent.h).
#include "compiler/syntax/descent.h"

#include <cmath>
#include <cstdlib>

#include "compiler/syntax/lexer.h"

namespace norm::syntax {
namespace {

bool starts_value(Tok t) {
  return t == Tok::Number || t == Tok::True || t == Tok::False || t == Tok::String || t == Tok::Name;
}

class Parser {
 public:
  Parser(std::string_view text, const std::vector<Token>& tokens, FileId file)
      : s_(text), t_(tokens), file_(file) {}

  bool file(ast::File& out) {
    out.file = file_;
    if (eat(Tok::Norm)) {
      ast::Name m;
      if (!module_path(m.text, m.loc)) return false;
      out.module = std::move(m);
      if (at(Tok::String)) out.doc = unquote(take());
    }
    out.decls.reserve(decls_ahead());
    while (!at(Tok::End)) {
      if (!decl(out.decls.emplace_back())) return false;
    }
    return true;
  }

 private:
  // At least as many as the declarations that follow (a keyword that
  // starts one may also occur inside one), so that the list is allocated
  // once: grown by doubling, a large base's declarations (a few hundred
  // bytes each) were moved again at every step, long after they were
  // written.
  std::size_t decls_ahead() const {
    std::size_t n = 0;
    for (std::size_t k = p_; k < t_.size(); ++k) {
      switch (t_[k].type) {
        case Tok::Import: case Tok::Const: case Tok::Enum: case Tok::Input: case Tok::Derived:
        case Tok::Memory: case Tok::Output: case Tok::Behavior: case Tok::Operator: case Tok::Rule:
        case Tok::Prefer: case Tok::Tiers: case Tok::On: case Tok::Pragma: case Tok::Test: ++n; break;
        default: break;
      }
    }
    return n;
  }

  // ---- tokens and places ----
  Tok type(std::size_t k = 0) const { return p_ + k < t_.size() ? t_[p_ + k].type : Tok::End; }
  bool at(Tok t) const { return type() == t; }
  bool eat(Tok t) {
    if (!at(t)) return false;
    ++p_;
    return true;
  }
  std::string_view text(const Token& t) const { return s_.substr(t.begin, t.size); }
  const Token& take() { return t_[p_++]; }
  Loc loc(const Token& t) const { return Loc{file_, t.line, t.col + 1, t.cps}; }
  // The range of the tokens from `first` to the last one taken, clipped to
  // the first one's line (as ast_builder.cc's loc of a rule's context).
  Loc span(std::size_t first) const {
    const Token& a = t_[first];
    const Token& b = t_[p_ - 1];
    Loc l = loc(a);
    if (b.line == a.line) l.len = b.col + b.cps - a.col;
    return l;
  }
  // Token texts joined without the blanks between them (ANTLR's getText()
  // of a context), from `first` to the last one taken.
  std::string joined(std::size_t first) const {
    std::string out;
    for (std::size_t i = first; i < p_; ++i) out += text(t_[i]);
    return out;
  }
  std::string unquote(const Token& t) const {
    std::string_view s = text(t);
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) ++i;
      out += s[i];
    }
    return out;
  }

  bool name(ast::Name& out) {
    if (!at(Tok::Name)) return false;
    const Token& t = take();
    out.text = text(t);
    out.loc = loc(t);
    return true;
  }

  bool module_path(std::string& out, Loc& where) {
    std::size_t first = p_;
    if (!eat(Tok::Name)) return false;
    while (eat(Tok::Dot))
      if (!eat(Tok::Name)) return false;
    out = joined(first);
    where = span(first);
    return true;
  }

  // ---- values ----
  // The unit after a number (the caller saw its name): `m`, `m/s`, `m/s^2`.
  void unit(ast::Quantity& q) {
    std::size_t first = p_;
    ++p_;  // a name
    if (at(Tok::Slash) && type(1) == Tok::Name) {
      p_ += 2;
      if (at(Tok::Caret) && type(1) == Tok::Number) p_ += 2;
    }
    q.unit = joined(first);
    q.unit_loc = span(first);
  }

  // `in_braces`: the quantity ends an offset inside `{ }`, where a name
  // after it may instead start the next test (unit_fits decides).
  bool quantity(ast::Quantity& q, bool in_braces = false) {
    std::size_t first = p_;
    if (!at(Tok::Number)) return false;
    q.number_text = text(take());
    q.is_integer = q.number_text.find_first_of(".eE") == std::string::npos;
    q.number = std::strtod(q.number_text.c_str(), nullptr);
    if (!std::isfinite(q.number)) return false;  // bad-number
    if (at(Tok::Name) && (!in_braces || unit_fits(p_))) unit(q);
    q.loc = span(first);
    return true;
  }

  bool value(ast::Value& v, bool in_braces = false) {
    std::size_t first = p_;
    switch (type()) {
      case Tok::Number:
        v.kind = ast::Value::Kind::Number;
        if (!quantity(v.number, in_braces)) return false;
        break;
      case Tok::True:
      case Tok::False:
        v.kind = ast::Value::Kind::Bool;
        v.boolean = take().type == Tok::True;
        break;
      case Tok::String:
        v.kind = ast::Value::Kind::String;
        v.text = unquote(take());
        break;
      case Tok::Name:
        v.kind = ast::Value::Kind::Symbol;
        v.text = text(take());
        break;
      default: return false;
    }
    v.loc = span(first);
    return true;
  }

  ast::Var var() {
    const Token& t = take();
    std::string_view s = text(t);
    return {std::string(s.substr(1, s.size() - 2)), loc(t)};
  }

  bool operand(std::variant<ast::Var, ast::Value>& out, bool in_braces = false) {
    if (at(Tok::Var)) {
      out = var();
      return true;
    }
    return value(out.emplace<ast::Value>(), in_braces);
  }

  // ---- the grammar alone, for the choices inside `{ }` ----
  // In a conjunctive test a number after an operand may be its offset or
  // the next test (`{ <x> -2 }`), and a name after an offset's number its
  // unit or the next test (`{ <x> + 2 m }`). ANTLR looks ahead as far as it
  // must and takes the first alternative (the offset, the unit) when it can
  // still parse, so these read the rest of the braces by the grammar alone.
  Tok tok(std::size_t k) const { return k < t_.size() ? t_[k].type : Tok::End; }

  void unit_ends(std::size_t k, std::vector<std::size_t>& out) const {
    if (tok(k) != Tok::Name) return;
    out.push_back(k + 1);
    if (tok(k + 1) == Tok::Slash && tok(k + 2) == Tok::Name) {
      out.push_back(k + 3);
      if (tok(k + 3) == Tok::Caret && tok(k + 4) == Tok::Number) out.push_back(k + 5);
    }
  }

  void operand_ends(std::size_t k, std::vector<std::size_t>& out) const {
    if (tok(k) == Tok::Var || starts_value(tok(k))) out.push_back(k + 1);
    if (tok(k) == Tok::Number) unit_ends(k + 1, out);
  }

  // Where a `<< ... >>` from k ends, or 0 (values then the closing `>>`;
  // a name after a number is its unit, which never changes what parses).
  std::size_t disjunction_end(std::size_t k) const {
    std::size_t i = k + 1;
    do {
      if (!starts_value(tok(i))) return 0;
      bool number = tok(i++) == Tok::Number;
      if (number && tok(i) == Tok::Name) {
        ++i;
        if (tok(i) == Tok::Slash && tok(i + 1) == Tok::Name) {
          i += 2;
          if (tok(i) == Tok::Caret && tok(i + 1) == Tok::Number) i += 2;
        }
      }
    } while (starts_value(tok(i)));
    return tok(i) == Tok::DisjClose ? i + 1 : 0;
  }

  // Every place where a simple test starting at k can end.
  void test_ends(std::size_t k, std::vector<std::size_t>& out) const {
    if (tok(k) == Tok::DisjOpen) {
      if (std::size_t e = disjunction_end(k)) out.push_back(e);
      return;
    }
    ast::Relation r;
    std::vector<std::size_t> operands;
    operand_ends(k + (relation(tok(k), r) ? 1 : 0), operands);
    for (std::size_t e : operands) {
      out.push_back(e);
      Tok o = tok(e);
      if (o == Tok::Plus || o == Tok::Minus || o == Tok::Star || o == Tok::Slash) {
        operand_ends(e + 1, out);
      } else if (o == Tok::Number) {
        out.push_back(e + 1);
        unit_ends(e + 1, out);
      }
    }
  }

  // Whether the tokens from k read as `simpleTest* '}'`. Filled right to
  // left for the whole of the braces at the first question, so each place
  // is worked out once however many choices ask.
  bool rest_of_braces(std::size_t k) {
    if (rest_.empty()) rest_.assign(t_.size() + 1, -1);
    if (rest_[k] >= 0) return rest_[k] != 0;
    std::size_t close = k;
    while (tok(close) != Tok::RBrace && tok(close) != Tok::End) ++close;
    rest_[close] = tok(close) == Tok::RBrace;
    std::vector<std::size_t> ends;
    for (std::size_t i = close; i-- > k;) {
      ends.clear();
      test_ends(i, ends);
      bool ok = false;
      for (std::size_t e : ends) ok = ok || (e <= close && rest_[e] == 1);
      rest_[i] = ok;
    }
    return rest_[k] != 0;
  }

  // A number at k as the offset `NUMBER unit?` of the test before it.
  bool number_offset_fits(std::size_t k) {
    std::vector<std::size_t> ends{k + 1};
    unit_ends(k + 1, ends);
    for (std::size_t e : ends)
      if (rest_of_braces(e)) return true;
    return false;
  }

  // The name at k as the unit of the offset's number before it.
  bool unit_fits(std::size_t k) {
    std::vector<std::size_t> ends;
    unit_ends(k, ends);
    for (std::size_t e : ends)
      if (rest_of_braces(e)) return true;
    return false;
  }

  // ---- tests ----
  static bool relation(Tok t, ast::Relation& r) {
    switch (t) {
      case Tok::Eq: r = ast::Relation::Eq; return true;
      case Tok::Ne: r = ast::Relation::Ne; return true;
      case Tok::Lt: r = ast::Relation::Lt; return true;
      case Tok::Le: r = ast::Relation::Le; return true;
      case Tok::Gt: r = ast::Relation::Gt; return true;
      case Tok::Ge: r = ast::Relation::Ge; return true;
      case Tok::SameType: r = ast::Relation::SameType; return true;
      default: return false;
    }
  }

  bool simple_test(ast::SimpleTest& t, bool in_braces) {
    std::size_t first = p_;
    if (eat(Tok::DisjOpen)) {
      t.is_disjunction = true;
      do {
        if (!value(t.disjuncts.emplace_back())) return false;
      } while (starts_value(type()));
      if (!eat(Tok::DisjClose)) return false;
    } else {
      if (relation(type(), t.rel)) {
        t.has_relation = true;
        ++p_;
      }
      if (!operand(t.operand)) return false;
      Tok o = type();
      bool enter = o == Tok::Plus || o == Tok::Minus || o == Tok::Star || o == Tok::Slash ||
                   (o == Tok::Number && (!in_braces || number_offset_fits(p_)));
      if (enter && !offset(t, in_braces)) return false;
    }
    t.loc = span(first);
    return true;
  }

  // `<t> -2 s`: a negative number right after the operand is its offset.
  bool signed_offset(ast::SimpleTest& t, std::size_t first, bool in_braces) {
    const Token& n = take();
    std::string number(text(n));
    if (number[0] != '-') return false;  // bad-offset: a second value
    ast::Offset off;
    off.minus = true;
    ast::Quantity& q = off.amount.number;
    off.amount.kind = ast::Value::Kind::Number;
    q.number_text = number.substr(1);
    q.is_integer = q.number_text.find_first_of(".eE") == std::string::npos;
    q.number = -std::strtod(number.c_str(), nullptr);
    if (at(Tok::Name) && (!in_braces || unit_fits(p_))) unit(q);
    off.loc = off.amount.loc = q.loc = span(first);
    t.offset = std::move(off);
    return true;
  }

  // The offset normalized to `operand ± amount` as ast_builder.cc does;
  // what it reports (`*`, `/`, two variables, `2 s - <t>`) declines.
  bool offset(ast::SimpleTest& t, bool in_braces) {
    std::size_t first = p_;
    if (at(Tok::Number)) return signed_offset(t, first, in_braces);
    if (at(Tok::Star) || at(Tok::Slash)) return false;
    ast::Offset off;
    off.minus = take().type == Tok::Minus;
    std::variant<ast::Var, ast::Value> right;
    if (!operand(right, in_braces)) return false;
    off.loc = span(first);
    if (ast::Value* v = std::get_if<ast::Value>(&right)) {
      off.amount = std::move(*v);
    } else if (ast::Value* left = std::get_if<ast::Value>(&t.operand); left && !off.minus) {
      off.amount = std::move(*left);
      t.operand = std::move(right);
    } else {
      return false;
    }
    t.offset = std::move(off);
    return true;
  }

  bool attr_test(ast::AttrTest& a) {
    std::size_t first = p_;
    ++p_;  // ^
    do {
      if (!name(a.path.emplace_back())) return false;
    } while (eat(Tok::Dot));
    if (eat(Tok::LBrace)) {
      do {
        if (!simple_test(a.tests.emplace_back(), true)) return false;
      } while (!at(Tok::RBrace));
      ++p_;
    } else if (!simple_test(a.tests.emplace_back(), false)) {
      return false;
    }
    a.loc = span(first);
    return true;
  }

  // The conditions are gathered in a list kept for their nesting level and
  // then moved into `out` in one allocation of the exact size: grown one
  // at a time, each production's list was allocated five times over.
  bool conditions(std::vector<ast::Condition>& out) {
    std::size_t level = nesting_++;
    if (level == scratch_.size()) scratch_.emplace_back();
    bool ok = true;
    do {
      ast::Condition c;
      ok = condition(c);
      scratch_[level].push_back(std::move(c));  // (a nested list may have moved scratch_)
    } while (ok && (at(Tok::Minus) || at(Tok::LParen)));
    std::vector<ast::Condition>& got = scratch_[level];
    out.reserve(out.size() + got.size());
    for (ast::Condition& c : got) out.push_back(std::move(c));
    got.clear();
    --nesting_;
    return ok;
  }

  bool condition(ast::Condition& c) {
    std::size_t first = p_;
    if (at(Tok::Minus) && type(1) == Tok::LBrace) {
      p_ += 2;
      c.kind = ast::Condition::Kind::NegatedConjunction;
      if (!conditions(c.conjunction) || !eat(Tok::RBrace)) return false;
      c.loc = span(first);
      return true;
    }
    c.kind = eat(Tok::Minus) ? ast::Condition::Kind::NegatedPattern : ast::Condition::Kind::Pattern;
    if (!eat(Tok::LParen)) return false;
    if (eat(Tok::State)) {
      c.on_state = true;
      if (at(Tok::Var)) c.id = var();
    } else if (at(Tok::Var)) {
      c.id = var();
    } else {
      return false;
    }
    while (at(Tok::Caret))
      if (!attr_test(c.attrs.emplace_back())) return false;
    if (!eat(Tok::RParen)) return false;
    c.loc = span(first);
    return true;
  }

  // ---- actions ----
  bool action(ast::Action& a) {
    std::size_t first = p_;
    if (at(Tok::Name)) {
      a.kind = ast::Action::Kind::Behavior;
      name(a.behavior);
      a.loc = a.behavior.loc;
      return true;
    }
    ++p_;  // (
    a.kind = ast::Action::Kind::Write;
    if (at(Tok::Var)) {
      a.id = var();
    } else if (eat(Tok::State)) {
      a.on_state = true;
    }
    do {
      std::size_t attr_first = p_;
      ast::ActionAttr& x = a.attrs.emplace_back();
      if (!eat(Tok::Caret) || !name(x.attr) || !operand(x.value)) return false;
      x.loc = span(attr_first);
    } while (at(Tok::Caret));
    if (!eat(Tok::RParen)) return false;
    a.loc = span(first);
    return true;
  }

  // ---- declarations ----
  bool decl(ast::Decl& d) {
    switch (type()) {
      case Tok::Import: return import_decl(d.emplace<ast::Import>());
      case Tok::Const: return const_decl(d.emplace<ast::Const>());
      case Tok::Enum: return enum_decl(d.emplace<ast::Enum>());
      case Tok::Input: return input_decl(d.emplace<ast::Schema>());
      case Tok::Derived: return schema_decl(d.emplace<ast::Schema>(), ast::Schema::Kind::Derived, "derived");
      case Tok::Memory: return schema_decl(d.emplace<ast::Schema>(), ast::Schema::Kind::Memory, "memory");
      case Tok::Output: return schema_decl(d.emplace<ast::Schema>(), ast::Schema::Kind::Output, "output");
      case Tok::Behavior: return behavior_decl(d.emplace<ast::Behavior>());
      case Tok::Operator:
      case Tok::Rule: return production_decl(d.emplace<ast::Production>());
      case Tok::Prefer: return prefer_decl(d.emplace<ast::Preference>());
      case Tok::Tiers: return tiers_decl(d.emplace<ast::Tiers>());
      case Tok::On: return policy_decl(d.emplace<ast::Policy>());
      case Tok::Pragma: return pragma_decl(d.emplace<ast::Pragma>());
      case Tok::Test: return test_decl(d.emplace<ast::Test>());
      default: return false;
    }
  }

  bool import_decl(ast::Import& i) {
    std::size_t first = p_++;
    if (at(Tok::String)) {
      i.is_path = true;
      i.module = unquote(take());
    } else {
      Loc ignored;
      if (!module_path(i.module, ignored)) return false;
    }
    i.loc = span(first);
    return true;
  }

  bool const_decl(ast::Const& c) {
    std::size_t first = p_++;
    if (!name(c.name) || !eat(Tok::Eq) || !value(c.value)) return false;
    c.loc = span(first);
    return true;
  }

  bool enum_decl(ast::Enum& e) {
    std::size_t first = p_++;
    if (!name(e.name) || !eat(Tok::LBrace)) return false;
    while (at(Tok::Name)) {
      name(e.values.emplace_back());
      eat(Tok::Comma);
    }
    if (!eat(Tok::RBrace)) return false;
    e.loc = span(first);
    return true;
  }

  bool attr_decls(std::vector<ast::AttrDecl>& out) {
    if (!eat(Tok::LBrace)) return false;
    while (at(Tok::Caret)) {
      std::size_t first = p_++;
      ast::AttrDecl& a = out.emplace_back();
      if (!name(a.attr) || !name(a.type)) return false;
      while (at(Tok::Name)) name(a.modifiers.emplace_back());
      if (eat(Tok::Eq) && !value(a.default_value.emplace())) return false;
      a.loc = span(first);
    }
    return eat(Tok::RBrace);
  }

  bool input_decl(ast::Schema& s) {
    std::size_t first = p_++;
    s.kind = ast::Schema::Kind::Input;
    if (!name(s.name)) return false;
    if (at(Tok::Name)) name(s.modifier.emplace());
    if (!attr_decls(s.attrs)) return false;
    s.loc = span(first);
    return true;
  }

  bool schema_decl(ast::Schema& s, ast::Schema::Kind kind, const char* word) {
    std::size_t first = p_++;
    s.kind = kind;
    if (!attr_decls(s.attrs)) return false;
    s.loc = span(first);
    s.name = {word, s.loc};
    return true;
  }

  bool behavior_decl(ast::Behavior& b) {
    std::size_t first = p_++;
    if (!name(b.name)) return false;
    if (at(Tok::String)) b.doc = unquote(take());
    if (!eat(Tok::LBrace)) return false;
    while (at(Tok::Caret)) {
      std::size_t setting_first = p_++;
      ast::Setting& s = b.settings.emplace_back();
      if (!name(s.attr) || !value(s.value)) return false;
      s.loc = span(setting_first);
    }
    if (!eat(Tok::RBrace)) return false;
    b.loc = span(first);
    return true;
  }

  bool production_decl(ast::Production& p) {
    std::size_t first = p_;
    p.kind = take().type == Tok::Operator ? ast::Production::Kind::Operator : ast::Production::Kind::Rule;
    if (!name(p.name)) return false;
    if (p.kind == ast::Production::Kind::Operator && eat(Tok::In) && !name(p.tier.emplace())) return false;
    if (at(Tok::String)) p.doc = unquote(take());
    if (!conditions(p.conditions) || !at(Tok::Arrow)) return false;
    p.arrow = loc(take());
    while (at(Tok::Name) || at(Tok::LParen))
      if (!action(p.actions.emplace_back())) return false;
    p.loc = span(first);
    return true;
  }

  bool preference(ast::Preference& p) {
    switch (type()) {
      case Tok::Gt:
      case Tok::Lt:
        p.kind = take().type == Tok::Gt ? ast::Preference::Kind::Better : ast::Preference::Kind::Worse;
        return name(p.right);
      case Tok::Eq:
        ++p_;
        if (at(Tok::Name)) {
          p.kind = ast::Preference::Kind::Indifferent;
          return name(p.right);
        }
        p.kind = ast::Preference::Kind::NumericIndifferent;
        return quantity(p.weight);
      case Tok::Name:
        p.kind = ast::Preference::Kind::Unary;
        return name(p.unary);
      case Tok::Bang:
      case Tok::Tilde: {
        const Token& t = take();
        p.kind = ast::Preference::Kind::Unary;
        p.unary = {t.type == Tok::Bang ? "require" : "prohibit", loc(t)};
        return true;
      }
      default: return false;
    }
  }

  bool prefer_decl(ast::Preference& p) {
    std::size_t first = p_++;
    if (!name(p.left) || !preference(p)) return false;
    if (eat(Tok::When) && !conditions(p.when)) return false;
    p.loc = span(first);
    return true;
  }

  bool tiers_decl(ast::Tiers& t) {
    std::size_t first = p_++;
    if (!name(t.order.emplace_back()) || !at(Tok::Gt)) return false;
    while (eat(Tok::Gt))
      if (!name(t.order.emplace_back())) return false;
    t.loc = span(first);
    return true;
  }

  bool policy_decl(ast::Policy& p) {
    std::size_t first = p_++;
    if (!name(p.situation) || !name(p.choice)) return false;
    p.loc = span(first);
    return true;
  }

  bool pragma_decl(ast::Pragma& p) {
    std::size_t first = p_++;
    if (!name(p.kind) || !name(p.code) || !name(p.level)) return false;
    p.loc = span(first);
    return true;
  }

  bool given_step(ast::TestStep& step) {
    step.kind = ast::TestStep::Kind::Given;
    if (at(Tok::Name)) {
      if (text(t_[p_]) != "at") return false;  // ast_builder.cc reports it
      ++p_;
      if (!quantity(step.at.emplace())) return false;
    }
    while (at(Tok::LParen)) {
      std::size_t first = p_++;
      ast::GivenObject& obj = step.objects.emplace_back();
      if (!name(obj.type)) return false;
      while (eat(Tok::Caret)) {
        ast::Setting& s = obj.attrs.emplace_back();
        if (!name(s.attr) || !value(s.value)) return false;
        s.loc = s.attr.loc;
      }
      if (!eat(Tok::RParen)) return false;
      obj.loc = span(first);
    }
    return true;
  }

  bool expect_step(ast::TestStep& step) {
    if (eat(Tok::Impasse)) {
      step.kind = ast::TestStep::Kind::ExpectImpasse;
      if (!name(step.name)) return false;
      if (eat(Tok::LBrace)) {
        do {
          if (!name(step.candidates.emplace_back())) return false;
        } while (!at(Tok::RBrace));
        ++p_;
      }
      return true;
    }
    if (eat(Tok::Caret)) {
      step.kind = ast::TestStep::Kind::ExpectOutput;
      return name(step.name) && value(step.value.emplace());
    }
    step.kind = ast::TestStep::Kind::ExpectOperator;
    return name(step.name);
  }

  bool test_decl(ast::Test& t) {
    std::size_t first = p_++;
    if (!at(Tok::String)) return false;
    t.name = unquote(take());
    if (!eat(Tok::LBrace)) return false;
    while (at(Tok::Given) || at(Tok::Expect)) {
      std::size_t step_first = p_;
      ast::TestStep& step = t.steps.emplace_back();
      if (take().type == Tok::Given ? !given_step(step) : !expect_step(step)) return false;
      step.loc = span(step_first);
    }
    if (!eat(Tok::RBrace)) return false;
    t.loc = span(first);
    return true;
  }

  std::string_view s_;
  const std::vector<Token>& t_;
  FileId file_;
  std::size_t p_ = 0;
  std::vector<signed char> rest_;  // rest_of_braces by place: -1 not worked out yet
  std::vector<std::vector<ast::Condition>> scratch_;  // conditions(): one list per nesting level
  std::size_t nesting_ = 0;
};

}  // namespace

std::optional<ast::File> parse_descent(const SourceManager& sm, FileId id, std::size_t max_nesting) {
  const std::string& text = sm.text(id);
  if (text.size() >= 0xffffffffu) return std::nullopt;  // offsets are 32-bit
  std::vector<Token> tokens;
  if (!lex(text, max_nesting, tokens)) return std::nullopt;
  Parser parser(text, tokens, id);
  ast::File out;
  if (!parser.file(out)) return std::nullopt;
  return out;
}

}  // namespace norm::syntax
