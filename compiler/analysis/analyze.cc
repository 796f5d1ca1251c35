// Enumerates the regions of working memory: a depth-first search that
// decides, operator by operator (then conditional preference by
// preference), "proposed here or not", keeping only satisfiable choices.
// The witness of a prefix is reused whenever it already agrees with the next
// choice, so most steps cost one concrete match instead of a search.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "compiler/analysis/analysis.h"
#include "compiler/analysis/formula.h"
#include "compiler/analysis/match.h"
#include "compiler/analysis/screen.h"

namespace norm {
namespace {

using analysis::NodeP;

// The attributes that some condition tests, by object type: a witness
// shows only these (the others cannot change what is proposed).
std::set<std::pair<Index, Index>> tested_attributes(const Program& p) {
  std::set<std::pair<Index, Index>> out;
  std::function<void(const std::vector<Condition>&)> walk = [&](const std::vector<Condition>& cs) {
    for (const Condition& c : cs) {
      walk(c.conjunction);
      for (const AttrCondition& ac : c.pattern.attrs) out.insert({c.pattern.type, ac.attr});
    }
  };
  for (const Production& pr : p.productions) walk(pr.conditions);
  return out;
}

}  // namespace

WitnessText::WitnessText(const Program& p) : p_(p), tested_(tested_attributes(p)) {}

std::string WitnessText::operator()(const WorkingMemory& wm) const {
  const Program& p = p_;
  const std::set<std::pair<Index, Index>>& tested = tested_;
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
  const ObjectType& st = p.types[kStateType];
  for (Index a = 0; a < st.attrs.size(); ++a) {
    if (!tested.count({kStateType, a}) || st.attrs[a].type.kind == TypeKind::Object) continue;
    if (st.attrs[a].origin == AttrOrigin::Derived) {
      for (const Value& v : wm.derived[a]) add(fmt::format("{}={}", st.attrs[a].name, p.format(v)));
      continue;
    }
    add(fmt::format("{}={}", st.attrs[a].name, wm.state[a] ? p.format(*wm.state[a]) : "(absent)"));
  }
  for (const Attribute& link : st.attrs) {
    if (link.type.kind != TypeKind::Object || !tested.count({kStateType, st.find(link.name)}))
      continue;
    const ObjectType& t = p.types[link.type.id];
    int n = 0;
    for (const WmObject& o : wm.objects) {
      if (o.type != link.type.id) continue;
      std::string part;
      for (Index a = 0; a < t.attrs.size(); ++a)
        if (tested.count({link.type.id, a}))
          part += fmt::format("{}{}={}", part.empty() ? "" : " ", t.attrs[a].name,
                              o.attrs[a] ? p.format(*o.attrs[a]) : "(absent)");
      if (link.multiple)
        out += fmt::format("{}{} {}: {}", out.empty() ? "" : ", ", t.name, ++n, part);
      else
        add(part);
    }
    if (link.multiple && n == 0) out += fmt::format("{}no {}", out.empty() ? "" : ", ", t.name);
  }
  return out.empty() ? "any working memory" : out;
}

namespace {

// What both searches share: the program lowered to formulas, the value
// domains, the preference table, and how an unknown is noted.
class Search {
 protected:
  Search(const Program& p, const AnalysisOptions& o, Analysis& out)
      : p_(p),
        opts_(o),
        out_(out),
        lower_(p),
        domains_(analysis::collect_domains(p)),
        table_(p),
        text_(p) {}

  void note(const std::string& why) {
    out_.exact = false;
    if (std::find(out_.unknowns.begin(), out_.unknowns.end(), why) == out_.unknowns.end())
      out_.unknowns.push_back(why);
  }

