// The fast parser against the ANTLR parser, the reference: on every file of
// the repository, on generated bases, on random files drawn from the
// grammar and on mutations of all of them, parse_file() gives the same tree
// (places included) and the same diagnostics with either parser, and the
// fast parser alone accepts exactly the files the reference accepts.
#include "compiler/syntax/descent.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/generate.h"
#include "compiler/syntax/parse.h"
#include "tests/unit/rng.h"

using namespace norm;

namespace {

struct Outcome {
  std::optional<ast::File> file;
  std::vector<std::string> diags;  // code, place and message of each
};

Outcome parse_with(const std::string& text, ParseLimits::Parser parser) {
  SourceManager sm;  // one file: both runs give it FileId 0
  FileId id = sm.add("t.norm", text);
  DiagnosticBag bag;
  ParseLimits limits;
  limits.parser = parser;
  Outcome out;
  out.file = parse_file(sm, id, bag, limits);
  for (const Diagnostic& d : bag.all())
    out.diags.push_back(fmt::format("{} {}:{}+{} {}", d.code, d.loc.line, d.loc.col, d.loc.len, d.message));
  return out;
}

struct Tally {
  std::size_t files = 0, accepted = 0;
};

// False (with the reason in `why`) when the two parsers disagree on `text`.
bool agree(const std::string& text, Tally& tally, std::string& why) {
  Outcome ref = parse_with(text, ParseLimits::Parser::Antlr);
  Outcome fast = parse_with(text, ParseLimits::Parser::Fast);
  SourceManager sm;
  FileId id = sm.add("t.norm", text);
  bool descent_alone = syntax::parse_descent(sm, id, ParseLimits{}.max_nesting).has_value();
  ++tally.files;
  tally.accepted += ref.file.has_value();
  if (descent_alone != ref.file.has_value()) {
    why = descent_alone ? "the fast parser accepts a file the reference rejects"
                        : "the fast parser declines a file the reference accepts";
    return false;
  }
  if (ref.file.has_value() != fast.file.has_value() || (ref.file && !(*ref.file == *fast.file))) {
    why = "the trees differ";
    return false;
  }
  if (ref.diags != fast.diags) {
    why = "the diagnostics differ";
    return false;
  }
  return true;
}

void check_all(const std::vector<std::string>& texts, Tally& tally) {
  for (const std::string& t : texts) {
    std::string why;
    bool ok = agree(t, tally, why);
    if (!ok) FAIL_CHECK(why << " on:\n" << t);
  }
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> repository_files() {
  std::vector<std::string> out;
  for (const char* dir : {"norms", "stdlib", "examples", "tests/golden"}) {
    std::filesystem::path root = std::filesystem::path(NORM_SOURCE_DIR) / dir;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".norm") out.push_back(read(e.path()));
  }
  return out;
}

// Files drawn from grammar/Norm.g4, rule by rule, mostly well-formed; the
// blanks between tokens are random (none where no token can merge with
// its neighbour, line breaks, comments, CRLF) so that places are exercised.
class Drawn {
 public:
  // dense: mostly conjunctive tests full of offsets, numbers and units,
  // where a token may belong to the test before it or start the next.
  explicit Drawn(std::uint64_t seed, bool dense = false) : rng_(seed), dense_(dense) {}

  std::string file() {
    out_.clear();
    if (rng_.chance(30)) tok("norm"), module(), maybe_string(50);
    std::size_t n = 1 + rng_.below(6);
    for (std::size_t i = 0; i < n; ++i) decl();
    if (rng_.chance(20)) out_ += pick({"\n", " # trailing é\n", "\r\n", ""});
    return out_;
  }

