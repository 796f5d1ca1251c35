// Diagnostics from the analysis: what the decision procedure would do in
// each region, turned into findings an author can act on, each with a
// witness working memory.
#include "compiler/analysis/findings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace norm {
namespace {

std::string names(const Program& p, const std::vector<Index>& ops) {
  std::string out;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    if (i) out += i + 1 == ops.size() ? " and " : ", ";
    out += "`" + p.productions[ops[i]].name + "`";
  }
  return out;
}

bool same_actions(const Production& a, const Production& b) {
  if (a.actions.size() != b.actions.size()) return false;
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    const Action &x = a.actions[i], &y = b.actions[i];
    if (x.kind != y.kind || x.target != y.target || x.is_var != y.is_var || (!x.is_var && !(x.value == y.value)))
      return false;
  }
  return true;
}

// The value an operator sets for an output, if it sets it to a constant.
std::optional<Value> sets(const Program& p, Index op, Index output) {
  std::optional<Value> v;
  for (const Action& a : p.productions[op].actions)
    if (a.kind == Action::Kind::SetOutput && a.target == output && !a.is_var) v = a.value;
  if (!v && output < p.outputs.size()) v = p.outputs[output].default_value;
  return v;
}

// A preference to paste for two operators that tie: the one that drives
// more slowly wins (the thesis's principle: slower is the socially safer
// choice); operators that do the same thing are indifferent.
std::string suggestion(const Program& p, Index a, Index b) {
  const std::string &na = p.productions[a].name, &nb = p.productions[b].name;
  if (same_actions(p.productions[a], p.productions[b])) return fmt::format("prefer {} = {}", na, nb);
  Index speed = p.find_output("max-speed");
  if (speed != kNone) {
    auto va = sets(p, a, speed), vb = sets(p, b, speed);
    if (va && vb && va->kind == TypeKind::Real && va->real != vb->real)
      return va->real < vb->real ? fmt::format("prefer {} > {}    # the slower one wins", na, nb)
                                 : fmt::format("prefer {} > {}    # the slower one wins", nb, na);
  }
  return fmt::format("prefer {} > {}    # or the other way round", na, nb);
}

// What the decision procedure does in a region, in words.
std::string decision_text(const Program& p, const Outcome& o) {
  switch (o.kind) {
    case Outcome::Kind::Selected: return fmt::format("`{}` is selected", p.productions[o.winners[0]].name);
    case Outcome::Kind::Indifferent: return fmt::format("{} are indifferent", names(p, o.winners));
    case Outcome::Kind::Conflict: return "a conflict impasse";
    case Outcome::Kind::Tie: return fmt::format("a tie impasse among {}", names(p, o.involved));
    case Outcome::Kind::ConstraintFailure: return "a constraint failure";
    case Outcome::Kind::None: return "nothing is selected";
  }
  return "?";
}

// A contradiction among operators proposed together: the operators, what
// kind, the first region it shows in (one whose decision is a conflict
// impasse when there is one: the worst case first).
struct Contradiction {
  std::vector<Index> ops;
  bool cycle = true;  // a better-cycle; false: `=` together with `>`
  const Region* region = nullptr;
};