  const Program& p_;
  const AnalysisOptions& opts_;
  Analysis& out_;
  analysis::Lowering lower_;
  analysis::Domains domains_;
  PreferenceTable table_;
  WitnessText text_;
  analysis::SolveCache cache_;  // every search of this analysis shares its expansions
  long work_ = 0;
};

class Enumerator : Search {
 public:
  Enumerator(const Program& p, const AnalysisOptions& o, Analysis& out) : Search(p, o, out) {
    for (Index op : p.operators()) items_.push_back({op, true, kNone});
    for (std::size_t i = 0; i < p.preferences.size(); ++i)
      if (p.preferences[i].when != kNone)
        items_.push_back({p.preferences[i].when, false, static_cast<Index>(i)});
    for (const Item& it : items_) {
      positive_.push_back(lower_.instance(it.prod));
      negative_.push_back(analysis::negate(positive_.back()));
    }
  }

  void run() {
    work_ = opts_.max_work;
    analysis::SolveResult r = analysis::solve(p_, domains_, {}, opts_.max_objects, work_);
    if (!r.model) {
      note("the schema itself has no working memory");
      return;
    }
    std::vector<NodeP> chosen;
    std::vector<bool> in;
    dfs(0, chosen, in, *r.model);
    near_misses();
    out_.steps = opts_.max_work - work_;
    for (const std::string& u : lower_.unknowns) note(u);
  }

  // For each operator and each test of its positive patterns: is there a
  // gap (nothing proposed) where the operator lacks only that test?
  void near_misses() {
    if (work_ <= 0) return;
    bool has_gap = false;
    for (const Region& r : out_.regions) has_gap = has_gap || r.candidates.empty();
    if (!has_gap) return;
    std::vector<NodeP> none;
    for (std::size_t i = 0; i < items_.size(); ++i)
      if (items_[i].is_operator) none.push_back(negative_[i]);
    for (std::size_t i = 0; i < items_.size() && out_.near_misses.size() < 6; ++i) {
      if (!items_[i].is_operator) continue;
      const Production& pr = p_.productions[items_[i].prod];
      for (std::size_t c = 0; c < pr.conditions.size(); ++c) {
        if (pr.conditions[c].kind != Condition::Kind::Positive) continue;
        const Pattern& pat = pr.conditions[c].pattern;
        for (std::size_t a = 0; a < pat.attrs.size(); ++a)
          for (std::size_t t = 0; t < pat.attrs[a].tests.size(); ++t) {
            const ValueTest& vt = pat.attrs[a].tests[t];
            if (vt.binds) continue;
            variants_.push_back(std::make_unique<Production>(pr));
            Production& v = *variants_.back();
            auto& tests = v.conditions[c].pattern.attrs[a].tests;
            tests.erase(tests.begin() + static_cast<std::ptrdiff_t>(t));
            if (work_ <= 0) return;
            std::vector<NodeP> f = none;
            f.push_back(lower_.instance_of(v));
            // (No cache: each variant's formula is asked about once.)
            analysis::SolveResult r = analysis::solve(p_, domains_, f, opts_.max_objects, work_);
            if (!r.model || !proposed(p_, r.model->wm).empty()) continue;  // (checked concretely)
            const Attribute& attr = p_.types[pat.type].attrs[pat.attrs[a].attr];
            std::string test = vt.is_var
                                   ? fmt::format("{} <{}>{}", rel_text(vt.rel), pr.vars[vt.var].name,
                                                 p_.format_offset(pr.vars[vt.var].type, vt.offset))
                               : !vt.disjuncts.empty()
                                   ? std::string("<< ... >>")
                                   : fmt::format("{} {}", rel_text(vt.rel), p_.format(vt.value));
            out_.near_misses.push_back(fmt::format("{} (`{}` needs ^{} {})",
                                                   text_(r.model->wm), pr.name,
                                                   attr.name, test));
            if (out_.near_misses.size() >= 6) return;
          }
      }
    }
  }

 private:
  struct Item {
    Index prod;
    bool is_operator;
    Index preference;
  };

