// Pass 5: `test` blocks: perception given per cycle, expected outcomes.
#include <fmt/format.h>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

std::optional<UnitTest::Object> given_object(Context& cx, const ast::GivenObject& g) {
  const Program& p = cx.program;
  auto it = cx.inputs.find(g.type.text);
  if (it == cx.inputs.end()) {
    cx.diags.error("unknown-input", g.type.loc,
                   fmt::format("unknown input `{}`{}", g.type.text,
                               did_you_mean(g.type.text, Context::keys(cx.inputs))));
    return std::nullopt;
  }
  Index type = p.types[kStateType].attrs[p.types[kStateType].find(g.type.text)].type.id;
  const ObjectType& t = p.types[type];
  UnitTest::Object obj{type, {}, g.loc};
  std::vector<std::string> names;
  for (const Attribute& a : t.attrs) names.push_back(a.name);
  std::vector<bool> given(t.attrs.size(), false);
  for (const ast::Setting& s : g.attrs) {
    Index a = t.find(s.attr.text);
    if (a == kNone) {
      cx.diags.error("unknown-attribute", s.attr.loc,
                     fmt::format("input `{}` has no attribute ^{}{}", t.name, s.attr.text,
                                 did_you_mean(s.attr.text, names)));
      continue;
    }
    if (given[a]) {
      cx.diags.error("duplicate-attribute", s.attr.loc,
                     fmt::format("^{} is given twice for this `{}`", s.attr.text, t.name));
      continue;
    }
    given[a] = true;
    if (auto v = resolve_value(cx, s.value, t.attrs[a].type, "^" + s.attr.text))
      obj.attrs.emplace_back(a, *v);
  }
  std::string missing;
  for (std::size_t a = 0; a < t.attrs.size(); ++a)
    if (!given[a] && !t.attrs[a].optional) missing += (missing.empty() ? "^" : ", ^") + t.attrs[a].name;
  if (!missing.empty()) {
    Diagnostic& d = cx.diags.error("missing-attribute", g.loc,
                                   fmt::format("this `{}` lacks {}", t.name, missing));
    d.notes.push_back({t.loc, "mark an attribute `optional` where perception may leave it out"});
  }
  return obj;
}

}  // namespace

void check_tests(Context& cx) {
  Program& p = cx.program;
  cx.each<ast::Test>([&](const ast::Test& src) {
    UnitTest t{src.name, {}, src.loc};
    bool have_given = false;
    for (const ast::TestStep& s : src.steps) {
      UnitTest::Step step;
      step.loc = s.loc;
      switch (s.kind) {
        case ast::TestStep::Kind::Given: {
          step.kind = UnitTest::Step::Kind::Given;
          have_given = true;
          if (s.at) {
            ast::Value v;
            v.kind = ast::Value::Kind::Number;
            v.number = *s.at;
            v.loc = s.at->loc;
            if (auto when = resolve_value(cx, v, Type{TypeKind::Real, Dim::Time, kNone}, "the cycle's time"))
              step.time = when->real;
          }
          std::map<Index, Loc> singles;
          for (const ast::GivenObject& g : s.objects) {
            auto obj = given_object(cx, g);
            if (!obj) continue;
            const Attribute& link = p.types[kStateType].attrs[p.types[kStateType].find(g.type.text)];
            if (!link.multiple) {
              auto [it, fresh] = singles.try_emplace(obj->type, g.loc);
              if (!fresh) {
                Diagnostic& d = cx.diags.error(
                    "bad-test", g.loc,
                    fmt::format("input `{}` is a single object, but this cycle gives two", g.type.text));
                d.notes.push_back({it->second, "the first one"});
                continue;
              }
            }
            step.objects.push_back(std::move(*obj));
          }
          break;
        }
        case ast::TestStep::Kind::ExpectOperator: {
          step.kind = UnitTest::Step::Kind::ExpectOperator;
          step.target = find_production(cx, s.name.text, Production::Kind::Operator);
          if (step.target == kNone) {
            std::vector<std::string> ops;
            for (Index o : p.operators()) ops.push_back(p.productions[o].name);
            cx.diags.error("unknown-operator", s.name.loc,
                           fmt::format("unknown operator `{}`{}", s.name.text,
                                       did_you_mean(s.name.text, ops)));
            continue;
          }
          break;
        }
        case ast::TestStep::Kind::ExpectOutput: {
          step.kind = UnitTest::Step::Kind::ExpectOutput;
          step.target = p.find_output(s.name.text);
          if (step.target == kNone) {
            std::vector<std::string> outs;
            for (const Output& o : p.outputs) outs.push_back(o.name);
            cx.diags.error("unknown-attribute", s.name.loc,
                           fmt::format("^{} is not an output{}", s.name.text,
                                       did_you_mean(s.name.text, outs)));
            continue;
          }
          auto v = resolve_value(cx, *s.value, p.outputs[step.target].type, "output ^" + s.name.text);
          if (!v) continue;
          step.value = *v;
          break;
        }
        case ast::TestStep::Kind::ExpectImpasse: {
          step.kind = UnitTest::Step::Kind::ExpectImpasse;
          const std::string& k = s.name.text;
          if (k == "tie") step.impasse = UnitTest::Step::Impasse::Tie;
          else if (k == "conflict") step.impasse = UnitTest::Step::Impasse::Conflict;
          else if (k == "none") step.impasse = UnitTest::Step::Impasse::None;
          else if (k == "constraint-failure") step.impasse = UnitTest::Step::Impasse::ConstraintFailure;
          else {
            cx.diags.error("bad-test", s.name.loc,
                           fmt::format("unknown impasse `{}`{}", k,
                                       did_you_mean(k, {"tie", "conflict", "none",
                                                        "constraint-failure"})));
            continue;
          }
          for (const ast::Name& c : s.candidates) {
            Index o = find_production(cx, c.text, Production::Kind::Operator);
            if (o == kNone) {
              std::vector<std::string> ops;
              for (Index op : p.operators()) ops.push_back(p.productions[op].name);
              cx.diags.error("unknown-operator", c.loc,
                             fmt::format("unknown operator `{}`{}", c.text, did_you_mean(c.text, ops)));
            }
            else {
              step.candidates.push_back(o);
            }
          }
          break;
        }
      }
      if (step.kind != UnitTest::Step::Kind::Given && !have_given) {
        cx.diags.error("bad-test", s.loc, "an expectation needs a `given` before it");
        continue;
      }
      t.steps.push_back(std::move(step));
    }
    p.tests.push_back(std::move(t));
  });
}

}  // namespace norm::sema
