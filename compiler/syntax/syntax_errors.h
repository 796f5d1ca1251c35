// Turns ANTLR's recognition errors into diagnostics a person understands:
// "expected `-->` after the conditions of operator `pursuit`, found `normal`".
// At most one syntax error is reported per top-level declaration, so one
// typo gives one error; recovery itself is ANTLR's (single-token insertion
// and deletion, then resynchronisation at the next declaration).
#pragma once

#include <antlr4-runtime.h>

#include "compiler/diag/diagnostic.h"

namespace norm::syntax {

class ErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  ErrorStrategy(DiagnosticBag& diags, FileId file) : diags_(diags), file_(file) {}
  std::size_t errors() const { return errors_; }

 protected:
  void reportNoViableAlternative(antlr4::Parser* p, const antlr4::NoViableAltException& e) override;
  void reportInputMismatch(antlr4::Parser* p, const antlr4::InputMismatchException& e) override;
  void reportFailedPredicate(antlr4::Parser* p, const antlr4::FailedPredicateException& e) override;
  void reportUnwantedToken(antlr4::Parser* p) override;
  void reportMissingToken(antlr4::Parser* p) override;
  // Recovery never consumes the keyword that starts the next declaration,
  // so an error stays inside the declaration that has it.
  antlr4::Token* singleTokenDeletion(antlr4::Parser* p) override;
  void consumeUntil(antlr4::Parser* p, const antlr4::misc::IntervalSet& set) override;

 public:
  // Places (line, column) of lexical errors already reported: a syntax error
  // in the same declaration is their consequence and is not reported again.
  std::vector<std::pair<std::size_t, std::size_t>> lexical_errors;

 private:
  void emit(antlr4::Parser* p, antlr4::Token* found, const antlr4::misc::IntervalSet& expected,
            bool missing);
  DiagnosticBag& diags_;
  FileId file_;
  std::size_t errors_ = 0;
  std::size_t last_decl_ = static_cast<std::size_t>(-1);
  // A keyword used as a name: recovery steps over it instead of starting
  // a new declaration there (one mistake, one error).
  std::size_t skip_keyword_ = static_cast<std::size_t>(-1);
};

// How a token type reads in a message: "`-->`", "a name", "end of file".
std::string token_display(std::size_t type, const antlr4::dfa::Vocabulary& vocab);

}  // namespace norm::syntax