  void dfs(std::size_t i, std::vector<NodeP>& chosen, std::vector<bool>& in,
           const analysis::Model& witness) {
    if (out_.regions.size() >= opts_.max_regions || work_ <= 0) {
      note(
          fmt::format("the analysis stopped after {} regions, its budget of {} search steps spent "
                      "(a larger norm base needs --analysis-budget, or --no-analysis)",
                      out_.regions.size(), opts_.max_work));
      return;
    }
    if (i == items_.size()) {
      record(in, witness);
      return;
    }
    bool holds = matches(p_, items_[i].prod, witness.wm);
    for (bool choice : {true, false}) {
      chosen.push_back(choice ? positive_[i] : negative_[i]);
      in.push_back(choice);
      if (choice == holds) {
        dfs(i + 1, chosen, in, witness);
      } else if (choice && !compatible(i, in)) {
        // Some item already chosen can never hold together with this one.
      } else if (work_ <= 0) {
        note(fmt::format(
            "the analysis stopped after {} regions, its budget of {} search steps spent "
            "(a larger norm base needs --analysis-budget, or --no-analysis)",
            out_.regions.size(), opts_.max_work));
      } else {
        analysis::SolveResult r = analysis::solve(p_, domains_, chosen, opts_.max_objects, work_, &cache_);
        ++out_.searches;
        if (r.model)
          dfs(i + 1, chosen, in, *r.model);
        else if (r.capped)
          note(fmt::format("some combinations need more than {} objects of one input to decide",
                           opts_.max_objects));
      }
      chosen.pop_back();
      in.pop_back();
    }
  }

  // Whether item i can hold together with every item chosen true so far,
  // from a table of pairs filled on demand (a pair is one small search).
  bool compatible(std::size_t i, const std::vector<bool>& in) {
    // Alone first: an item that can never hold is refuted exactly here,
    // even where the full formula would be too hard to refute.
    auto solo = solo_.find(i);
    if (solo == solo_.end()) {
      analysis::SolveResult r =
          analysis::solve(p_, domains_, {positive_[i]}, opts_.max_objects, work_, &cache_);
      ++out_.searches;
      solo = solo_.emplace(i, r.model.has_value() || r.capped).first;
    }
    if (!solo->second) return false;
    for (std::size_t j = 0; j + 1 < in.size(); ++j) {
      if (!in[j]) continue;
      auto key = std::make_pair(std::min(i, j), std::max(i, j));
      auto it = pairs_.find(key);
      if (it == pairs_.end()) {
        analysis::SolveResult r =
            analysis::solve(p_, domains_, {positive_[i], positive_[j]}, opts_.max_objects, work_, &cache_);
        ++out_.searches;
        it = pairs_.emplace(key, r.model.has_value() || r.capped).first;
      }
      if (!it->second) return false;
    }
    return true;
  }

  void record(const std::vector<bool>& in, const analysis::Model& witness) {
    Region r;
    r.active.assign(p_.preferences.size(), true);
    for (std::size_t i = 0; i < items_.size(); ++i) {
      if (items_[i].is_operator && in[i]) r.candidates.push_back(items_[i].prod);
      if (!items_[i].is_operator) r.active[items_[i].preference] = in[i];
    }
    r.outcome = decide(p_, table_, r.candidates, r.active);
    r.witness = witness.wm;
    // The witness must be one: checked concretely, so a bug in the symbolic
    // search shows as an inexact analysis instead of a wrong answer.
    if (proposed(p_, r.witness) != r.candidates || active_preferences(p_, r.witness) != r.active)
      note(fmt::format("internal: a witness does not reproduce its region ({})", text_(r.witness)));
    out_.regions.push_back(std::move(r));
  }