// Every better-cycle (as the strongly connected sets of the active better
// relation among a region's candidates, rejected ones included: the
// preferences contradict each other whatever removes whom) and every pair
// with both `=` and `>` active.
std::vector<Contradiction> contradictions(const Analysis& a, const PreferenceTable& table) {
  std::map<std::pair<bool, std::vector<Index>>, Contradiction> found;
  auto add = [&](std::vector<Index> ops, bool cycle, const Region& r) {
    auto [it, fresh] = found.try_emplace({cycle, ops}, Contradiction{ops, cycle, &r});
    if (!fresh && it->second.region->outcome.kind != Outcome::Kind::Conflict &&
        r.outcome.kind == Outcome::Kind::Conflict)
      it->second.region = &r;
  };
  for (const Region& r : a.regions) {
    const std::vector<Index>& c = r.candidates;
    const std::size_t n = c.size();
    auto on = [&](const PreferenceTable::Entry& e) {
      return e.source == kNone || e.source >= r.active.size() || r.active[e.source];
    };
    auto pos = [&](Index op) {
      return static_cast<std::size_t>(std::find(c.begin(), c.end(), op) - c.begin());
    };
    std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false)), eq = reach;
    // (Only the entries whose left operator is a candidate can matter.)
    for (Index left : c)
      for (std::size_t k : table.by_left(left)) {
        const auto& e = table.entries()[k];
        if (e.right == kNone || e.left == e.right || !on(e)) continue;
        std::size_t i = pos(e.left), j = pos(e.right);
        if (i == n || j == n) continue;
        if (e.kind == Preference::Kind::Better) reach[i][j] = true;
        if (e.kind == Preference::Kind::Indifferent) eq[i][j] = eq[j][i] = true;
      }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (eq[i][j] && i < j && (reach[i][j] || reach[j][i])) add({c[i], c[j]}, false, r);
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if (reach[i][k])
          for (std::size_t j = 0; j < n; ++j) reach[i][j] = reach[i][j] || reach[k][j];
    std::vector<bool> done(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (done[i] || !reach[i][i]) continue;
      std::vector<Index> scc;
      for (std::size_t j = 0; j < n; ++j)
        if (j == i || (reach[i][j] && reach[j][i])) scc.push_back(c[j]), done[j] = true;
      add(scc, true, r);
    }
  }
  std::vector<Contradiction> out;
  for (auto& [k, v] : found) out.push_back(v);
  return out;
}

// Better-cycles and `=` with `>`: authoring errors whatever the decision
// procedure then selects (LANGUAGE.md section 7), each with its witness.
void report_contradictions(const Program& p, const Analysis& a, const PreferenceTable& table,
                           const WitnessText& text, DiagnosticBag& diags) {
  for (const Contradiction& c : contradictions(a, table)) {
    const Region& r = *c.region;
    std::vector<Loc> prefs;
    for (const auto& e : table.entries()) {
      bool in = e.source != kNone && std::count(c.ops.begin(), c.ops.end(), e.left) &&
                std::count(c.ops.begin(), c.ops.end(), e.right);
      bool kind = e.kind == Preference::Kind::Better || (!c.cycle && e.kind == Preference::Kind::Indifferent);
      if (in && kind && (e.source >= r.active.size() || r.active[e.source]))
        prefs.push_back(p.preferences[e.source].loc);
    }
    Loc loc = prefs.empty() ? p.productions[c.ops[0]].loc : prefs[0];
    std::string what = c.cycle ? fmt::format("form a better-cycle among {}", names(p, c.ops))
                               : fmt::format("make {} both indifferent and ordered", names(p, c.ops));
    Diagnostic& d = diags.warning(
        "conflict", loc,
        fmt::format("preferences contradict each other: they {} when proposed together (there {}): {}",
                    what, decision_text(p, r.outcome), text(r.witness)));
    for (std::size_t i = 1; i < prefs.size(); ++i) d.notes.push_back({prefs[i], "this preference takes part"});
  }
}

}  // namespace

