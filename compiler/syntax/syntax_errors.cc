#include "compiler/syntax/syntax_errors.h"

#include <fmt/format.h>

#include <algorithm>

#include "NormLexer.h"
#include "NormParser.h"

namespace norm::syntax {
namespace {


using normgen::NormParser;

bool is_keyword(std::size_t t) { return t >= NormParser::NORM && t <= NormParser::PRAGMA; }

// Keywords that begin a top-level declaration: the resynchronisation points.
bool starts_declaration(std::size_t t) {
  switch (t) {
    case NormParser::NORM: case NormParser::IMPORT: case NormParser::CONST: case NormParser::ENUM:
    case NormParser::INPUT: case NormParser::OUTPUT: case NormParser::DERIVED:
    case NormParser::MEMORY: case NormParser::BEHAVIOR: case NormParser::OPERATOR:
    case NormParser::RULE: case NormParser::PREFER: case NormParser::TIERS: case NormParser::ON:
    case NormParser::TEST: case NormParser::PRAGMA:
      return true;
    default:
      return false;
  }
}

// The top-level declaration being parsed, or null between declarations.
antlr4::ParserRuleContext* top_decl(antlr4::Parser* p) {
  antlr4::ParserRuleContext* ctx = p->getContext();
  antlr4::ParserRuleContext* decl = nullptr;
  while (ctx) {
    if (ctx->getRuleIndex() == NormParser::RuleDecl || ctx->getRuleIndex() == NormParser::RuleHeader)
      decl = ctx;
    ctx = dynamic_cast<antlr4::ParserRuleContext*>(ctx->parent);
  }
  return decl;
}

// "operator `pursuit`", "the header", ... for the declaration being parsed.
std::string describe(antlr4::ParserRuleContext* decl) {
  if (!decl) return {};
  if (decl->getRuleIndex() == NormParser::RuleHeader) return "the `norm` header";
  auto* d = dynamic_cast<NormParser::DeclContext*>(decl);
  if (!d) return {};
  auto named = [](const char* what, NormParser::NameContext* n) {
    if (n && n->getStart() && n->getStart()->getType() == NormParser::NAME)
      return fmt::format("{} `{}`", what, n->getText());
    return std::string(what);
  };
  if (auto* x = d->operatorDecl()) return named("operator", x->name(0));
  if (auto* x = d->ruleDecl()) return named("rule", x->name());
  if (auto* x = d->inputDecl()) return named("input", x->name(0));
  if (auto* x = d->enumDecl()) return named("enum", x->name(0));
  if (auto* x = d->constDecl()) return named("constant", x->name());
  if (auto* x = d->behaviorDecl()) return named("behavior", x->name());
  if (d->preferDecl()) return "a preference";
  if (d->derivedDecl()) return "the derived block";
  if (d->memoryDecl()) return "the memory block";
  if (d->outputDecl()) return "the output block";
  if (d->importDecl()) return "an import";
  if (d->tiersDecl()) return "the tiers";
  if (d->policyDecl()) return "a policy";
  if (d->pragmaDecl()) return "a pragma";
  if (auto* x = d->testDecl()) {
    if (x->STRING()) return fmt::format("test {}", x->STRING()->getText());
    return "a test";
  }
  return {};
}

std::string found_display(antlr4::Token* t) {
  if (!t || t->getType() == antlr4::Token::EOF) return "end of file";
  std::string text = t->getText();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (is_keyword(t->getType())) return fmt::format("keyword `{}`", text);
  return fmt::format("`{}`", text);
}

bool contains(const antlr4::misc::IntervalSet& s, std::size_t t) {
  return s.contains(t);
}

// Lists what was expected, folding sets of tokens into the construct they
// begin ("a declaration", "a condition") so messages stay short.
std::string expected_display(const antlr4::misc::IntervalSet& set, const antlr4::dfa::Vocabulary& vocab) {
  std::vector<std::string> parts;
  std::vector<std::size_t> types;
  for (ssize_t t : set.toList()) types.push_back(static_cast<std::size_t>(t));
  auto take = [&](std::size_t t) {
    auto it = std::find(types.begin(), types.end(), t);
    if (it == types.end()) return false;
    types.erase(it);
    return true;
  };
  if (contains(set, NormParser::OPERATOR) && contains(set, NormParser::RULE)) {
    for (std::size_t t = NormParser::IMPORT; t <= NormParser::TEST; ++t)
      if (t != NormParser::IN && t != NormParser::WHEN && t != NormParser::STATE &&
          t != NormParser::TRUE && t != NormParser::FALSE)
        take(t);
    take(NormParser::ON);
    take(NormParser::PRAGMA);
    parts.push_back("a declaration");
  }
  if (contains(set, NormParser::LPAREN) && contains(set, NormParser::MINUS)) {
    take(NormParser::LPAREN);
    take(NormParser::MINUS);
    parts.push_back("a condition");
  }
  if (contains(set, NormParser::NUMBER) && contains(set, NormParser::STRING) &&
      contains(set, NormParser::NAME) && contains(set, NormParser::TRUE)) {
    for (auto t : {NormParser::NUMBER, NormParser::STRING, NormParser::NAME, NormParser::TRUE,
                   NormParser::FALSE})
      take(t);
    parts.push_back("a value");
  }
  if (contains(set, NormParser::EQ) && contains(set, NormParser::LT) && contains(set, NormParser::GE)) {
    for (auto t : {NormParser::EQ, NormParser::NE, NormParser::LT, NormParser::LE, NormParser::GT,
                   NormParser::GE, NormParser::SAMETYPE})
      take(t);
    parts.push_back("a relation");
  }
  for (std::size_t t : types) parts.push_back(token_display(t, vocab));
  if (parts.empty()) return "something else";
  if (parts.size() > 6) parts.resize(6), parts.back() = "...";
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += (i + 1 == parts.size()) ? " or " : ", ";
    out += parts[i];
  }
  return out;
}

}  // namespace

