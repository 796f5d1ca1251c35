// Walks an error-free ANTLR parse tree into the plain AST of ast.h.
#include "compiler/syntax/ast_builder.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace norm::syntax {
namespace {

using P = normgen::NormParser;

std::uint32_t cps(const std::string& s) {
  std::uint32_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

class Builder {
 public:
  Builder(FileId file, DiagnosticBag& diags) : file_(file), diags_(diags) {}

  Loc loc(antlr4::Token* t) const {
    if (!t) return Loc{file_, 0, 0, 0};
    return Loc{file_, static_cast<std::uint32_t>(t->getLine()),
               static_cast<std::uint32_t>(t->getCharPositionInLine() + 1), cps(t->getText())};
  }
  // A context's range, clipped to its first line.
  Loc loc(antlr4::ParserRuleContext* c) const {
    Loc l = loc(c->getStart());
    antlr4::Token* stop = c->getStop();
    if (stop && stop->getLine() == c->getStart()->getLine() &&
        stop->getStopIndex() >= c->getStart()->getStartIndex())
      l.len = static_cast<std::uint32_t>(stop->getCharPositionInLine() + cps(stop->getText()) -
                                         c->getStart()->getCharPositionInLine());
    return l;
  }

  ast::Name name(P::NameContext* c) const { return {c->getText(), loc(c)}; }

  static std::string unquote(const std::string& s) {
    std::string out;
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) ++i;
      out += s[i];
    }
    return out;
  }

  ast::Quantity quantity(P::QuantityContext* c) {
    ast::Quantity q;
    q.number_text = c->NUMBER()->getText();
    q.is_integer = q.number_text.find_first_of(".eE") == std::string::npos;
    q.number = std::strtod(q.number_text.c_str(), nullptr);
    q.loc = loc(c);
    if (!std::isfinite(q.number))
      diags_.error("bad-number", loc(c->NUMBER()->getSymbol()),
                   fmt::format("number `{}` is out of range", q.number_text));
    if (auto* u = c->unit()) {
      q.unit = u->getText();
      q.unit_loc = loc(u);
    }
    return q;
  }

  ast::Value value(P::ValueContext* c) {
    ast::Value v;
    v.loc = loc(c);
    if (auto* q = c->quantity()) {
      v.kind = ast::Value::Kind::Number;
      v.number = quantity(q);
    } else if (c->TRUE() || c->FALSE()) {
      v.kind = ast::Value::Kind::Bool;
      v.boolean = c->TRUE() != nullptr;
    } else if (c->STRING()) {
      v.kind = ast::Value::Kind::String;
      v.text = unquote(c->STRING()->getText());
    } else {
      v.kind = ast::Value::Kind::Symbol;
      v.text = c->name()->getText();
    }
    return v;
  }

  ast::Var var(antlr4::tree::TerminalNode* t) {
    std::string s = t->getText();
    return {s.substr(1, s.size() - 2), loc(t->getSymbol())};
  }

  std::variant<ast::Var, ast::Value> operand(P::OperandContext* c) {
    if (c->VAR()) return var(c->VAR());
    return value(c->value());
  }

  ast::SimpleTest simple_test(P::SimpleTestContext* c) {
    ast::SimpleTest t;
    t.loc = loc(c);
    if (auto* d = dynamic_cast<P::DisjunctionTestContext*>(c)) {
      t.is_disjunction = true;
      for (auto* v : d->value()) t.disjuncts.push_back(value(v));
      return t;
    }
    auto* r = dynamic_cast<P::RelationalTestContext*>(c);
    if (auto* rel = r->relation()) {
      t.has_relation = true;
      if (rel->EQ()) t.rel = ast::Relation::Eq;
      if (rel->NE()) t.rel = ast::Relation::Ne;
      if (rel->LT()) t.rel = ast::Relation::Lt;
      if (rel->LE()) t.rel = ast::Relation::Le;
      if (rel->GT()) t.rel = ast::Relation::Gt;
      if (rel->GE()) t.rel = ast::Relation::Ge;
      if (rel->SAMETYPE()) t.rel = ast::Relation::SameType;
    }
    t.operand = operand(r->operand());
    if (auto* o = r->offset()) offset(t, o);
    return t;
  }