namespace {

// A band of a tenth of the boundary (at least 0.1 of its unit), as the fix's suggestion.
Value band_of(const Value& k) {
  Value b = k;
  if (k.kind == TypeKind::Int) b.integer = std::max<std::int64_t>(1, std::llabs(k.integer) / 10);
  else b.real = std::max(0.1, std::fabs(k.real) / 10);
  return b;
}

void report_chatter(const Program& p, const Analysis& a, DiagnosticBag& diags) {
  for (const Chatter& c : a.chatter) {
    const std::string& up = p.productions[c.above].name;
    const std::string& down = p.productions[c.below].name;
    const std::string& attr = p.types[c.type].attrs[c.attr].name;
    const std::string& out = p.outputs[c.output].name;
    std::string k = p.format(c.boundary), band = p.format(band_of(c.boundary));
    Diagnostic& d = diags.warning(
        "chatter", c.above_loc,
        fmt::format("`{}` (above) and `{}` (below) switch at ^{} {} with no hysteresis band and no "
                    "dwell time: a reading that wavers around {} changes ^{} at every crossing",
                    up, down, attr, k, k, out));
    d.notes.push_back({c.below_loc, fmt::format("`{}`'s side of the boundary", down)});
    d.fixit = fmt::format(
        "a band: enter `{}` above {} + {}, and keep it down to {} - {} while (state ^previous {}) "
        "(a derived attribute with two rules does both; docs/language.md, section 5b)",
        up, k, band, k, band, up);
  }
}

}  // namespace

namespace {

// What claims that something never happens: only an exact analysis (every
// region found) may say so; the pairwise mode, when no query was cut short,
// knows exactly which operators and pairs can be proposed (unreachable
// operators, preferences on X cells), not more.
void report_absences(const Program& p, const Analysis& a, DiagnosticBag& diags) {
  auto op_loc = [&](Index op) { return p.productions[op].loc; };
  const bool full = a.exact, pairs = a.exact || (a.pairwise && a.pairs_exact);
  if (!pairs) return;

  // Unreachable and dead operators, from one pass over the regions.
  std::vector<bool> is_proposed(p.productions.size(), false), does_win(p.productions.size(), false);
  for (const Region& r : a.regions) {
    for (Index op : r.candidates) is_proposed[op] = true;
    // An impasse an operator takes part in is reported already; a missing
    // preference there may well make it win.
    for (Index op : r.outcome.involved)
      if (std::count(r.candidates.begin(), r.candidates.end(), op)) does_win[op] = true;
    if (r.outcome.kind == Outcome::Kind::Selected || r.outcome.kind == Outcome::Kind::Indifferent)
      for (Index op : r.outcome.winners)
        if (std::count(r.candidates.begin(), r.candidates.end(), op)) does_win[op] = true;
  }
  for (std::size_t i = 0; i < a.operators.size(); ++i) {
    Index op = a.operators[i];
    const bool proposed = is_proposed[op], wins = does_win[op];
    if (!proposed)
      diags.warning("unreachable", op_loc(op),
                    fmt::format("operator `{}` is never proposed: its conditions cannot hold together",
                                p.productions[op].name));
    else if (full && !wins)
      diags.warning("dead", op_loc(op),
                    fmt::format("operator `{}` is never selected: wherever it is proposed, another "
                                "operator wins or an impasse occurs",
                                p.productions[op].name));
  }

  // Subsumed operators: same actions, and never proposed without the other.
  for (Index x : a.operators)
    for (Index y : a.operators) {
      if (!full || x == y || !same_actions(p.productions[x], p.productions[y])) continue;
      bool seen = false, always = true;
      for (const Region& r : a.regions) {
        bool hx = std::count(r.candidates.begin(), r.candidates.end(), x) > 0;
        bool hy = std::count(r.candidates.begin(), r.candidates.end(), y) > 0;
        seen = seen || hx;
        if (hx && !hy) always = false;
      }
      if (seen && always && (x > y || [&] {
            for (const Region& r : a.regions)
              if (std::count(r.candidates.begin(), r.candidates.end(), y) &&
                  !std::count(r.candidates.begin(), r.candidates.end(), x))
                return true;
            return false;
          }()))
        diags.warning("redundant", op_loc(x),
                      fmt::format("operator `{}` is subsumed by `{}`: it does the same and is never "
                                  "proposed without it",
                                  p.productions[x].name, p.productions[y].name));
    }

  // Redundant preferences: between operators never proposed together, or
  // said twice.
  auto pos = [&](Index op) {
    return static_cast<std::size_t>(std::find(a.operators.begin(), a.operators.end(), op) -
                                    a.operators.begin());
  };
  std::map<std::tuple<int, Index, Index>, Loc> seen;
  for (const Preference& pf : p.preferences) {
    if (pf.right == kNone) continue;
    if (!a.co[pos(pf.left)][pos(pf.right)]) {
      diags.warning("redundant", pf.loc,
                    fmt::format("`{}` and `{}` are never proposed together, so this preference never "
                                "applies (an X cell)",
                                p.productions[pf.left].name, p.productions[pf.right].name));
      continue;
    }
    if (pf.when != kNone) continue;
    Index l = pf.left, r = pf.right;
    if (pf.kind == Preference::Kind::Indifferent && l > r) std::swap(l, r);
    auto [it, fresh] = seen.try_emplace({static_cast<int>(pf.kind), l, r}, pf.loc);
    if (!fresh) {
      Diagnostic& d = diags.warning("redundant", pf.loc, "this preference is stated twice");
      d.notes.push_back({it->second, "first stated here"});
    }
  }
}

}  // namespace