 private:
  std::string pick(std::initializer_list<const char*> xs) {
    std::vector<const char*> v(xs);
    return v[rng_.below(v.size())];
  }
  static bool inert(char c) { return std::string_view("(){}^,~!").find(c) != std::string_view::npos; }
  void tok(const std::string& t) {
    if (!out_.empty()) {
      bool may_touch = inert(out_.back()) || inert(t[0]);
      std::size_t k = rng_.weighted({may_touch ? 25u : 0u, 60, 8, 3, 2, 2});
      static const char* kBlanks[] = {"", " ", "\n", "\t  ", " # a comment, é ü\n", "\r\n"};
      out_ += kBlanks[k];
    }
    out_ += t;
  }
  void name() {
    tok(pick({"a", "b", "speed", "x-y", "m", "s", "at", "e", "e5", "normal", "in-front", "stately", "tie",
              "first", "best", "ruled", "Person_2", "deg"}));
  }
  void var() { tok(pick({"<a>", "<x-1>", "<B_c>", "<s>", "<t>"})); }
  void number() { tok(pick({"0", "1", "-2", "3.5", "-0.4", "1e3", "2E-2", "7.0e+1", "10", "-1.5e-3"})); }
  void string() { tok(pick({"\"\"", "\"doc\"", "\"é ü 日本\"", "\"a\\\"b\"", "\"c\\\\\"", "\"x y\""})); }
  void maybe_string(unsigned pct) {
    if (rng_.chance(pct)) string();
  }
  void module() {
    name();
    while (rng_.chance(30)) tok("."), name();
  }
  void unit() {
    name();
    if (rng_.chance(40)) {
      tok("/"), name();
      if (rng_.chance(30)) tok("^"), number();
    }
  }
  void quantity() {
    number();
    if (rng_.chance(50)) unit();
  }
  void value() {
    switch (rng_.weighted({4, 1, 1, 1, 3})) {
      case 0: quantity(); break;
      case 1: tok("true"); break;
      case 2: tok("false"); break;
      case 3: string(); break;
      default: name();
    }
  }
  void operand() { rng_.chance(40) ? var() : value(); }
  void simple_test() {
    if (rng_.chance(12)) {
      tok("<<");
      do value();
      while (rng_.chance(50));
      tok(">>");
      return;
    }
    if (rng_.chance(40)) tok(pick({"=", "<>", "<", "<=", ">", ">=", "<=>"}));
    operand();
    switch (dense_ ? rng_.weighted({30, 15, 15, 30, 2, 2}) : rng_.weighted({70, 10, 10, 6, 2, 2})) {
      case 0: break;
      case 1: tok("+"), operand(); break;
      case 2: tok("-"), operand(); break;
      case 3: number(); if (rng_.chance(50)) unit(); break;  // `<t> -2 s`
      case 4: tok("*"), operand(); break;
      default: tok("/"), operand();
    }
  }
  void attr_test() {
    tok("^"), name();
    while (rng_.chance(20)) tok("."), name();
    if (rng_.chance(dense_ ? 80 : 25)) {
      tok("{");
      do simple_test();
      while (rng_.chance(50));
      tok("}");
    } else {
      simple_test();
    }
  }
  void condition(int depth) {
    if (depth < 3 && rng_.chance(10)) {
      tok("-"), tok("{");
      do condition(depth + 1);
      while (rng_.chance(40));
      tok("}");
      return;
    }
    if (rng_.chance(20)) tok("-");
    tok("(");
    if (rng_.chance(50)) {
      tok("state");
      if (rng_.chance(50)) var();
    } else {
      var();
    }
    std::size_t n = rng_.below(4);
    for (std::size_t i = 0; i < n; ++i) attr_test();
    tok(")");
  }
  void conditions() {
    do condition(0);
    while (rng_.chance(50));
  }
  void action() {
    if (rng_.chance(30)) return name();
    tok("(");
    if (rng_.chance(30)) var();
    else if (rng_.chance(20)) tok("state");
    do tok("^"), name(), operand();
    while (rng_.chance(40));
    tok(")");
  }
  void attr_decls() {
    tok("{");
    while (rng_.chance(60)) {
      tok("^"), name(), name();
      while (rng_.chance(25)) name();
      if (rng_.chance(30)) tok("="), value();
    }
    tok("}");
  }
  void production(bool op) {
    tok(op ? "operator" : "rule"), name();
    if (op && rng_.chance(20)) tok("in"), name();
    maybe_string(40);
    conditions();
    tok("-->");
    while (rng_.chance(50)) action();
  }
  void preference() {
    tok("prefer"), name();
    switch (rng_.below(6)) {
      case 0: tok(pick({">", "<"})), name(); break;
      case 1: tok("="), name(); break;
      case 2: tok("="), quantity(); break;
      case 3: name(); break;
      case 4: tok("!"); break;
      default: tok("~");
    }
    if (rng_.chance(30)) tok("when"), conditions();
  }
  void test_decl() {
    tok("test"), string(), tok("{");
    while (rng_.chance(60)) {
      switch (rng_.below(4)) {
        case 0:
          tok("given");
          if (rng_.chance(40)) tok(rng_.chance(90) ? "at" : "by"), quantity();
          while (rng_.chance(50)) {
            tok("("), name();
            while (rng_.chance(50)) tok("^"), name(), value();
            tok(")");
          }
          break;
        case 1:
          tok("expect"), tok("impasse"), name();
          if (rng_.chance(50)) {
            tok("{");
            do name();
            while (rng_.chance(50));
            tok("}");
          }
          break;
        case 2: tok("expect"), tok("^"), name(), value(); break;
        default: tok("expect"), name();
      }
    }
    tok("}");
  }
  void decl() {
    switch (rng_.below(15)) {
      case 0: tok("import"), rng_.chance(30) ? string() : module(); break;
      case 1: tok("const"), name(), tok("="), value(); break;
      case 2:
        tok("enum"), name(), tok("{");
        while (rng_.chance(70)) {
          name();
          if (rng_.chance(40)) tok(",");
        }
        tok("}");
        break;
      case 3:
        tok("input"), name();
        if (rng_.chance(30)) name();
        attr_decls();
        break;
      case 4: tok(pick({"derived", "memory", "output"})), attr_decls(); break;
      case 5:
        tok("behavior"), name(), maybe_string(40), tok("{");
        while (rng_.chance(60)) tok("^"), name(), value();
        tok("}");
        break;
      case 6:
      case 7: production(true); break;
      case 8: production(false); break;
      case 9:
      case 10: preference(); break;
      case 11:
        tok("tiers"), name();
        do tok(">"), name();
        while (rng_.chance(40));
        break;
      case 12: tok("on"), name(), name(); break;
      case 13: tok("pragma"), name(), name(), name(); break;
      default: test_decl();
    }
  }

