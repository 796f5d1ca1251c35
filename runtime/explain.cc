// Explanations: why an operator is (not) proposed, condition by condition,
// from the partial matches the network holds; and which preferences made
// the last winner win.
#include <algorithm>
#include <cctype>

#include "runtime/agent_impl.h"

namespace norm::rt {

std::string Agent::Impl::object_name(std::uint32_t id) const {
  if (id == 0) return "S1";
  if (id >= objects.size()) return "?" + std::to_string(id);
  const std::string& t = net->sym(net->types[objects[id].type].name);
  std::string out = t.empty() ? "O" : std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(t[0]))));
  return out + std::to_string(id);
}

std::string Agent::Impl::wme_text(const Wme& w) const {
  const Slot& s = net->slots[w.slot];
  std::string v = w.value.kind == VKind::Object ? object_name(static_cast<std::uint32_t>(w.value.integer))
                                                : net->format(w.value, s.dim);
  return "(" + object_name(w.id) + " ^" + net->sym(s.name) + " " + v + ")";
}

std::string Agent::working_memory() const {
  const Impl& m = *impl_;
  std::vector<const Wme*> all;
  for (std::uint32_t i = 0; i < m.rete.wme_capacity(); ++i)
    if (m.rete.wme(i).live) all.push_back(&m.rete.wme(i));
  std::sort(all.begin(), all.end(), [](const Wme* a, const Wme* b) { return a->timetag < b->timetag; });
  std::string out;
  for (const Wme* w : all) out += std::to_string(w->timetag) + ": " + m.wme_text(*w) + "\n";
  return out;
}

std::string Agent::why(std::string_view op_name) const {
  const Impl& m = *impl_;
  const Network& nw = *m.net;
  std::uint32_t pi = nw.find_production(op_name);
  if (pi == kNil) return "no operator, rule or preference condition named `" + std::string(op_name) + "`\n";
  const Production& p = nw.productions[pi];
  std::string out;
  std::uint32_t n = m.rete.token_count(p.node);
  out += "`" + std::string(op_name) + "` " +
         (n ? "matches (" + std::to_string(n) + (n == 1 ? " instance)" : " instances)") : "does not match") + "\n";
  bool failed = false;
  for (std::uint32_t c = p.first_cond; c < p.first_cond + p.n_conds; ++c) {
    const CondInfo& ci = nw.conds[c];
    std::uint32_t pass = m.rete.passing_count(ci.node);
    std::string line = "  " + std::to_string(c - p.first_cond + 1) + ". " + nw.sym(ci.text);
    if (failed) {
      out += line + "   (not reached)\n";
      continue;
    }
    out += line + "   " + std::to_string(pass) + (pass == 1 ? " match" : " matches");
    if (pass > 0) {
      // Show the element of the oldest partial match for positive conditions.
      const Node& nd = nw.nodes[ci.node];
      TokenId t = m.rete.oldest_token(ci.node);
      if (t != kNil && m.rete.token(t).wme != kNil && nd.kind != NodeKind::Negative && nd.kind != NodeKind::Ncc)
        out += "   e.g. " + m.wme_text(m.rete.wme(m.rete.token(t).wme));
      out += "\n";
      continue;
    }
    failed = true;
    out += "   <- the first condition that fails\n";
    const Node& nd = nw.nodes[ci.node];
    const Node* join = nd.kind == NodeKind::Negative ? &nd
                       : (nd.parent != kNil && nw.nodes[nd.parent].kind == NodeKind::Join) ? &nw.nodes[nd.parent]
                                                                                           : nullptr;
    if (nd.kind == NodeKind::Negative || nd.kind == NodeKind::Ncc) {
      out += "     it is negated, and what it excludes is in working memory\n";
      continue;
    }
    if (!join) continue;
    std::uint32_t slot = nw.alpha[join->amem].slot;
    std::uint32_t shown = 0;
    for (std::uint32_t i = 0; i < m.rete.wme_capacity() && shown < 8; ++i) {
      const Wme& w = m.rete.wme(i);
      if (!w.live || w.slot != slot) continue;
      ++shown;
      bool alpha = m.rete.alpha_passes(join->amem, w.value);
      out += "     " + m.wme_text(w) + (alpha ? "   passes the constant tests, does not join" : "   fails the test") + "\n";
    }
    if (shown == 0) out += "     no element has ^" + nw.sym(nw.slots[slot].name) + "\n";
  }
  return out;
}

std::string Agent::why_not(std::string_view op) const { return why(op); }

std::string Agent::preference_chain() const {
  const Impl& m = *impl_;
  const Network& nw = *m.net;
  const Decision& d = m.d;
  auto name = [&](std::uint32_t op) { return nw.sym(nw.productions[nw.operators[op]].name); };
  auto loc = [&](std::uint32_t l) { return l == kNil ? std::string() : "  (" + nw.sym(l) + ")"; };
  std::string out = "candidates:";
  for (std::uint32_t c : d.candidates) out += " " + name(c);
  out += "\noutcome: " + std::string(outcome_text(d.outcome));
  if (d.selected != kNoId) out += ", applied " + name(d.selected) + (d.by_policy ? " (by the impasse policy)" : "");
  out += "\n";
  auto is_cand = [&](std::uint32_t op) {
    return std::binary_search(d.candidates.begin(), d.candidates.end(), op);
  };
  for (std::uint32_t i = 0; i < nw.preferences.size(); ++i) {
    const Preference& p = nw.preferences[i];
    if (!is_cand(p.left) || (p.right != kNil && !is_cand(p.right)) || !m.decider.was_on(i)) continue;
    std::string text = name(p.left) + " " + pref_kind_text(p.kind);
    if (p.right != kNil) text += " " + name(p.right);
    if (p.kind == PrefKind::NumericIndifferent) text = name(p.left) + " = " + std::to_string(p.weight);
    out += "  prefer " + text + (p.when != kNil ? " (its `when` holds)" : "") + loc(p.loc) + "\n";
  }
  for (std::uint32_t a : d.candidates)
    for (std::uint32_t b : d.candidates)
      if (a != b && m.decider.tier_better(a, b)) {
        std::uint32_t ta = nw.productions[nw.operators[a]].tier, tb = nw.productions[nw.operators[b]].tier;
        out += "  " + name(a) + " > " + name(b) + " by tiers (" + nw.tiers[ta] + " > " + nw.tiers[tb] + ")\n";
      }
  return out;
}

}  // namespace norm::rt