  // The right side's offset, normalized to `operand ± amount`. What the
  // language cannot say gets one error here, at the operator.
  void offset(ast::SimpleTest& t, P::OffsetContext* o) {
    if (o->STAR() || o->SLASH()) {
      diags_.error("bad-offset", loc(o),
                   fmt::format("`{}`: a comparison may add a constant to a value or subtract one "
                               "(`<t> + 2 s`), but not multiply or divide",
                               o->STAR() ? "*" : "/"));
      return;
    }
    ast::Offset off;
    off.loc = loc(o);
    if (o->NUMBER()) {  // `<t> -2 s`: a signed number right after the operand
      std::string text = o->NUMBER()->getText();
      if (text[0] != '-') {
        std::string v = text + (o->unit() ? " " + o->unit()->getText() : "");
        diags_.error("bad-offset", loc(o),
                     fmt::format("a second value `{}` after the operand: write `+ {}` or `- {}` "
                                 "to offset it",
                                 v, v, v));
        return;
      }
      off.minus = true;
      ast::Quantity& q = off.amount.number;
      off.amount.kind = ast::Value::Kind::Number;
      off.amount.loc = loc(o);
      q.number_text = text.substr(1);
      q.is_integer = q.number_text.find_first_of(".eE") == std::string::npos;
      q.number = -std::strtod(text.c_str(), nullptr);
      q.loc = loc(o);
      if (auto* u = o->unit()) q.unit = u->getText(), q.unit_loc = loc(u);
      t.offset = off;
      return;
    }
    off.minus = o->MINUS() != nullptr;
    std::variant<ast::Var, ast::Value> right = operand(o->operand());
    const char* op = off.minus ? "-" : "+";
    if (const ast::Value* v = std::get_if<ast::Value>(&right)) {  // `<t> + 2 s`, `social-zone - 0.5 m`
      off.amount = *v;
      t.offset = off;
      return;
    }
    if (const ast::Value* left = std::get_if<ast::Value>(&t.operand)) {  // `2 s + <t>`
      if (off.minus) {
        diags_.error("bad-offset", loc(o),
                     fmt::format("`{} {}`: a variable can be offset by a constant (`<v> - {}`), "
                                 "not subtracted from one",
                                 op, o->operand()->getText(), r_text(*left)));
        return;
      }
      off.amount = *left;
      t.operand = right;
      t.offset = off;
      return;
    }
    diags_.error("bad-offset", loc(o),
                 fmt::format("`{} {}`: the offset must be a constant (a number with its unit, or "
                             "a constant's name); the sum or difference of two variables is not "
                             "supported",
                             op, o->operand()->getText()));
  }
  static std::string r_text(const ast::Value& v) {
    return v.kind == ast::Value::Kind::Number ? v.number.number_text + (v.number.unit.empty() ? "" : " " + v.number.unit)
                                              : v.text;
  }


  ast::Condition condition(P::ConditionContext* c) {
    ast::Condition out;
    out.loc = loc(c);
    if (auto* n = dynamic_cast<P::NegatedConjunctionContext*>(c)) {
      out.kind = ast::Condition::Kind::NegatedConjunction;
      for (auto* sub : n->condition()) out.conjunction.push_back(condition(sub));
      return out;
    }
    auto* p = dynamic_cast<P::PatternContext*>(c);
    out.kind = p->MINUS() ? ast::Condition::Kind::NegatedPattern : ast::Condition::Kind::Pattern;
    auto* id = p->condId();
    out.on_state = id->STATE() != nullptr;
    if (id->VAR()) out.id = var(id->VAR());
    for (auto* a : p->attrTest()) {
      ast::AttrTest at;
      at.loc = loc(a);
      for (auto* n : a->name()) at.path.push_back(name(n));
      if (auto* conj = dynamic_cast<P::ConjunctiveTestContext*>(a->test())) {
        for (auto* s : conj->simpleTest()) at.tests.push_back(simple_test(s));
      } else {
        at.tests.push_back(simple_test(dynamic_cast<P::SingleTestContext*>(a->test())->simpleTest()));
      }
      out.attrs.push_back(std::move(at));
    }
    return out;
  }