std::string token_display(std::size_t type, const antlr4::dfa::Vocabulary& vocab) {
  switch (type) {
    case antlr4::Token::EOF: return "end of file";
    case NormParser::NAME: return "a name";
    case NormParser::VAR: return "a variable";
    case NormParser::NUMBER: return "a number";
    case NormParser::STRING: return "a string";
    default: break;
  }
  std::string lit = std::string(vocab.getLiteralName(type));
  if (lit.size() >= 2 && lit.front() == '\'') lit = lit.substr(1, lit.size() - 2);
  if (lit.empty()) lit = std::string(vocab.getSymbolicName(type));
  return fmt::format("`{}`", lit);
}

void ErrorStrategy::emit(antlr4::Parser* p, antlr4::Token* found,
                         const antlr4::misc::IntervalSet& expected, bool missing) {
  antlr4::ParserRuleContext* decl = top_decl(p);
  std::size_t key = decl && decl->getStart() ? decl->getStart()->getTokenIndex()
                                             : (found ? found->getTokenIndex() : 0);
  beginErrorCondition(p);
  if (key == last_decl_) return;  // one error per declaration
  if (found) {
    auto pos = [](antlr4::Token* t) { return std::pair<std::size_t, std::size_t>(t->getLine(), t->getCharPositionInLine() + 1); };
    auto from = decl && decl->getStart() ? pos(decl->getStart()) : std::pair<std::size_t, std::size_t>(0, 0);
    auto to = pos(found);
    for (const auto& l : lexical_errors)
      if (l >= from && l <= to) {
        last_decl_ = key;
        return;
      }
  }
  last_decl_ = key;
  ++errors_;

  std::string what = describe(decl);
  std::string exp = expected_display(expected, p->getVocabulary());
  std::size_t rule = p->getContext() ? p->getContext()->getRuleIndex() : 0;
  std::string message;
  bool after_conditions = contains(expected, NormParser::ARROW) &&
                          (rule == NormParser::RuleOperatorDecl || rule == NormParser::RuleRuleDecl);
  antlr4::TokenStream* ts = p->getTokenStream();
  auto type_at = [&](ssize_t k) { antlr4::Token* t = ts->LT(k); return t ? t->getType() : antlr4::Token::EOF; };
  auto text_at = [&](ssize_t k) { antlr4::Token* t = ts->LT(k); return t ? t->getText() : std::string(); };
  std::size_t ft = found ? found->getType() : antlr4::Token::EOF;
  bool relation = ft == NormParser::GT || ft == NormParser::LT || ft == NormParser::EQ;
  if (after_conditions) {
    message = fmt::format("expected `-->` after the conditions of {}, found {} (the actions follow `-->`: "
                          "`... ) --> {}`)",
                          what, found_display(found), found ? found->getText() : "ACTIONS");
  } else if (ft == NormParser::IN && rule == NormParser::RuleOperatorDecl) {
    message = fmt::format("`in TIER` goes before the description: `operator NAME in TIER \"...\" (conditions) "
                          "--> ...` ({})",
                          what);
  } else if (!decl && relation && type_at(-1) == NormParser::NAME && type_at(-3) == NormParser::NAME &&
             type_at(-4) == NormParser::PREFER) {
    message = fmt::format("a preference compares two operators: write `prefer {} {} {}` and `prefer {} {} {}` "
                          "(or order them with `tiers`)",
                          text_at(-3), text_at(-2), text_at(-1), text_at(-1), found->getText(), text_at(2));
  } else if (found && is_keyword(found->getType()) && contains(expected, NormParser::NAME)) {
    message = fmt::format("expected a name{}, found keyword `{}` (keywords cannot be names)",
                          what.empty() ? "" : " in " + what, found->getText());
    skip_keyword_ = found->getTokenIndex();
  } else if (what.empty()) {
    message = fmt::format("expected {}, found {}", exp, found_display(found));
  } else {
    message = fmt::format("expected {} in {}, found {}", exp, what, found_display(found));
  }

  Loc loc{file_, 0, 0, 1};
  if (found) {
    loc.line = static_cast<std::uint32_t>(found->getLine());
    loc.col = static_cast<std::uint32_t>(found->getCharPositionInLine() + 1);
    if (found->getType() != antlr4::Token::EOF)
      loc.len = static_cast<std::uint32_t>(
          std::max<std::size_t>(1, found->getStopIndex() - found->getStartIndex() + 1));
    // A missing token at the start of a later line: point just past the
    // previous token, where the author forgot it.
    antlr4::Token* prev = p->getTokenStream()->LT(-1);
    bool at_end = found->getType() == antlr4::Token::EOF;
    bool forgotten = missing || at_end || starts_declaration(found->getType());
    if (prev && forgotten && (at_end || prev->getLine() < found->getLine()) &&
        prev->getType() != antlr4::Token::EOF) {
      std::string t = prev->getText();
      std::size_t cps = 0;
      for (char c : t) cps += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
      loc.line = static_cast<std::uint32_t>(prev->getLine());
      loc.col = static_cast<std::uint32_t>(prev->getCharPositionInLine() + 1 + cps);
      loc.len = 1;
    }
  }
  diags_.error("syntax", loc, message);
}

