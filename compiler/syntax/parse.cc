// Lexing, pre-checks on the token stream, and parsing. The tree walk that
// builds the AST is in ast_builder.cc; the fast parser tried first is in
// descent.cc.
#include "compiler/syntax/parse.h"

#include <fmt/format.h>

#include <mutex>

#include "NormLexer.h"
#include "NormParser.h"
#include "compiler/diag/utf8.h"
#include "compiler/syntax/ast_builder.h"
#include "compiler/syntax/descent.h"
#include "compiler/syntax/syntax_errors.h"

namespace norm {
namespace {

using normgen::NormLexer;

Loc token_loc(FileId file, const antlr4::Token& t) {
  std::size_t len = t.getStopIndex() >= t.getStartIndex() ? t.getStopIndex() - t.getStartIndex() + 1 : 1;
  return Loc{file, static_cast<std::uint32_t>(t.getLine()),
             static_cast<std::uint32_t>(t.getCharPositionInLine() + 1), static_cast<std::uint32_t>(len)};
}

std::string printable(const std::string& text) {
  if (text.size() == 1 && static_cast<unsigned char>(text[0]) >= 0x20 &&
      static_cast<unsigned char>(text[0]) < 0x7f)
    return fmt::format("`{}`", text);
  // Decode the one code point for a U+XXXX display.
  std::u32string u = antlrcpp::utf8_to_utf32(text.data(), text.data() + text.size());
  return fmt::format("U+{:04X}", u.empty() ? 0u : static_cast<unsigned>(u[0]));
}

// Reports lexical errors once each and repairs the stream so the parser does
// not add a second error for the same typo: bad characters are dropped, bad
// strings become strings. Refuses nesting deeper than the limit.
bool precheck(std::vector<std::unique_ptr<antlr4::Token>>& tokens, FileId file, DiagnosticBag& diags,
              const ParseLimits& limits, std::vector<std::pair<std::size_t, std::size_t>>& places) {
  bool ok = true;
  std::vector<std::unique_ptr<antlr4::Token>> kept;
  kept.reserve(tokens.size());
  std::size_t depth = 0;
  // A run of adjacent bad characters is one error. The pointer stays valid:
  // nothing else is reported while a run goes on.
  Diagnostic* run = nullptr;
  std::size_t run_end = 0, reported = 0;
  std::string run_first;
  for (auto& t : tokens) {
    if (t->getType() != NormLexer::BAD_CHAR) run = nullptr;
    switch (t->getType()) {
      case NormLexer::BAD_CHAR:
        ok = false;
        if (run && t->getStartIndex() == run_end && run->loc.line == t->getLine()) {
          ++run->loc.len;
          ++run_end;
          run->message = fmt::format("{} unexpected characters, starting with {}", run->loc.len, run_first);
          continue;
        }
        if (++reported > 20) continue;  // the file is not norm text; enough said
        run = &diags.error("bad-character", token_loc(file, *t),
                           fmt::format("unexpected character {}", printable(t->getText())));
        run_first = printable(t->getText());
        run_end = t->getStopIndex() + 1;
        places.emplace_back(t->getLine(), t->getCharPositionInLine() + 1);
        continue;
      case NormLexer::BAD_STRING: {
        std::string s = t->getText();
        Loc loc = token_loc(file, *t);
        std::size_t esc = std::string::npos;
        for (std::size_t i = 1; i + 1 < s.size() || (i + 1 == s.size() && s[i] == '\\'); ++i) {
          if (s[i] == '\\') {
            if (i + 1 < s.size() && (s[i + 1] == '"' || s[i + 1] == '\\')) {
              ++i;
              continue;
            }
            esc = i;
            break;
          }
        }
        if (esc != std::string::npos) {
          Loc at = loc;
          at.col += static_cast<std::uint32_t>(esc);
          at.len = 2;
          std::string seq = esc + 1 < s.size() ? s.substr(esc, 2) : "\\";
          diags.error("bad-escape", at,
                      fmt::format("unknown escape `{}` in a string (only \\\" and \\\\ are escapes)", seq));
        } else {
          diags.error("unterminated-string", loc, "string is not closed before the end of the line");
        }
        ok = false;
        places.emplace_back(t->getLine(), t->getCharPositionInLine() + 1);
        static_cast<antlr4::CommonToken*>(t.get())->setType(NormLexer::STRING);
        break;
      }
      case NormLexer::LPAREN:
      case NormLexer::LBRACE:
      case NormLexer::DISJ_OPEN:
        if (++depth > limits.max_nesting) {
          diags.error("too-deep", token_loc(file, *t),
                      fmt::format("nesting is deeper than {} levels", limits.max_nesting));
          return false;
        }
        break;
      case NormLexer::RPAREN:
      case NormLexer::RBRACE:
      case NormLexer::DISJ_CLOSE:
        if (depth) --depth;
        break;
      default: break;
    }
    kept.push_back(std::move(t));
  }
  tokens = std::move(kept);
  return ok;
}

// Soar's production syntax (`sp {...}`, `gp {...}`) at the start of a
// line: one error that says what it is, instead of a cascade of bad
// characters (`*`, `+`) and syntax errors.
bool soar_syntax(const SourceManager& sm, FileId id, DiagnosticBag& diags) {
  const std::string& s = sm.text(id);
  std::uint32_t line = 1;
  for (std::size_t at = 0; at < s.size(); ++line) {
    std::size_t end = s.find('\n', at);
    if (end == std::string::npos) end = s.size();
    std::size_t i = s.find_first_not_of(" \t", at);
    if (i < end && (s.compare(i, 2, "sp") == 0 || s.compare(i, 2, "gp") == 0)) {
      std::size_t j = s.find_first_not_of(" \t\r\n", i + 2);
      if (j != std::string::npos && s[j] == '{') {
        diags.error("syntax", Loc{id, line, static_cast<std::uint32_t>(i - at + 1), 2},
                    "this is Soar's production syntax (`" + s.substr(i, 2) +
                        " {...}`): a norm file writes an operator as `operator NAME \"description\" "
                        "(conditions) --> actions` and compares operators with `prefer` (docs/language.md)");
        return true;
      }
    }
    at = end + 1;
  }
  return false;
}

}  // namespace

bool check_text(const SourceManager& sm, FileId id, DiagnosticBag& diags) {
  const std::string& s = sm.text(id);
  std::uint32_t line = 1, col = 1;
  for (std::size_t i = 0; i < s.size();) {
    auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = utf8_length(s, i);
    if (n == 0 || c == 0) {
      diags.error("not-text", Loc{id, line, col, 1},
                  c == 0 ? "file contains a NUL byte: it is not a text file"
                         : "file is not valid UTF-8 text");
      return false;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += n;
  }
  return true;
}

namespace {

std::optional<ast::File> parse_checked(const SourceManager& sm, FileId id, DiagnosticBag& diags,
                                       const ParseLimits& limits) {
  antlr4::ANTLRInputStream input(sm.text(id));
  NormLexer lexer(&input);
  lexer.removeErrorListeners();
  std::vector<std::unique_ptr<antlr4::Token>> tokens = lexer.getAllTokens();

  bool any = false;
  for (auto& t : tokens) any = any || t->getChannel() == antlr4::Token::DEFAULT_CHANNEL;
  if (!any) {
    diags.error("empty-file", Loc{id, 1, 1, 0},
                "file has no declarations (expected a `norm` header, an import or a declaration)");
    return std::nullopt;
  }
  std::vector<std::pair<std::size_t, std::size_t>> lexical;
  bool lex_ok = precheck(tokens, id, diags, limits, lexical);
  if (!lex_ok && diags.all().back().code == "too-deep") return std::nullopt;
  if (tokens.empty()) return std::nullopt;  // every token was a reported bad character

  antlr4::ListTokenSource source(std::move(tokens));
  antlr4::CommonTokenStream stream(&source);
  normgen::NormParser parser(&stream);
  parser.removeErrorListeners();
  // Two stages, as ANTLR recommends: the fast SLL prediction bails out at
  // the first problem; only then is the file parsed again with full LL and
  // the reporting, recovering strategy.
  normgen::NormParser::FileContext* tree = nullptr;
  if (lex_ok) {
    parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
        antlr4::atn::PredictionMode::SLL);
    try {
      tree = parser.file();
    } catch (const antlr4::ParseCancellationException&) {
      tree = nullptr;
    }
    if (tree) return syntax::build_ast(tree, id, diags);
    stream.seek(0);
    parser.reset();
  }
  auto strategy = std::make_shared<syntax::ErrorStrategy>(diags, id);
  strategy->lexical_errors = std::move(lexical);
  parser.setErrorHandler(strategy);
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
      antlr4::atn::PredictionMode::LL);
  tree = parser.file();
  if (!lex_ok || strategy->errors() > 0) return std::nullopt;
  return syntax::build_ast(tree, id, diags);
}

}  // namespace