  ast::Action action(P::ActionContext* c) {
    ast::Action a;
    a.loc = loc(c);
    if (auto* b = dynamic_cast<P::BehaviorActionContext*>(c)) {
      a.kind = ast::Action::Kind::Behavior;
      a.behavior = name(b->name());
      return a;
    }
    auto* w = dynamic_cast<P::WriteActionContext*>(c);
    a.kind = ast::Action::Kind::Write;
    a.on_state = w->STATE() != nullptr;
    if (w->VAR()) a.id = var(w->VAR());
    for (auto* x : w->actionAttr()) a.attrs.push_back({name(x->name()), operand(x->operand()), loc(x)});
    return a;
  }

  std::vector<ast::AttrDecl> attrs(const std::vector<P::AttrDeclContext*>& list) {
    std::vector<ast::AttrDecl> out;
    for (auto* a : list) {
      ast::AttrDecl d;
      auto names = a->name();
      d.attr = name(names[0]);
      d.type = name(names[1]);
      for (std::size_t i = 2; i < names.size(); ++i) d.modifiers.push_back(name(names[i]));
      if (a->value()) d.default_value = value(a->value());
      d.loc = loc(a);
      out.push_back(std::move(d));
    }
    return out;
  }

  ast::Decl decl(P::DeclContext* d) {
    if (auto* x = d->importDecl()) {
      ast::Import i;
      i.loc = loc(x);
      if (x->STRING()) {
        i.is_path = true;
        i.module = unquote(x->STRING()->getText());
      } else {
        i.module = x->modulePath()->getText();
      }
      return i;
    }
    if (auto* x = d->constDecl()) return ast::Const{name(x->name()), value(x->value()), loc(x)};
    if (auto* x = d->enumDecl()) {
      ast::Enum e;
      auto names = x->name();
      e.name = name(names[0]);
      for (std::size_t i = 1; i < names.size(); ++i) e.values.push_back(name(names[i]));
      e.loc = loc(x);
      return e;
    }
    if (auto* x = d->inputDecl()) {
      ast::Schema s;
      s.kind = ast::Schema::Kind::Input;
      auto names = x->name();
      s.name = name(names[0]);
      if (names.size() > 1) s.modifier = name(names[1]);
      s.attrs = attrs(x->attrDecl());
      s.loc = loc(x);
      return s;
    }
    if (auto* x = d->derivedDecl())
      return ast::Schema{ast::Schema::Kind::Derived, {"derived", loc(x)}, {}, attrs(x->attrDecl()), loc(x)};
    if (auto* x = d->memoryDecl())
      return ast::Schema{ast::Schema::Kind::Memory, {"memory", loc(x)}, {}, attrs(x->attrDecl()), loc(x)};
    if (auto* x = d->outputDecl())
      return ast::Schema{ast::Schema::Kind::Output, {"output", loc(x)}, {}, attrs(x->attrDecl()), loc(x)};
    if (auto* x = d->behaviorDecl()) {
      ast::Behavior b;
      b.name = name(x->name());
      if (x->STRING()) b.doc = unquote(x->STRING()->getText());
      for (auto* s : x->setting()) b.settings.push_back({name(s->name()), value(s->value()), loc(s)});
      b.loc = loc(x);
      return b;
    }
    if (auto* x = d->operatorDecl()) {
      ast::Production p;
      p.kind = ast::Production::Kind::Operator;
      auto names = x->name();
      p.name = name(names[0]);
      if (x->IN()) p.tier = name(names[1]);
      if (x->STRING()) p.doc = unquote(x->STRING()->getText());
      for (auto* c : x->condition()) p.conditions.push_back(condition(c));
      for (auto* a : x->action()) p.actions.push_back(action(a));
      p.loc = loc(x);
      p.arrow = loc(x->ARROW()->getSymbol());
      return p;
    }
    if (auto* x = d->ruleDecl()) {
      ast::Production p;
      p.kind = ast::Production::Kind::Rule;
      p.name = name(x->name());
      if (x->STRING()) p.doc = unquote(x->STRING()->getText());
      for (auto* c : x->condition()) p.conditions.push_back(condition(c));
      for (auto* a : x->action()) p.actions.push_back(action(a));
      p.loc = loc(x);
      p.arrow = loc(x->ARROW()->getSymbol());
      return p;
    }
    if (auto* x = d->preferDecl()) {
      ast::Preference p;
      p.left = name(x->name());
      p.loc = loc(x);
      auto* pref = x->preference();
      if (auto* b = dynamic_cast<P::BinaryPreferenceContext*>(pref)) {
        p.kind = b->GT() ? ast::Preference::Kind::Better : ast::Preference::Kind::Worse;
        p.right = name(b->name());
      } else if (auto* i = dynamic_cast<P::IndifferentPreferenceContext*>(pref)) {
        if (i->name()) {
          p.kind = ast::Preference::Kind::Indifferent;
          p.right = name(i->name());
        } else {
          p.kind = ast::Preference::Kind::NumericIndifferent;
          p.weight = quantity(i->quantity());
        }
      } else if (auto* u = dynamic_cast<P::UnaryPreferenceContext*>(pref)) {
        p.kind = ast::Preference::Kind::Unary;
        p.unary = name(u->name());
      } else if (dynamic_cast<P::RequirePreferenceContext*>(pref)) {
        p.kind = ast::Preference::Kind::Unary;
        p.unary = {"require", loc(pref)};
      } else {
        p.kind = ast::Preference::Kind::Unary;
        p.unary = {"prohibit", loc(pref)};
      }
      for (auto* c : x->condition()) p.when.push_back(condition(c));
      return p;
    }
    if (auto* x = d->tiersDecl()) {
      ast::Tiers t;
      for (auto* n : x->name()) t.order.push_back(name(n));
      t.loc = loc(x);
      return t;
    }
    if (auto* x = d->policyDecl()) {
      auto names = x->name();
      return ast::Policy{name(names[0]), name(names[1]), loc(x)};
    }
    if (auto* x = d->pragmaDecl()) {
      auto names = x->name();
      return ast::Pragma{name(names[0]), name(names[1]), name(names[2]), loc(x)};
    }
    auto* x = d->testDecl();
    ast::Test t;
    t.name = unquote(x->STRING()->getText());
    t.loc = loc(x);
    for (auto* s : x->testStep()) {
      ast::TestStep step;
      step.loc = loc(s);
      if (auto* g = dynamic_cast<P::GivenStepContext*>(s)) {
        step.kind = ast::TestStep::Kind::Given;
        if (auto* at = g->name()) {
          if (at->getText() != "at")
            diags_.error("syntax", loc(at),
                         fmt::format("expected `at` before the cycle's time (`given at 2 s ...`), found `{}`",
                                     at->getText()));
          else
            step.at = quantity(g->quantity());
        }
        for (auto* o : g->givenObject()) {
          ast::GivenObject obj;
          auto names = o->name();
          obj.type = name(names[0]);
          auto values = o->value();
          for (std::size_t i = 1; i < names.size(); ++i)
            obj.attrs.push_back({name(names[i]), value(values[i - 1]), loc(names[i])});
          obj.loc = loc(o);
          step.objects.push_back(std::move(obj));
        }
      } else if (auto* e = dynamic_cast<P::ExpectImpasseContext*>(s)) {
        step.kind = ast::TestStep::Kind::ExpectImpasse;
        auto names = e->name();
        step.name = name(names[0]);
        for (std::size_t i = 1; i < names.size(); ++i) step.candidates.push_back(name(names[i]));
      } else if (auto* o = dynamic_cast<P::ExpectOutputContext*>(s)) {
        step.kind = ast::TestStep::Kind::ExpectOutput;
        step.name = name(o->name());
        step.value = value(o->value());
      } else {
        auto* op = dynamic_cast<P::ExpectOperatorContext*>(s);
        step.kind = ast::TestStep::Kind::ExpectOperator;
        step.name = name(op->name());
      }
      t.steps.push_back(std::move(step));
    }
    return t;
  }

 private:
  FileId file_;
  DiagnosticBag& diags_;
};

}  // namespace

std::optional<ast::File> build_ast(P::FileContext* tree, FileId file, DiagnosticBag& diags) {
  std::size_t before = diags.error_count();
  Builder b(file, diags);
  ast::File out;
  out.file = file;
  if (auto* h = tree->header()) {
    out.module = ast::Name{h->modulePath()->getText(), b.loc(h->modulePath())};
    if (h->STRING()) out.doc = Builder::unquote(h->STRING()->getText());
  }
  for (auto* d : tree->decl()) out.decls.push_back(b.decl(d));
  if (diags.error_count() > before) return std::nullopt;
  return out;
}

}  // namespace norm::syntax