void ErrorStrategy::reportNoViableAlternative(antlr4::Parser* p,
                                              const antlr4::NoViableAltException& e) {
  emit(p, e.getOffendingToken(), p->getExpectedTokens(), false);
}

void ErrorStrategy::reportInputMismatch(antlr4::Parser* p, const antlr4::InputMismatchException& e) {
  emit(p, e.getOffendingToken(), e.getExpectedTokens(), false);
}

void ErrorStrategy::reportFailedPredicate(antlr4::Parser* p,
                                          const antlr4::FailedPredicateException& e) {
  emit(p, e.getOffendingToken(), p->getExpectedTokens(), false);
}

void ErrorStrategy::reportUnwantedToken(antlr4::Parser* p) {
  if (inErrorRecoveryMode(p)) return;
  emit(p, p->getCurrentToken(), getExpectedTokens(p), false);
}

antlr4::Token* ErrorStrategy::singleTokenDeletion(antlr4::Parser* p) {
  if (starts_declaration(p->getCurrentToken()->getType())) return nullptr;
  return DefaultErrorStrategy::singleTokenDeletion(p);
}

void ErrorStrategy::consumeUntil(antlr4::Parser* p, const antlr4::misc::IntervalSet& set) {
  if (p->getCurrentToken()->getTokenIndex() == skip_keyword_ && p->getInputStream()->LA(1) != antlr4::Token::EOF)
    p->consume();  // the keyword that stood for a name
  for (std::size_t t = p->getInputStream()->LA(1); t != antlr4::Token::EOF && !set.contains(t);
       t = p->getInputStream()->LA(1)) {
    if (starts_declaration(t) && p->getContext() &&
        p->getContext()->getRuleIndex() != NormParser::RuleFile)
      return;
    p->consume();
  }
}

void ErrorStrategy::reportMissingToken(antlr4::Parser* p) {
  if (inErrorRecoveryMode(p)) return;
  emit(p, p->getCurrentToken(), getExpectedTokens(p), true);
  // A keyword written where a name goes: the recovery conjures the name;
  // the keyword is that name, so it must not begin a declaration of its
  // own (which would be a second error for one mistake).
  if (p->getCurrentToken()->getTokenIndex() == skip_keyword_ && p->getCurrentToken()->getType() != antlr4::Token::EOF)
    p->consume();
}

}  // namespace norm::syntax