  std::vector<Item> items_;
  std::vector<NodeP> positive_, negative_;
  std::vector<std::unique_ptr<Production>>
      variants_;  // near-miss variants, kept alive for their formulas
  std::map<std::pair<std::size_t, std::size_t>, bool> pairs_;
  std::map<std::size_t, bool> solo_;
};

// Large norm bases: instead of every region, the ones that targeted
// queries lead to. Each operator alone (unreachable ones are exact), each
// pair (so the matrix's X cells are exact), each unordered pair with every
// operator that beats either of them absent (a tie hunt), and a working
// memory where nothing is proposed. Every region is taken from its
// witness concretely, so what is reported is real; what is not found is
// not claimed absent (the analysis says it is not exact).
class PairwiseSearch : Search {
 public:
  PairwiseSearch(const Program& p, const AnalysisOptions& o, Analysis& out)
      : Search(p, o, out), ops_(p.operators()), screen_(p) {
    for (Index op : ops_) {
      positive_.push_back(lower_.instance(op));
      negative_.push_back(analysis::negate(positive_.back()));
    }
    out_.co.assign(ops_.size(), std::vector<bool>(ops_.size(), false));
    impasse_ = out_.co;
    index_.assign(p.productions.size(), kNoPosition);
    for (std::size_t i = 0; i < ops_.size(); ++i) index_[ops_[i]] = i;
    // beaten[i]: the operators with a preference over operator i, or one that wins alone
    beaten_.resize(ops_.size());
    related_.assign(ops_.size(), std::vector<bool>(ops_.size(), false));
    for (const PreferenceTable::Entry& e : table_.entries()) {
      bool unary = e.kind == Preference::Kind::Best || e.kind == Preference::Kind::Require;
      if (unary) {
        for (auto& b : beaten_) b.push_back(e.left);
        continue;
      }
      if (e.right == kNone || !is_operator(e.left) || !is_operator(e.right)) continue;
      std::size_t l = index_[e.left], r = index_[e.right];
      related_[l][r] = related_[r][l] = true;
      if (e.kind == Preference::Kind::Better) beaten_[r].push_back(e.left);
    }
  }

  void run() {
    work_ = opts_.max_work;
    collect_allowed();
    std::size_t n = ops_.size();
    std::vector<bool> reachable(n, false);
    for (std::size_t i = 0; i < n && alive(); ++i) {
      if (out_.co[i][i]) {
        reachable[i] = true;
        continue;
      }
      reachable[i] = query({positive_[i]});
    }
    for (std::size_t i = 0; i < n && alive(); ++i)
      for (std::size_t j = i + 1; j < n && alive(); ++j)
        if (reachable[i] && reachable[j] && !out_.co[i][j] && !disjoint(i, j))
          query({positive_[i], positive_[j]});
    // Tie hunts: a and b proposed, nothing that beats either of them.
    for (std::size_t i = 0; i < n && alive(); ++i)
      for (std::size_t j = i + 1; j < n && alive(); ++j) {
        if (!out_.co[i][j] || related_[i][j] || tie_seen(ops_[i], ops_[j])) continue;
        std::vector<NodeP> f = {positive_[i], positive_[j]};
        for (Index c : beaten_[i]) f.push_back(negative_[index_[c]]);
        for (Index c : beaten_[j]) f.push_back(negative_[index_[c]]);
        query(f);
      }
    if (alive()) query(negative_);  // a gap
    out_.pairs_exact = !cut_;
    out_.steps = opts_.max_work - work_;
    note(fmt::format(
        "a base of more than {} operators is analysed pairwise (each operator, each pair, each "
        "unordered pair with what beats them absent): every finding has a checked witness, and the "
        "matrix's X cells are exact, but sets of three or more are only seen where those queries "
        "lead, so nothing is claimed absent",
        opts_.pairwise_above));
    for (const std::string& u : lower_.unknowns) note(u);
  }

 private:
  bool alive() {
    if (work_ > 0) return true;
    cut_ = true;
    note(
        fmt::format("the analysis stopped after {} regions, its budget of {} search steps spent "
                    "(a larger norm base needs --analysis-budget, or --no-analysis)",
                    out_.regions.size(), opts_.max_work));
    return false;
  }