std::optional<ast::File> parse_file(const SourceManager& sm, FileId id, DiagnosticBag& diags,
                                    ParseLimits limits) {
  if (!check_text(sm, id, diags) || soar_syntax(sm, id, diags)) return std::nullopt;
  if (limits.parser == ParseLimits::Parser::Fast)
    if (std::optional<ast::File> f = syntax::parse_descent(sm, id, limits.max_nesting)) return f;
  // The generated lexer and parser share their DFA and prediction caches
  // between all instances, and ANTLR 4.9's C++ runtime (Debian 12's)
  // updates some of that shared state without synchronization (the DFA's
  // start state, the lexer's match counter, the prediction contexts' node
  // counter: data races, even where no output shows them). One parse at a
  // time makes compiling safe from any number of threads; what follows the
  // parse (checking, lowering) has no shared state and runs in parallel.
  static std::mutex antlr_caches;
  std::lock_guard<std::mutex> lock(antlr_caches);
  // The ANTLR runtime reports some failures by throwing; none may escape.
  try {
    return parse_checked(sm, id, diags, limits);
  } catch (const std::exception& e) {
    diags.error("internal", Loc{id, 0, 0, 0}, fmt::format("the parser failed: {}", e.what()));
    return std::nullopt;
  } catch (...) {
    diags.error("internal", Loc{id, 0, 0, 0}, "the parser failed");
    return std::nullopt;
  }
}

}  // namespace norm
