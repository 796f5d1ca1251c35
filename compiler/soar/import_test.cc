// `norm import soar` on Soar written by hand: the thesis's operators and
// Table II in Soar syntax must give the findings `norm check` gives on the
// thesis's norm file (the oracle: the norm file, checked as norm source),
// and what cannot be translated is named at its line.
#include "compiler/soar/import.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <fstream>
#include <set>
#include <sstream>

#include "compiler/analysis/findings.h"
#include "compiler/diag/render.h"
#include "compiler/soar/reader.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Checked {
  std::optional<norm::Program> program;
  std::vector<norm::Diagnostic> diags;
  std::string text;  // rendered
  std::string imported;
};

Checked import_text(const std::string& name, const std::string& soar, const std::string& schema) {
  Checked out;
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  norm::FileId id = sm.add(name, soar);
  std::vector<norm::soar::SoarFile> files = {{id, norm::soar::read_soar(id, sm.text(id), diags)}};
  norm::soar::ImportOptions opts;
  opts.schema = schema;
  norm::soar::Imported imported;
  if (norm::soar::import_soar(files, opts, sm, imported, diags)) {
    out.imported = imported.text;
    out.program = norm::compile_source(name + ".norm", imported.text, sm, diags);
    if (out.program) {
      norm::soar::relocate(*out.program, imported);
      norm::report_findings(*out.program, norm::analyze(*out.program), diags);
    }
  }
  diags.sort();
  out.diags = diags.all();
  for (const norm::Diagnostic& d : out.diags) out.text += norm::render_text(d, sm);
  return out;
}

// The analysis's findings as code and message (the places differ: one
// points into the .soar file, the other into the .norm file).
std::multiset<std::string> findings(const std::vector<norm::Diagnostic>& diags) {
  static const std::set<std::string> analysis = {"conflict", "missing", "gap",       "unreachable",
                                                 "dead",     "redundant", "tier-override", "chatter"};
  std::multiset<std::string> out;
  for (const norm::Diagnostic& d : diags)
    if (analysis.count(d.code)) out.insert(d.code + ": " + d.message);
  return out;
}

std::multiset<std::string> findings_of_norm_file(const std::string& path) {
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  std::optional<norm::Program> p = norm::compile_file(path, sm, diags);
  REQUIRE(p);
  norm::report_findings(*p, norm::analyze(*p), diags);
  return findings(diags.all());
}

}  // namespace

TEST_CASE("soar import: the thesis in Soar syntax has the findings of the thesis's norm file") {
  std::string soar = slurp(NORM_SOURCE_DIR "/tests/soar/thesis.soar");
  Checked c = import_text("thesis.soar", soar, "std.perception");
  INFO(c.text);
  INFO(c.imported);
  REQUIRE(c.program);
  CHECK(c.program->operators().size() == 9);
  CHECK(c.program->preferences.size() == 7);
  std::multiset<std::string> expected = findings_of_norm_file(NORM_SOURCE_DIR "/norms/social-speed.norm");
  std::multiset<std::string> got = findings(c.diags);
  CHECK(expected.size() > 10);
  CHECK(got == expected);
  // and they point at the Soar productions
  for (const norm::Diagnostic& d : c.diags)
    if (d.code == "missing" || d.code == "conflict") CHECK(d.loc.file == 0);
}

TEST_CASE("soar import: an inferred schema reads enums, booleans and numbers from the tests") {
  Checked c = import_text("thesis.soar", slurp(NORM_SOURCE_DIR "/tests/soar/thesis.soar"), "");
  INFO(c.text);
  INFO(c.imported);
  REQUIRE(c.program);
  CHECK(c.imported.find("enum topology { open corridor nearing-intersection on-intersection other }") !=
        std::string::npos);
  CHECK(c.imported.find("^target bool") != std::string::npos);
  CHECK(c.imported.find("^distance number") != std::string::npos);
  CHECK(c.imported.find("^max-speed number = 1") != std::string::npos);
  // The same missing preferences as with the thesis's schema: which pairs.
  auto pairs = [](const std::vector<norm::Diagnostic>& ds) {
    std::set<std::string> out;
    for (const norm::Diagnostic& d : ds)
      if (d.code == "missing") out.insert(d.message.substr(0, d.message.find(" (a tie")));
    return out;
  };
  Checked with_schema = import_text("thesis.soar", slurp(NORM_SOURCE_DIR "/tests/soar/thesis.soar"), "std.perception");
  CHECK(pairs(c.diags) == pairs(with_schema.diags));
}