  // The enum and bool values each operator's positive conditions allow for
  // the attributes of single objects (the state, an input that is not
  // `multiple`): one value each in any working memory, so two operators
  // whose sets for one attribute do not meet are never proposed together.
  // A quick exact answer for most X cells, before any search.
  void collect_allowed() {
    allowed_.resize(ops_.size());
    std::vector<bool> single(p_.types.size(), false);
    single[kStateType] = true;
    for (const Attribute& a : p_.types[kStateType].attrs)
      if (a.type.kind == TypeKind::Object && !a.multiple) single[a.type.id] = true;
    for (std::size_t i = 0; i < ops_.size(); ++i)
      for (const Condition& c : p_.productions[ops_[i]].conditions) {
        if (c.kind != Condition::Kind::Positive || !single[c.pattern.type]) continue;
        for (const AttrCondition& ac : c.pattern.attrs) {
          const Attribute& attr = p_.types[c.pattern.type].attrs[ac.attr];
          bool small_enum =
              attr.type.kind == TypeKind::Enum && p_.enums[attr.type.id].values.size() <= 64;
          if (attr.origin != AttrOrigin::Input || !(small_enum || attr.type.kind == TypeKind::Bool))
            continue;
          auto bit = [](const Value& v) {
            return std::uint64_t{1} << static_cast<unsigned>(v.integer & 63);
          };
          std::uint64_t mask = ~std::uint64_t{0};
          for (const ValueTest& t : ac.tests) {
            if (t.is_var) continue;
            if (!t.disjuncts.empty()) {
              std::uint64_t any = 0;
              for (const Value& v : t.disjuncts) any |= bit(v);
              mask &= any;
            } else if (t.rel == Rel::Eq) {
              mask &= bit(t.value);
            } else if (t.rel == Rel::Ne) {
              mask &= ~bit(t.value);
            }
          }
          auto [it, fresh] = allowed_[i].emplace(std::make_pair(c.pattern.type, ac.attr), mask);
          if (!fresh) it->second &= mask;
        }
      }
  }
  bool disjoint(std::size_t i, std::size_t j) const {
    for (const auto& [key, mask] : allowed_[i]) {
      auto it = allowed_[j].find(key);
      if (it != allowed_[j].end() && (mask & it->second) == 0) return true;
    }
    return false;
  }

  // A tie (or conflict) region with both already found.
  bool tie_seen(Index a, Index b) const { return impasse_[index_[a]][index_[b]]; }
  bool is_operator(Index x) const { return x < index_.size() && index_[x] != kNoPosition; }

  // Solves; a model becomes a region (from its witness, concretely).
  bool query(const std::vector<NodeP>& f) {
    analysis::SolveResult r = analysis::solve(p_, domains_, f, opts_.max_objects, work_, &cache_);
    ++out_.searches;
    if (!r.model) {
      if (r.capped) {
        cut_ = true;
        note(fmt::format("some combinations need more than {} objects of one input to decide",
                         opts_.max_objects));
      }
      return false;
    }
    Region reg;
    reg.witness = std::move(r.model->wm);  // a copy cost an allocation per object and attribute
    reg.candidates = screen_.proposed(reg.witness);
    reg.active = screen_.active_preferences(reg.witness);
    if (!first_with_key(reg)) return true;
    reg.outcome = decide(p_, table_, reg.candidates, reg.active);
    for (Index a : reg.candidates)
      for (Index b : reg.candidates) out_.co[index_[a]][index_[b]] = true;
    for (Index a : reg.outcome.involved)
      for (Index b : reg.outcome.involved) impasse_[index_[a]][index_[b]] = true;
    out_.regions.push_back(std::move(reg));
    return true;
  }