namespace {

// Constraint failures and ties that can happen, each with its witness.
void report_impasses(const Program& p, const Analysis& a, const PreferenceTable& table,
                     const WitnessText& text, DiagnosticBag& diags) {
  auto op_loc = [&](Index op) { return p.productions[op].loc; };
  auto note_ops = [&](Diagnostic& d, const std::vector<Index>& ops) {
    for (Index o : ops) d.notes.push_back({op_loc(o), fmt::format("`{}` is declared here", p.productions[o].name)});
  };
  // Constraint failures and ties, once per set of operators involved; ties only for
  // the smallest sets (a bigger set that contains a tying pair adds nothing).
  std::set<std::vector<Index>> ties, failures;
  for (const Region& r : a.regions) {
    if (r.outcome.kind == Outcome::Kind::Tie) ties.insert(r.outcome.involved);
    if (r.outcome.kind == Outcome::Kind::ConstraintFailure) failures.insert(r.outcome.involved);
  }
  // The first region's witness for each impasse (a large base has thousands).
  std::map<std::pair<Outcome::Kind, std::vector<Index>>, const Region*> first_witness;
  for (const Region& r : a.regions)
    first_witness.emplace(std::make_pair(r.outcome.kind, r.outcome.involved), &r);
  auto witness_of = [&](Outcome::Kind k, const std::vector<Index>& involved) {
    auto it = first_witness.find({k, involved});
    return it == first_witness.end() ? std::string{} : text(it->second->witness);
  };
  // Pairs a binary preference relates, either way round.
  std::set<std::pair<Index, Index>> related_pairs;
  for (const auto& e : table.entries())
    if (e.kind == Preference::Kind::Better || e.kind == Preference::Kind::Indifferent)
      related_pairs.insert({std::min(e.left, e.right), std::max(e.left, e.right)});
  for (const auto& set : failures) {
    Diagnostic& d = diags.warning(
        "conflict", op_loc(set[0]),
        set.size() > 1
            ? fmt::format("{} are all required and proposed together (a constraint failure) when: {}",
                          names(p, set), witness_of(Outcome::Kind::ConstraintFailure, set))
            : fmt::format("{} is required and prohibited (a constraint failure) when: {}",
                          names(p, set), witness_of(Outcome::Kind::ConstraintFailure, set)));
    note_ops(d, {set.begin() + 1, set.end()});
  }
  // Only the smallest tying sets: a set is left out when a smaller one
  // inside it ties too (pairs, the usual case, are always kept). A set
  // inside another starts with one of its members, so the ties are looked
  // up by their first member (a large base has thousands of them).
  std::map<Index, std::vector<const std::vector<Index>*>> ties_by_first;
  for (const auto& set : ties) ties_by_first[set[0]].push_back(&set);
  for (const auto& set : ties) {
    bool minimal = true;
    for (std::size_t k = 0; set.size() >= 3 && k < set.size() && minimal; ++k) {
      auto it = ties_by_first.find(set[k]);
      if (it == ties_by_first.end()) continue;
      for (const std::vector<Index>* other : it->second)
        if (other->size() < set.size() &&
            std::includes(set.begin(), set.end(), other->begin(), other->end())) {
          minimal = false;
          break;
        }
    }
    if (!minimal) continue;
    Diagnostic& d = diags.warning(
        "missing", op_loc(set[0]),
        fmt::format("no preference decides between {} (a tie impasse) when: {}", names(p, set),
                    witness_of(Outcome::Kind::Tie, set)));
    note_ops(d, {set.begin() + 1, set.end()});
    // A fix for each pair nothing orders.
    std::string fix;
    for (std::size_t i = 0; i < set.size(); ++i)
      for (std::size_t j = i + 1; j < set.size(); ++j) {
        bool related =
            related_pairs.count({std::min(set[i], set[j]), std::max(set[i], set[j])}) > 0;
        if (!related) fix += (fix.empty() ? "" : "\n       ") + suggestion(p, set[i], set[j]);
      }
    if (fix.empty() && set.size() > 2)
      fix = fmt::format("prefer {} > {}    # `=` is binary: {} candidates are not all indifferent",
                        p.productions[set[0]].name, p.productions[set[1]].name, set.size());
    d.fixit = fix;
  }
}

}  // namespace