TEST_CASE("soar import: what has no norm counterpart is named at its line, and the rest is read") {
  const char* soar = R"(sp {propose*hello
   (state <s> ^type state)
-->
   (<s> ^operator <o> +)
   (<o> ^name hello)
}
sp {apply*hello
   (state <s> ^operator.name hello)
-->
   (write |Hello World|)
   (halt)
}
sp {propose*wait
   (state <s> ^io.input-link.agent <a>)
   (<a> ^distance < 1.0)
-->
   (<s> ^operator <o> +)
   (<o> ^name wait)
}
sp {tie*substate
   (state <s> ^impasse tie ^superstate <ss>)
-->
   (<ss> ^operator <o> >)
}
sp {compare*by-attribute
   (state <s> ^operator <o1> + <o2> +)
   (<o1> ^name wait ^urgency high)
   (<o2> ^name hello)
-->
   (<s> ^operator <o1> > <o2>)
}
sp {compare*parallel
   (state <s> ^operator <o1> + <o2> +)
   (<o1> ^name wait)
   (<o2> ^name hello)
-->
   (<s> ^operator <o1> & <o2>)
}
sp {propose*by-variable-attribute
   (state <s> ^io.input-link <il>)
   (<il> ^<dir> <x>)
-->
   (<s> ^operator <o> +)
   (<o> ^name look)
}
gp {propose*gp [a b]
}
)";
  Checked c = import_text("agent.soar", soar, "");
  INFO(c.imported);
  INFO(c.text);
  CHECK(c.text.find("agent.soar:10:4: warning: left out of `apply*hello`: the call `(write ...)`") != std::string::npos);
  CHECK(c.text.find("agent.soar:21:15: warning: left out of `tie*substate`: a substate rule (it tests `^impasse`)") != std::string::npos);
  CHECK(c.text.find("agent.soar:27:21: warning: left out of `compare*by-attribute`: a comparison that tests an "
                    "operator's attributes (norm compares operators by name)") != std::string::npos);
  CHECK(c.text.find("agent.soar:37:9: warning: left out of `compare*parallel`: the parallel preference `&`") !=
        std::string::npos);
  CHECK(c.text.find("agent.soar:41:11: warning: left out of `propose*by-variable-attribute`: an attribute that is "
                    "not a symbol") != std::string::npos);
  CHECK(c.text.find("agent.soar:46:1: warning: `gp` (a production template) is not read") != std::string::npos);
  REQUIRE(c.program);
  CHECK(c.program->operators().size() == 2);  // hello and wait
}

TEST_CASE("soar import: a syntax error is located and the next production is still read") {
  const char* soar = R"(sp {propose*a
   (state <s> ^io.input-link.environment.topology open
-->
   (<s> ^operator <o> +)
   (<o> ^name a)
}
sp {propose*b
   (state <s> ^io.input-link.environment.topology corridor)
-->
   (<s> ^operator <o> +)
   (<o> ^name b)
}
)";
  Checked c = import_text("broken.soar", soar, "");
  INFO(c.text);
  CHECK(c.text.find("broken.soar:3:1: error: expected `)` closing the condition, found `-->` [soar-syntax]") !=
        std::string::npos);
  INFO(c.text);
  CHECK(c.imported.find("operator b") != std::string::npos);
  CHECK(c.imported.find("operator a") == std::string::npos);
}

