#include "compiler/rete/norm_tests.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/network.h"

namespace norm {
namespace {

rt::Val runtime_value(const Value& v, rt::Agent& agent) {
  switch (v.kind) {
    case TypeKind::Bool: return rt::Val::boolean(v.integer != 0);
    case TypeKind::Int: return rt::Val::int_(v.integer);
    case TypeKind::Real: return rt::Val::real_(v.real);
    case TypeKind::Enum: return rt::Val::enum_(v.enum_id, v.integer);
    case TypeKind::String: return agent.string_value(v.text);
    case TypeKind::Object: return rt::Val::none();
  }
  return rt::Val::none();
}

std::string where(const SourceManager& sm, const Loc& l) {
  if (!l.known() || l.file >= sm.size()) return "";
  return fmt::format("{}:{}:{}: ", sm.path(l.file), l.line, l.col);
}

std::string describe(const rt::Agent& agent, const rt::Decision& d) {
  auto names = [&](const std::vector<std::uint32_t>& ops) {
    std::string out;
    for (std::uint32_t o : ops) out += (out.empty() ? "" : " ") + std::string(agent.operator_name(o));
    return out;
  };
  if (!d.error.empty()) return "an error: " + d.error;
  switch (d.outcome) {
    case rt::OutcomeKind::Selected:
    case rt::OutcomeKind::Indifferent: return fmt::format("`{}`", agent.operator_name(d.selected));
    case rt::OutcomeKind::None: return "a none impasse (nothing proposed)";
    default: {
      std::string s = fmt::format("a {} impasse {{ {} }}", rt::outcome_text(d.outcome), names(d.involved));
      if (d.selected != rt::kNoId) s += fmt::format(", `{}` applied by the policy", agent.operator_name(d.selected));
      return s;
    }
  }
}

rt::OutcomeKind impasse_kind(UnitTest::Step::Impasse k) {
  switch (k) {
    case UnitTest::Step::Impasse::Tie: return rt::OutcomeKind::Tie;
    case UnitTest::Step::Impasse::Conflict: return rt::OutcomeKind::Conflict;
    case UnitTest::Step::Impasse::None: return rt::OutcomeKind::None;
    case UnitTest::Step::Impasse::ConstraintFailure: return rt::OutcomeKind::ConstraintFailure;
  }
  return rt::OutcomeKind::None;
}

}  // namespace

rt::Frame frame_of(const Program& p, const UnitTest::Step& given, rt::Agent& agent) {
  rt::Frame f;
  for (const UnitTest::Object& o : given.objects) {
    rt::Frame::Object fo;
    const ObjectType& t = p.types[o.type];
    fo.input = t.name;
    for (const auto& [attr, v] : o.attrs) fo.attrs.emplace_back(t.attrs[attr].name, runtime_value(v, agent));
    f.objects.push_back(std::move(fo));
  }
  return f;
}

std::vector<NormTestResult> run_norm_tests(const Program& p, const rt::NetworkPtr& net, const SourceManager& sm) {
  std::vector<NormTestResult> out;
  for (const UnitTest& t : p.tests) {
    // Only the tests of the file named: an imported file's tests run when
    // that file is tested (tests beside the norms import them).
    if (!p.files.empty() && t.loc.known() && t.loc.file < sm.size() && sm.path(t.loc.file) != p.files[0]) continue;
    NormTestResult r;
    r.name = t.name;
    r.loc = t.loc;
    rt::Agent agent(net);
    const rt::Decision* d = nullptr;
    auto fail = [&](const Loc& l, std::string msg) {
      if (!r.passed) return;
      r.passed = false;
      r.failure = where(sm, l) + msg;
    };
    for (const UnitTest::Step& s : t.steps) {
      if (!r.passed) break;
      switch (s.kind) {
        case UnitTest::Step::Kind::Given: {
          rt::Status st = agent.set_frame(frame_of(p, s, agent));
          if (!st.ok()) fail(s.loc, "the perception is refused: " + st.error);
          if (s.time) agent.set_time(*s.time);
          d = &agent.step();
          break;
        }
        case UnitTest::Step::Kind::ExpectOperator: {
          const std::string& name = p.productions[s.target].name;
          if (!d) break;
          bool ok = d->error.empty() && d->selected != rt::kNoId && agent.operator_name(d->selected) == name;
          if (!ok) fail(s.loc, fmt::format("expected `{}`, got {}", name, describe(agent, *d)));
          break;
        }
        case UnitTest::Step::Kind::ExpectOutput: {
          if (!d) break;
          std::uint32_t o = s.target;
          rt::Val want = runtime_value(s.value, agent);
          rt::Val got = d->outputs[o];
          bool ok = got.same(want) || (got.kind == rt::VKind::Real && want.kind == rt::VKind::Real &&
                                       std::fabs(got.real - want.real) <= 1e-9 * std::max(1.0, std::fabs(want.real)));
          if (!ok)
            fail(s.loc, fmt::format("expected ^{} {}, got {} (the decision: {})", p.outputs[o].name, p.format(s.value),
                                    agent.format_output(o), describe(agent, *d)));
          break;
        }
        case UnitTest::Step::Kind::ExpectImpasse: {
          if (!d) break;
          rt::OutcomeKind want = impasse_kind(s.impasse);
          bool ok = d->outcome == want;
          if (ok && !s.candidates.empty()) {
            std::vector<std::string> a, b;
            for (Index c : s.candidates) a.push_back(p.productions[c].name);
            for (std::uint32_t c : d->involved) b.emplace_back(agent.operator_name(c));
            std::sort(a.begin(), a.end());
            std::sort(b.begin(), b.end());
            ok = a == b;
          }
          if (!ok) {
            std::string cands;
            for (Index c : s.candidates) cands += (cands.empty() ? "" : " ") + p.productions[c].name;
            fail(s.loc, fmt::format("expected a {} impasse{}, got {}", rt::outcome_text(want),
                                    cands.empty() ? "" : " { " + cands + " }", describe(agent, *d)));
          }
          break;
        }
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace norm
