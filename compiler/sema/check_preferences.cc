// Pass 4: preferences (with their `when` conditions) and impasse policies.
#include <fmt/format.h>

#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {
namespace {

// The operator a preference names, or kNone (reported).
Index find_operator(Context& cx, const ast::Name& name) {
  const Program& p = cx.program;
  Index i = find_production(cx, name.text, Production::Kind::Operator);
  if (i != kNone) return i;
  if (find_production(cx, name.text, Production::Kind::Rule) != kNone) {
    cx.diags.error("unknown-operator", name.loc,
                   fmt::format("`{}` is a rule, not an operator: preferences order operators",
                               name.text));
    return kNone;
  }
  std::vector<std::string> ops;
  for (Index o : p.operators()) ops.push_back(p.productions[o].name);
  cx.diags.error("unknown-operator", name.loc,
                 fmt::format("unknown operator `{}`{}", name.text, did_you_mean(name.text, ops)));
  return kNone;
}

void check_policy(Context& cx, const ast::Policy& pol, std::map<std::string, Loc>& seen) {
  Policies& ps = cx.program.policies;
  const std::string& sit = pol.situation.text;
  if (sit != "tie" && sit != "conflict" && sit != "none") {
    cx.diags.error("unknown-policy", pol.situation.loc,
                   fmt::format("unknown impasse `{}` (policies are for tie, conflict and none){}", sit,
                               did_you_mean(sit, {"tie", "conflict", "none"})));
    return;
  }
  auto [it, fresh] = seen.try_emplace(sit, pol.loc);
  if (!fresh) {
    Diagnostic& d = cx.diags.error("duplicate-policy", pol.loc,
                                   fmt::format("the policy for `{}` is set twice", sit));
    d.notes.push_back({it->second, "first set here"});
    return;
  }
  const std::string& ch = pol.choice.text;
  auto bad = [&](std::vector<std::string> allowed) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    cx.diags.error("unknown-policy", pol.choice.loc,
                   fmt::format("`on {}` takes {}, not `{}`{}", sit, list, ch, did_you_mean(ch, allowed)));
  };
  if (sit == "tie") {
    ps.tie_loc = pol.loc;
    if (ch == "keep-previous") ps.tie = Policies::Tie::KeepPrevious;
    else if (ch == "first") ps.tie = Policies::Tie::First;
    else if (ch == "error") ps.tie = Policies::Tie::Error;
    else bad({"keep-previous", "first", "error"});
  } else if (sit == "conflict") {
    ps.conflict_loc = pol.loc;
    if (ch == "keep-previous") ps.conflict = Policies::Conflict::KeepPrevious;
    else if (ch == "error") ps.conflict = Policies::Conflict::Error;
    else bad({"keep-previous", "error"});
  } else {
    ps.none_loc = pol.loc;
    ps.none_declared = true;
    if (ch == "keep-previous") {
      ps.none_keep_previous = true;
    } else if (auto b = cx.behaviors.find(ch); b != cx.behaviors.end()) {
      ps.none_behavior = b->second.index;
    } else {
      std::vector<std::string> allowed = Context::keys(cx.behaviors);
      allowed.push_back("keep-previous");
      cx.diags.error("unknown-behavior", pol.choice.loc,
                     fmt::format("`on none` takes a behavior or keep-previous, not `{}`{}", ch,
                                 did_you_mean(ch, allowed)));
    }
  }
}

}  // namespace

void check_preferences(Context& cx) {
  Program& p = cx.program;
  cx.each<ast::Preference>([&](const ast::Preference& src) {
    Preference pref;
    pref.loc = src.loc;
    pref.left = find_operator(cx, src.left);
    bool ok = pref.left != kNone;
    switch (src.kind) {
      case ast::Preference::Kind::Better:
      case ast::Preference::Kind::Worse:
      case ast::Preference::Kind::Indifferent: {
        pref.kind = src.kind == ast::Preference::Kind::Indifferent ? Preference::Kind::Indifferent
                                                                   : Preference::Kind::Better;
        pref.right = find_operator(cx, src.right);
        ok = ok && pref.right != kNone;
        if (src.kind == ast::Preference::Kind::Worse) std::swap(pref.left, pref.right);
        if (ok && pref.left == pref.right) {
          cx.diags.error("self-preference", src.loc,
                         fmt::format("`{}` is compared with itself", src.left.text));
          ok = false;
        }
        break;
      }
      case ast::Preference::Kind::NumericIndifferent: {
        pref.kind = Preference::Kind::NumericIndifferent;
        if (!src.weight.unit.empty()) {
          cx.diags.error("unit-mismatch", src.weight.loc,
                         fmt::format("a numeric indifference is a plain number, not `{} {}`",
                                     src.weight.number_text, src.weight.unit));
          ok = false;
        }
        pref.weight = src.weight.number;
        break;
      }
      case ast::Preference::Kind::Unary: {
        static const std::vector<std::string> kinds = {"best", "worst", "reject", "require",
                                                       "prohibit"};
        const std::string& u = src.unary.text;
        if (u == "best") pref.kind = Preference::Kind::Best;
        else if (u == "worst") pref.kind = Preference::Kind::Worst;
        else if (u == "reject") pref.kind = Preference::Kind::Reject;
        else if (u == "require") pref.kind = Preference::Kind::Require;
        else if (u == "prohibit") pref.kind = Preference::Kind::Prohibit;
        else {
          cx.diags.error("unknown-preference", src.unary.loc,
                         fmt::format("unknown preference `{}` (expected >, <, =, best, worst, "
                                     "reject, require or prohibit){}",
                                     u, did_you_mean(u, kinds)));
          ok = false;
        }
        break;
      }
    }
    if (!src.when.empty()) {
      std::string name = fmt::format("prefer@{}:{}", src.loc.line, src.loc.col);
      Production cond = check_conditions(cx, Production::Kind::PreferenceCondition, name, src.when,
                                         src.loc);
      pref.when = static_cast<Index>(p.productions.size());
      p.productions.push_back(std::move(cond));
    }
    if (ok) p.preferences.push_back(pref);
  });
  std::map<std::string, Loc> seen;
  cx.each<ast::Policy>([&](const ast::Policy& pol) { check_policy(cx, pol, seen); });
}

}  // namespace norm::sema