  std::vector<Index> ops_;
  ProposalScreen screen_;  // the matcher's answer, most operators refused unmatched
  static constexpr std::size_t kNoPosition = static_cast<std::size_t>(-1);
  std::vector<std::size_t> index_;  // by production: its position in ops_
  std::vector<NodeP> positive_, negative_;
  std::vector<std::vector<Index>> beaten_;
  std::vector<std::vector<bool>> related_, impasse_;
  std::vector<std::map<std::pair<Index, Index>, std::uint64_t>> allowed_;
  // A region's key: its candidates, and which conditional preferences are
  // active (unconditional ones are active in every region).
  std::uint64_t key_hash(const Region& r) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t i : screen_.conditional()) h = (h ^ (r.active[i] ? 1u : 2u)) * 0x100000001b3ull;
    for (Index i : r.candidates) h = (h ^ i) * 0x100000001b3ull;
    h ^= h >> 33;  // the low bits pick the slot: mix the high ones in
    h *= 0xff51afd7ed558ccdull;
    return h ^ (h >> 33);
  }
  bool same_key(const Region& a, const Region& b) const {
    if (a.candidates != b.candidates) return false;
    for (std::size_t i : screen_.conditional())
      if (a.active[i] != b.active[i]) return false;
    return true;
  }
  // Whether no region found so far has r's key; if none has, r's place
  // (the next region) is kept under it. The regions found are the set: an
  // open-addressing table of their numbers (a base of 800 operators finds
  // 55,000; a node-based set of copied keys spent a tenth of the analysis
  // there in allocation, division and cache misses).
  bool first_with_key(const Region& r) {
    if (2 * (seen_count_ + 1) > seen_.size()) grow_seen();
    const std::size_t mask = seen_.size() - 1;
    for (std::size_t at = key_hash(r) & mask;; at = (at + 1) & mask) {
      if (seen_[at] == 0) {
        seen_[at] = static_cast<std::uint32_t>(out_.regions.size() + 1);
        ++seen_count_;
        return true;
      }
      if (same_key(out_.regions[seen_[at] - 1], r)) return false;
    }
  }
  void grow_seen() {
    std::vector<std::uint32_t> old = std::move(seen_);
    seen_.assign(std::max<std::size_t>(1024, 2 * old.size()), 0);
    const std::size_t mask = seen_.size() - 1;
    for (std::uint32_t x : old) {
      if (x == 0) continue;
      std::size_t at = key_hash(out_.regions[x - 1]) & mask;
      while (seen_[at] != 0) at = (at + 1) & mask;
      seen_[at] = x;
    }
  }
  std::vector<std::uint32_t> seen_;  // region number + 1, 0 empty; a power of two long
  std::size_t seen_count_ = 0;
  bool cut_ = false;  // a query was cut short: the pairs are not all decided
};

}  // namespace

Analysis analyze(const Program& p, const AnalysisOptions& opts) {
  Analysis out;
  out.operators = p.operators();
  std::size_t n = out.operators.size();
  const long chatter_budget = 200000;  // its own: a lint, not part of the regions' search
  long chatter_work = chatter_budget;
  out.chatter = find_chatter(p, chatter_work);
  out.chatter_steps = chatter_budget - chatter_work;
  if (n > opts.pairwise_above) {
    out.pairwise = true;
    PairwiseSearch(p, opts, out).run();
    return out;
  }
  Enumerator(p, opts, out).run();
  out.co.assign(n, std::vector<bool>(n, false));
  for (const Region& r : out.regions)
    for (Index a : r.candidates)
      for (Index b : r.candidates) {
        auto ia = std::find(out.operators.begin(), out.operators.end(), a) - out.operators.begin();
        auto ib = std::find(out.operators.begin(), out.operators.end(), b) - out.operators.begin();
        out.co[static_cast<std::size_t>(ia)][static_cast<std::size_t>(ib)] = true;
      }
  return out;
}

}  // namespace norm