void report_findings(const Program& p, const Analysis& a, DiagnosticBag& diags) {
  if (a.operators.empty()) return;  // a module of declarations only: nothing to decide
  PreferenceTable table(p);
  const WitnessText text(p);
  auto op_loc = [&](Index op) { return p.productions[op].loc; };

  if (!a.exact)
    for (const std::string& u : a.unknowns)
      diags.warning("analysis-unknown", Loc{}, fmt::format("the preference analysis is not exact: {}", u));

  report_contradictions(p, a, table, text, diags);
  report_chatter(p, a, diags);
  report_impasses(p, a, table, text, diags);

  // Gaps: regions where nothing is proposed (or everything is rejected).
  if (!p.policies.none_declared) {
    const Region* first = nullptr;
    const Region* all_rejected = nullptr;
    for (const Region& r : a.regions)
      if (r.outcome.kind == Outcome::Kind::None) {
        if (r.candidates.empty() && !first) first = &r;
        if (!r.candidates.empty() && !all_rejected) all_rejected = &r;
      }
    if (all_rejected) {
      Diagnostic& d = diags.warning(
          "gap", op_loc(all_rejected->candidates[0]),
          fmt::format("every proposed operator ({}) is rejected or prohibited when: {}",
                      names(p, all_rejected->candidates), text(all_rejected->witness)));
      d.fixit = p.behaviors.empty() ? "on none keep-previous"
                                    : fmt::format("on none {}", p.behaviors[0].name);
    }
    if (first) {
      Loc loc = op_loc(p.operators()[0]);
      Diagnostic& d = diags.warning(
          "gap", loc,
          fmt::format("no operator is proposed when: {}", text(first->witness)));
      // A few more, different, witnesses: boundaries (4 m exactly) and
      // interactions nothing handles show up here.
      for (const std::string& miss : a.near_misses) d.notes.push_back({Loc{}, "also when: " + miss});
      d.fixit = p.behaviors.empty() ? "on none keep-previous"
                                    : fmt::format("on none {}", p.behaviors[0].name);
    }
  }

  // Explicit preferences that override the tier order.
  for (const auto& [x, y] : table.overridden()) {
    for (const Preference& pf : p.preferences)
      if ((pf.left == x && pf.right == y) || (pf.left == y && pf.right == x)) {
        diags.report(Severity::Note, "tier-override", pf.loc,
                     fmt::format("this preference overrides the tier order between `{}` and `{}`",
                                 p.productions[x].name, p.productions[y].name));
        break;
      }
  }

  report_absences(p, a, diags);
}

}  // namespace norm
