// The hand-written lexer of the fast parser (descent.cc). It reads exactly
// the tokens grammar/Norm.g4's lexer rules define, with the same longest-
// match choices, and the same places (lines from 1, columns in code points
// from 0, as ANTLR counts them). It does not report: on anything the
// grammar lexes as an error (a bad character, a bad or unclosed string) or
// on nesting deeper than the limit it says so, and the caller falls back
// to the ANTLR front end, whose messages are the reference.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace norm::syntax {

enum class Tok : std::uint8_t {
  End,
  Name,
  Var,
  Number,
  String,
  // keywords
  Norm, Import, Const, Enum, Input, Output, Derived, Memory, Behavior, Operator, Rule, Prefer,
  Tiers, In, On, When, State, True, False, Test, Given, Expect, Impasse, Pragma,
  // punctuation
  Arrow, DisjOpen, DisjClose, SameType, Le, Ge, Ne, Lt, Gt, Eq, LParen, RParen, LBrace, RBrace,
  Caret, Dot, Comma, Slash, Bang, Tilde, Minus, Plus, Star,
};

struct Token {
  Tok type = Tok::End;
  std::uint32_t begin = 0;  // byte offset in the text
  std::uint32_t size = 0;   // bytes
  std::uint32_t line = 0;   // from 1
  std::uint32_t col = 0;    // code points before it on its line
  std::uint32_t cps = 0;    // its length in code points
};

// Tokens of `text`, ending with one Tok::End token; false when the text has
// a lexical error, nests ( { << deeper than max_nesting, or has no token.
bool lex(std::string_view text, std::size_t max_nesting, std::vector<Token>& out);

}  // namespace norm::syntax