  test::Rng rng_;
  bool dense_;
  std::string out_;
};

// One small change to a file: a word deleted, doubled, swapped with the
// next or inserted, or a character inserted or deleted.
std::string mutate(const std::string& text, test::Rng& rng) {
  static const std::vector<std::string> kWords{
      "(", ")", "{", "}", "<<", ">>", "^", "-", "-->", "<a>", "5", "-2", "m", "/", "*", "+", "=", "<", "<=>",
      "state", "operator", "prefer", "when", "\"s\"", ".", ",", "!", "~", "test", "expect", "given", "at", "1e9999"};
  static const std::vector<std::string> kChars{"\"", "\\", "\n", "é", "#", "-", "<", ">", "5", ".", "e", " ", "@", "\r"};
  std::string s = text;
  if (s.empty()) return rng.pick(kWords);
  std::size_t at = rng.below(s.size());
  while (at > 0 && (static_cast<unsigned char>(s[at]) & 0xC0) == 0x80) --at;  // keep UTF-8 whole
  std::size_t word_end = s.find_first_of(" \n\t", at);
  if (word_end == std::string::npos) word_end = s.size();
  switch (rng.below(6)) {
    case 0: return s.erase(at, word_end - at);
    case 1: return s.insert(at, s.substr(at, word_end - at) + " ");
    case 2: return s.insert(at, " " + rng.pick(kWords) + " ");
    case 3: return s.insert(at, rng.pick(kChars));
    case 4: {
      std::size_t n = 1;
      while (at + n < s.size() && (static_cast<unsigned char>(s[at + n]) & 0xC0) == 0x80) ++n;
      return s.erase(at, n);
    }
    default: {
      std::size_t next = s.find_first_not_of(" \n\t", word_end);
      if (next == std::string::npos) return s;
      std::size_t next_end = s.find_first_of(" \n\t", next);
      if (next_end == std::string::npos) next_end = s.size();
      return s.substr(0, at) + s.substr(next, next_end - next) + s.substr(word_end, next - word_end) +
             s.substr(at, word_end - at) + s.substr(next_end);
    }
  }
}

}  // namespace