TEST_CASE("soar reader: tokens as Soar reads them") {
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  const char* text = R"(# a comment
sp {x*y "doc" :o-support
   (state <s> ^a <> <b> ^b << p q >> ^c { >= -2 < 3.5e1 } ^d |a b| -^e ^f.g <=> <h>)
   -{ (<s> ^k 2nd) -(<s> ^m <n>) }
-->
   (<s> ^operator <o> + ^x (+ <b> 2.0) ^y <h> -)
   (<s> ^operator <o> > <p> ^operator <o> = 0.5 ^operator <o> !)
})";
  norm::FileId id = sm.add("t.soar", text);
  auto prods = norm::soar::read_soar(id, sm.text(id), diags);
  REQUIRE(diags.all().empty());
  REQUIRE(prods.size() == 1);
  const norm::soar::Production& p = prods[0];
  CHECK(p.name == "x*y");
  CHECK(p.doc == "doc");
  CHECK(p.flags == std::vector<std::string>{":o-support"});
  REQUIRE(p.conditions.size() == 2);
  const auto& attrs = p.conditions[0].attrs;
  REQUIRE(attrs.size() == 6);
  CHECK(attrs[0].values[0].test.rel == "<>");
  CHECK(attrs[0].values[0].test.operand.kind == norm::soar::Sym::Kind::Var);
  CHECK(attrs[1].values[0].test.disjuncts.size() == 2);
  REQUIRE(attrs[2].values[0].test.conjuncts.size() == 2);
  CHECK(attrs[2].values[0].test.conjuncts[0].operand.number == -2);
  CHECK(attrs[2].values[0].test.conjuncts[1].operand.number == 35);
  CHECK(attrs[3].values[0].test.operand.kind == norm::soar::Sym::Kind::String);
  CHECK(attrs[3].values[0].test.operand.text == "a b");
  CHECK(attrs[4].negated);
  CHECK(attrs[5].path.size() == 2);
  CHECK(attrs[5].values[0].test.rel == "<=>");
  CHECK(p.conditions[1].kind == norm::soar::Condition::Kind::Conjunction);
  CHECK(p.conditions[1].conjunction[0].attrs[0].values[0].test.operand.kind == norm::soar::Sym::Kind::Symbol);
  REQUIRE(p.actions.size() == 2);
  CHECK(p.actions[0].attrs[1].values[0].value.is_call);
  CHECK(p.actions[0].attrs[2].values[0].pref == "-");
  CHECK(p.actions[1].attrs[0].values[0].binary);
  CHECK(p.actions[1].attrs[1].values[0].numeric);
  CHECK(p.actions[1].attrs[2].values[0].pref == "!");
}

TEST_CASE("soar import: a second proposal of a name is a second operator with the same preferences") {
  const char* soar = R"(sp {propose*go
   (state <s> ^io.input-link <il>)
   (<il> ^agent <a>)
   (<a> -^distance)
-->
   (<s> ^operator <o> +)
   (<o> ^name go)
}
sp {propose*go*far
   (state <s> ^io.input-link.agent <a>)
   (<a> ^distance > 3.0)
-->
   (<s> ^operator <o> +)
   (<o> ^name go)
}
sp {propose*stop
   (state <s> ^io.input-link.agent.distance < 1.0)
-->
   (<s> ^operator <o> +)
   (<o> ^name stop)
}
sp {prefer*stop
   (state <s> ^operator <o1> + <o2> +)
   (<o1> ^name stop)
   (<o2> ^name go)
-->
   (<s> ^operator <o1> > <o2>)
}
)";
  Checked c = import_text("two.soar", soar, "");
  INFO(c.text);
  INFO(c.imported);
  REQUIRE(c.program);
  CHECK(c.program->operators().size() == 3);
  CHECK(c.imported.find("input agent { ^distance number optional }") != std::string::npos);
  CHECK(c.imported.find("prefer stop > go\n") != std::string::npos);
  CHECK(c.imported.find("prefer stop > go-2\n") != std::string::npos);
  CHECK(c.text.find("two.soar:9:5: note: a second proposal of `go` is the operator `go-2`") != std::string::npos);
  // `-^distance` is an absence the analysis can reach: `go` is proposed somewhere.
  CHECK(c.text.find("operator `go` is never proposed") == std::string::npos);
}

TEST_CASE("soar import: a bare (state <s>) and a state attribute no production writes") {
  const char* soar = R"(sp {propose*a
   (state <s> ^mode fast)
-->
   (<s> ^operator <o> +)
   (<o> ^name a)
}
sp {propose*b
   (state <s>)
-->
   (<s> ^operator <o> +)
   (<o> ^name b)
}
)";
  Checked c = import_text("bare.soar", soar, "");
  INFO(c.text);
  INFO(c.imported);
  REQUIRE(c.program);
  CHECK(c.program->operators().size() == 2);
  // written by no production read: memory that may hold any value, or none
  CHECK(c.imported.find("enum mode { fast other }") != std::string::npos);
  CHECK(c.imported.find("memory { ^mode mode }") != std::string::npos);
  CHECK(c.text.find("soar-untranslated") == std::string::npos);
}
