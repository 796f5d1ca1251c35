#include "runtime/dump.h"

#include <fmt/format.h>

#include <cmath>

namespace norm::rt {
namespace {

const char* rel_text(Rel r) {
  static const char* t[] = {"=", "<>", "<", "<=", ">", ">=", "<=>"};
  return t[static_cast<int>(r)];
}

std::string slot_name(const Network& n, std::uint32_t s) {
  const Slot& sl = n.slots[s];
  return (sl.type == 0 ? std::string("state") : n.sym(n.types[sl.type].name)) + "." + n.sym(sl.name);
}

std::string alpha_text(const Network& n, std::uint32_t a) {
  const AlphaMem& am = n.alpha[a];
  std::string out = slot_name(n, am.slot);
  const Slot& sl = n.slots[am.slot];
  for (std::uint32_t t = am.first_test; t < am.first_test + am.n_tests; ++t) {
    const ConstTest& ct = n.const_tests[t];
    if (ct.count == 1) {
      out += fmt::format(" {} {}", rel_text(ct.rel), n.format(n.values[ct.first], sl.dim));
    } else {
      out += " <<";
      for (std::uint32_t k = ct.first; k < ct.first + ct.count; ++k) out += " " + n.format(n.values[k], sl.dim);
      out += " >>";
    }
  }
  return out;
}

std::string tests_text(const Network& n, const Node& nd) {
  std::string out;
  for (std::uint32_t t = nd.first_test; t < nd.first_test + nd.n_tests; ++t) {
    const JoinTest& jt = n.join_tests[t];
    auto f = [](Field x) { return x == Field::Id ? "id" : "value"; };
    std::string other = jt.levels_up == kSelf ? std::string("self.value")
                                              : fmt::format("t-{}.{}", jt.levels_up, f(jt.other));
    if (jt.offset != 0) other += fmt::format(" {} {:g}", jt.offset < 0 ? "-" : "+", std::fabs(jt.offset));
    out += fmt::format("{}{} {} {}", out.empty() ? "" : ", ", f(jt.field), rel_text(jt.rel), other);
  }
  return out;
}

// How many productions sit below each node.
std::vector<std::uint32_t> users(const Network& n) {
  std::vector<std::uint32_t> u(n.nodes.size(), 0);
  for (std::size_t i = n.nodes.size(); i-- > 0;) {
    if (n.nodes[i].kind == NodeKind::Production) u[i] = 1;
    if (n.nodes[i].kind == NodeKind::NccPartner) u[i] = 0;  // counted through its NCC node
    if (n.nodes[i].kind == NodeKind::Ncc) u[n.nodes[i].partner] = 0;
    if (n.nodes[i].parent != kNil) u[n.nodes[i].parent] += u[i];
  }
  // An NCC's subnetwork serves the productions below the NCC node.
  for (std::size_t i = 0; i < n.nodes.size(); ++i)
    if (n.nodes[i].kind == NodeKind::Ncc)
      for (std::uint32_t p = n.nodes[n.nodes[i].partner].parent; p != n.nodes[i].parent && p != kNil; p = n.nodes[p].parent)
        u[p] += u[i];
  return u;
}

std::string node_label(const Network& n, std::uint32_t i) {
  const Node& nd = n.nodes[i];
  switch (nd.kind) {
    case NodeKind::Root: return "root";
    case NodeKind::Join: {
      std::string t = tests_text(n, nd);
      return fmt::format("join a{}{}", nd.amem, t.empty() ? "" : " [" + t + "]");
    }
    case NodeKind::Memory: return "memory";
    case NodeKind::Negative: {
      std::string t = tests_text(n, nd);
      return fmt::format("negative a{}{}", nd.amem, t.empty() ? "" : " [" + t + "]");
    }
    case NodeKind::Ncc: return fmt::format("ncc (partner n{})", nd.partner);
    case NodeKind::NccPartner: return fmt::format("ncc-partner of n{} ({} levels)", nd.partner, nd.conjuncts);
    case NodeKind::Production: {
      const Production& p = n.productions[nd.production];
      const char* k = p.kind == ProdKind::Operator ? "operator" : p.kind == ProdKind::Rule ? "rule" : "when";
      return fmt::format("{} {}", k, n.sym(p.name));
    }
  }
  return "?";
}

}  // namespace

NetworkStats stats(const Network& n) {
  NetworkStats s;
  s.alpha = n.alpha.size();
  s.nodes = n.nodes.size();
  s.productions = n.productions.size();
  std::vector<std::uint32_t> u = users(n);
  for (std::size_t i = 0; i < n.nodes.size(); ++i) {
    if (n.nodes[i].kind == NodeKind::Join) ++s.joins;
    if (i > 0 && u[i] > 1) ++s.shared;
  }
  return s;
}

std::string dump_text(const Network& n) {
  NetworkStats st = stats(n);
  std::string out = fmt::format(
      "network {}: {} alpha memories, {} nodes ({} joins), {} nodes shared by several productions, {} productions\n",
      n.module.empty() ? "(unnamed)" : n.module, st.alpha, st.nodes, st.joins, st.shared, st.productions);
  out += "alpha memories:\n";
  std::vector<std::uint32_t> amem_users(n.alpha.size(), 0);
  for (const Node& nd : n.nodes)
    if (nd.amem != kNil && (nd.kind == NodeKind::Join || nd.kind == NodeKind::Negative)) ++amem_users[nd.amem];
  for (std::uint32_t a = 0; a < n.alpha.size(); ++a)
    out += fmt::format("  a{}  {}   ({} node{})\n", a, alpha_text(n, a), amem_users[a], amem_users[a] == 1 ? "" : "s");
  out += "beta network:\n";
  std::vector<std::uint32_t> u = users(n);
  // Depth-first from the root, children in activation order.
  std::vector<std::pair<std::uint32_t, int>> stack = {{0, 0}};
  while (!stack.empty()) {
    auto [i, depth] = stack.back();
    stack.pop_back();
    const Node& nd = n.nodes[i];
    std::string share = u[i] > 1 ? fmt::format("   (shared by {})", u[i]) : "";
    out += fmt::format("  {:{}}n{} {}{}\n", "", depth * 2, i, node_label(n, i), share);
    for (std::uint32_t c = nd.first_child + nd.n_children; c-- > nd.first_child;)
      stack.push_back({n.children[c], depth + 1});
  }
  return out;
}

std::string dump_dot(const Network& n) {
  std::vector<std::uint32_t> u = users(n);
  std::string out = "digraph rete {\n  rankdir=TB;\n  node [fontname=\"monospace\" fontsize=10];\n";
  for (std::uint32_t a = 0; a < n.alpha.size(); ++a) {
    std::string label = alpha_text(n, a);
    std::string esc;
    for (char c : label) esc += c == '"' ? std::string("\\\"") : std::string(1, c);
    out += fmt::format("  a{} [shape=box style=rounded label=\"a{}: {}\"];\n", a, a, esc);
  }
  for (std::uint32_t i = 0; i < n.nodes.size(); ++i) {
    const Node& nd = n.nodes[i];
    std::string label = node_label(n, i);
    std::string esc;
    for (char c : label) esc += c == '"' ? std::string("\\\"") : std::string(1, c);
    const char* shape = nd.kind == NodeKind::Production ? "doubleoctagon"
                        : nd.kind == NodeKind::Join       ? "ellipse"
                                                          : "box";
    std::string fill = u[i] > 1 ? " style=filled fillcolor=\"#cfe8ff\"" : "";
    out += fmt::format("  n{} [shape={} label=\"n{} {}{}\"{}];\n", i, shape, i, esc,
                       u[i] > 1 ? fmt::format("\\nshared by {}", u[i]) : "", fill);
    if (nd.parent != kNil) out += fmt::format("  n{} -> n{};\n", nd.parent, i);
    if (nd.amem != kNil && (nd.kind == NodeKind::Join || nd.kind == NodeKind::Negative))
      out += fmt::format("  a{} -> n{} [style=dashed];\n", nd.amem, i);
    if (nd.kind == NodeKind::NccPartner) out += fmt::format("  n{} -> n{} [style=dotted];\n", i, nd.partner);
  }
  return out + "}\n";
}

}  // namespace norm::rt