TEST_CASE("the fast parser and the reference agree on the repository's norm files, and on their mutations") {
  std::vector<std::string> files = repository_files();
  REQUIRE(files.size() > 100);
  Tally tally;
  check_all(files, tally);
  CHECK(tally.accepted > 50);
  test::Rng rng(21);
  std::vector<std::string> mutants;
  for (const std::string& f : files)
    if (f.size() < 20000)
      for (int i = 0; i < 3; ++i) mutants.push_back(mutate(f, rng));
  Tally mutated;
  check_all(mutants, mutated);
  MESSAGE(tally.files << " files (" << tally.accepted << " parse), " << mutated.files << " mutants ("
                      << mutated.accepted << " parse)");
}

TEST_CASE("the fast parser and the reference agree on files drawn from the grammar, and on their mutations") {
  const char* env = std::getenv("NORM_PARSER_FILES");  // more, for a longer search
  int n = env ? std::atoi(env) : 1500;
  Drawn drawn(7 + static_cast<std::uint64_t>(n)), dense(9 + static_cast<std::uint64_t>(n), true);
  test::Rng rng(8);
  std::vector<std::string> files, mutants;
  for (int i = 0; i < n; ++i) {
    files.push_back(i % 2 ? dense.file() : drawn.file());
    mutants.push_back(mutate(files.back(), rng));
  }
  Tally tally, mutated;
  check_all(files, tally);
  check_all(mutants, mutated);
  // Most drawn files are well-formed, so trees (not only verdicts) compare.
  CHECK(tally.accepted > tally.files / 2);
  CHECK(mutated.accepted > 0);
  CHECK(mutated.accepted < mutated.files);
  MESSAGE(tally.files << " drawn (" << tally.accepted << " parse), " << mutated.files << " mutants ("
                      << mutated.accepted << " parse)");
}

TEST_CASE("the fast parser and the reference agree on a generated base") {
  Tally tally;
  check_all({bench::generate_base({150, 10, 8, 6, 3})}, tally);
  CHECK(tally.accepted == 1);
}

TEST_CASE("the fast parser takes ANTLR's choice where the grammar is ambiguous") {
  SourceManager sm;
  FileId id = sm.add("t.norm", "operator o (state ^d << 1 m >> ^t { <t> -2 s } ^v 3 m/s^2) -->\n");
  std::optional<ast::File> f = syntax::parse_descent(sm, id, 64);
  REQUIRE(f);
  const auto& attrs = std::get<ast::Production>(f->decls[0]).conditions[0].attrs;
  REQUIRE(attrs.size() == 3);
  REQUIRE(attrs[0].tests[0].disjuncts.size() == 1);  // one quantity, not 1 and m
  CHECK(attrs[0].tests[0].disjuncts[0].number.unit == "m");
  REQUIRE(attrs[1].tests.size() == 1);  // one test with an offset, not <t> and -2 s
  CHECK(attrs[1].tests[0].offset->amount.number.number == 2);
  CHECK(attrs[1].tests[0].offset->amount.number.unit == "s");
  CHECK(attrs[2].tests[0].operand.index() == 1);
  CHECK(std::get<ast::Value>(attrs[2].tests[0].operand).number.unit == "m/s^2");
  CHECK(std::get<ast::Value>(attrs[2].tests[0].operand).number.unit_loc.len == 5);
  // `1.` is the number 1 and a dot: the dot then fails the parse.
  CHECK_FALSE(syntax::parse_descent(sm, sm.add("u.norm", "const c = 1.\n"), 64));
}
