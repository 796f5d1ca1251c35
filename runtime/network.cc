#include "runtime/network.h"

#include <cmath>
#include <cstdio>

namespace norm::rt {

const char* node_kind_text(NodeKind k) {
  switch (k) {
    case NodeKind::Root: return "root";
    case NodeKind::Join: return "join";
    case NodeKind::Memory: return "memory";
    case NodeKind::Negative: return "negative";
    case NodeKind::Ncc: return "ncc";
    case NodeKind::NccPartner: return "ncc-partner";
    case NodeKind::Production: return "production";
  }
  return "?";
}

const char* pref_kind_text(PrefKind k) {
  switch (k) {
    case PrefKind::Better: return ">";
    case PrefKind::Indifferent: return "=";
    case PrefKind::NumericIndifferent: return "= (numeric)";
    case PrefKind::Best: return "best";
    case PrefKind::Worst: return "worst";
    case PrefKind::Reject: return "reject";
    case PrefKind::Require: return "require";
    case PrefKind::Prohibit: return "prohibit";
  }
  return "?";
}

std::uint32_t Network::find_symbol(std::string_view s) const {
  for (std::size_t i = 0; i < symbols.size(); ++i)
    if (symbols[i] == s) return static_cast<std::uint32_t>(i);
  return kNil;
}

std::uint32_t Network::find_type(std::string_view name) const {
  for (std::size_t i = 0; i < types.size(); ++i)
    if (symbols[types[i].name] == name) return static_cast<std::uint32_t>(i);
  return kNil;
}

std::uint32_t Network::find_slot(std::uint32_t type, std::string_view attr) const {
  if (type >= types.size()) return kNil;
  const ObjType& t = types[type];
  for (std::uint32_t s = t.first_slot; s < t.first_slot + t.n_slots; ++s)
    if (symbols[slots[s].name] == attr) return s;
  return kNil;
}

std::uint32_t Network::find_output(std::string_view name) const {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (symbols[outputs[i].name] == name) return static_cast<std::uint32_t>(i);
  return kNil;
}

std::uint32_t Network::find_production(std::string_view name) const {
  for (std::size_t i = 0; i < productions.size(); ++i)
    if (symbols[productions[i].name] == name) return static_cast<std::uint32_t>(i);
  return kNil;
}

std::uint32_t Network::find_operator(std::string_view name) const {
  for (std::size_t i = 0; i < operators.size(); ++i)
    if (symbols[productions[operators[i]].name] == name) return static_cast<std::uint32_t>(i);
  return kNil;
}

namespace {
const char* dim_unit(DimCode d) {
  static const char* units[] = {"", "m", "s", "m/s", "m/s^2", "rad", "Hz"};
  return d < 7 ? units[d] : "";
}
}  // namespace

std::string Network::format(const Val& v, DimCode dim) const {
  char buf[64];
  switch (v.kind) {
    case VKind::None: return "(none)";
    case VKind::Bool: return v.integer ? "true" : "false";
    case VKind::Int: std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v.integer)); return buf;
    case VKind::Real:
      if (*dim_unit(dim)) std::snprintf(buf, sizeof buf, "%g %s", v.real, dim_unit(dim));
      else std::snprintf(buf, sizeof buf, "%g", v.real);
      return buf;
    case VKind::Enum:
      if (v.aux < enums.size() && v.integer >= 0 &&
          static_cast<std::uint64_t>(v.integer) < enums[v.aux].n_values)
        return symbols[enum_values[enums[v.aux].first_value + static_cast<std::uint32_t>(v.integer)]];
      return "?";
    case VKind::String:
      if (v.integer >= 0 && static_cast<std::uint64_t>(v.integer) < symbols.size())
        return "\"" + symbols[static_cast<std::size_t>(v.integer)] + "\"";
      return "\"?\"";
    case VKind::Object: std::snprintf(buf, sizeof buf, "#%lld", static_cast<long long>(v.integer)); return buf;
  }
  return "?";
}

namespace {

struct Checker {
  const Network& n;
  std::string error;
  bool fail(std::string what) {
    if (error.empty()) error = std::move(what);
    return false;
  }
  bool sym(std::uint32_t s, const char* what, bool allow_nil = false) {
    if (allow_nil && s == kNil) return true;
    return s < n.symbols.size() || fail(std::string("bad symbol in ") + what);
  }
  bool range(std::uint32_t first, std::uint32_t count, std::size_t size, const char* what) {
    return (first <= size && count <= size - first) || fail(std::string("bad range in ") + what);
  }
  bool value(const Val& v, const char* what) {
    switch (v.kind) {
      case VKind::None: case VKind::Int: case VKind::Object: return true;
      case VKind::Bool: return v.integer == 0 || v.integer == 1 || fail(std::string("bad bool in ") + what);
      case VKind::Real: return std::isfinite(v.real) || fail(std::string("bad number in ") + what);
      case VKind::Enum:
        return (v.aux < n.enums.size() && v.integer >= 0 &&
                static_cast<std::uint64_t>(v.integer) < n.enums[v.aux].n_values) ||
               fail(std::string("bad enum value in ") + what);
      case VKind::String:
        return (v.integer >= 0 && static_cast<std::uint64_t>(v.integer) < n.symbols.size()) ||
               fail(std::string("bad string in ") + what);
    }
    return fail(std::string("bad value kind in ") + what);
  }

  bool run() {
    for (const Enum& e : n.enums)
      if (!sym(e.name, "enum") || !range(e.first_value, e.n_values, n.enum_values.size(), "enum")) return false;
    for (std::uint32_t s : n.enum_values)
      if (!sym(s, "enum value")) return false;
    if (n.types.empty()) return fail("no state type");
    for (const ObjType& t : n.types) {
      if (!sym(t.name, "type") || !range(t.first_slot, t.n_slots, n.slots.size(), "type")) return false;
      if (t.link != kNil && t.link >= n.slots.size()) return fail("bad link slot");
    }
    for (std::size_t i = 0; i < n.slots.size(); ++i) {
      const Slot& s = n.slots[i];
      if (!sym(s.name, "slot") || s.type >= n.types.size()) return fail("bad slot");
      const ObjType& t = n.types[s.type];
      if (i < t.first_slot || i >= t.first_slot + t.n_slots) return fail("slot outside its type");
      if (s.kind == VKind::Enum && s.ref >= n.enums.size()) return fail("bad slot enum");
      if (s.kind == VKind::Object && (s.ref >= n.types.size() || s.ref == 0 || s.type != 0))
        return fail("bad object slot");
      if (s.kind == VKind::None || static_cast<int>(s.kind) > 6) return fail("bad slot kind");
      if (static_cast<int>(s.origin) > 3) return fail("bad slot origin");
      if (s.has_initial && !value(s.initial, "initial value")) return false;
    }
    for (const Output& o : n.outputs) {
      if (!sym(o.name, "output") || !value(o.value, "output default")) return false;
      if (o.kind == VKind::Enum && o.ref >= n.enums.size()) return fail("bad output enum");
    }
    for (const Val& v : n.values)
      if (!value(v, "constant")) return false;
    for (const ConstTest& t : n.const_tests) {
      if (static_cast<int>(t.rel) > 6 || t.count == 0) return fail("bad constant test");
      if (!range(t.first, t.count, n.values.size(), "constant test")) return false;
    }
    for (const AlphaMem& a : n.alpha)
      if (a.slot >= n.slots.size() || !range(a.first_test, a.n_tests, n.const_tests.size(), "alpha memory"))
        return fail("bad alpha memory");
    for (const JoinTest& t : n.join_tests)
      if (static_cast<int>(t.rel) > 6 || static_cast<int>(t.field) > 1 || static_cast<int>(t.other) > 1 ||
          !std::isfinite(t.offset) || (t.offset != 0 && (t.field != Field::Value || t.rel == Rel::SameType)))
        return fail("bad join test");
    if (n.nodes.empty() || n.nodes[0].kind != NodeKind::Root) return fail("no root node");
    for (std::size_t i = 0; i < n.nodes.size(); ++i) {
      const Node& nd = n.nodes[i];
      if (static_cast<int>(nd.kind) > 6) return fail("bad node kind");
      if (i == 0) {
        if (nd.parent != kNil || nd.depth != 0) return fail("bad root");
      } else {
        if (nd.kind == NodeKind::Root || nd.parent >= i) return fail("node before its parent");
        const Node& p = n.nodes[nd.parent];
        bool parent_tokens = holds_tokens(p.kind);
        if (nd.kind == NodeKind::Join && !parent_tokens) return fail("join below a join");
        if (holds_tokens(nd.kind)) {
          std::uint32_t pd = parent_tokens ? p.depth : n.nodes[p.parent].depth;
          if (nd.depth != pd + 1) return fail("bad token level");
          if (!parent_tokens && nd.kind != NodeKind::Memory && nd.kind != NodeKind::Production &&
              nd.kind != NodeKind::NccPartner)
            return fail("bad node below a join");
        }
        if (p.kind == NodeKind::Production) return fail("node below a production");
        if (nd.depth > 4096) return fail("network too deep");
      }
      if (nd.kind == NodeKind::Join || nd.kind == NodeKind::Negative) {
        if (nd.amem >= n.alpha.size()) return fail("bad alpha memory of a node");
        if (!range(nd.first_test, nd.n_tests, n.join_tests.size(), "node tests")) return false;
        std::uint32_t level = nd.kind == NodeKind::Join ? n.nodes[nd.parent].depth : nd.depth - 1;
        for (std::uint32_t t = nd.first_test; t < nd.first_test + nd.n_tests; ++t) {
          std::uint16_t up = n.join_tests[t].levels_up;
          if (up != kSelf && up > level) return fail("join test above the root");
          if (up == 0 && level == 0 && n.join_tests[t].rel != Rel::SameType) {
            // the root token has no element
            return fail("join test on the root token");
          }
        }
      }
      if (nd.kind == NodeKind::Ncc) {
        if (nd.partner >= n.nodes.size() || n.nodes[nd.partner].kind != NodeKind::NccPartner ||
            n.nodes[nd.partner].partner != i)
          return fail("bad ncc partner");
      }
      if (nd.kind == NodeKind::NccPartner) {
        if (nd.partner >= n.nodes.size() || n.nodes[nd.partner].kind != NodeKind::Ncc)
          return fail("bad ncc");
        const Node& ncc = n.nodes[nd.partner];
        if (ncc.parent >= n.nodes.size() || nd.depth < nd.conjuncts ||
            nd.depth - nd.conjuncts != n.nodes[ncc.parent].depth)
          return fail("bad ncc partner levels");
      }
      if (nd.kind == NodeKind::Production && nd.production >= n.productions.size())
        return fail("bad production node");
      if (!range(nd.first_child, nd.n_children, n.children.size(), "children")) return false;
      for (std::uint32_t c = nd.first_child; c < nd.first_child + nd.n_children; ++c)
        if (n.children[c] >= n.nodes.size() || n.children[c] <= i || n.nodes[n.children[c]].parent != i)
          return fail("bad child");
    }
    for (const Production& p : n.productions) {
      if (!sym(p.name, "production") || !sym(p.loc, "production", true) || !sym(p.doc, "production", true))
        return false;
      if (static_cast<int>(p.kind) > 2) return fail("bad production kind");
      if (p.node >= n.nodes.size() || n.nodes[p.node].kind != NodeKind::Production ||
          &n.productions[n.nodes[p.node].production] != &p)
        return fail("bad production node link");
      if (!range(p.first_action, p.n_actions, n.actions.size(), "actions") ||
          !range(p.first_var, p.n_vars, n.vars.size(), "vars") ||
          !range(p.first_cond, p.n_conds, n.conds.size(), "conditions"))
        return false;
      std::uint32_t depth = n.nodes[p.node].depth;
      for (std::uint32_t v = p.first_var; v < p.first_var + p.n_vars; ++v) {
        if (!sym(n.vars[v].name, "variable")) return false;
        if (n.vars[v].depth != kNil && (n.vars[v].depth == 0 || n.vars[v].depth > depth))
          return fail("bad variable level");
      }
      for (std::uint32_t a = p.first_action; a < p.first_action + p.n_actions; ++a)
        if (!action(n.actions[a], p)) return false;
      for (std::uint32_t c = p.first_cond; c < p.first_cond + p.n_conds; ++c)
        if (!sym(n.conds[c].text, "condition") || !sym(n.conds[c].loc, "condition", true) ||
            n.conds[c].node >= n.nodes.size() || !holds_tokens(n.nodes[n.conds[c].node].kind))
          return fail("bad condition");
    }
    std::size_t n_ops = 0;
    for (const Production& p : n.productions) n_ops += p.kind == ProdKind::Operator;
    if (n_ops != n.operators.size()) return fail("operator table does not list every operator");
    for (std::size_t i = 1; i < n.operators.size(); ++i)
      if (n.operators[i] <= n.operators[i - 1]) return fail("operator table out of order");
    for (std::size_t t = 1; t < n.types.size(); ++t) {
      std::uint32_t l = n.types[t].link;
      if (l == kNil || n.slots[l].type != 0 || n.slots[l].kind != VKind::Object || n.slots[l].ref != t)
        return fail("input type without its state attribute");
    }
    for (const Var& v : n.vars)
      if (static_cast<int>(v.field) > 1) return fail("bad variable field");
    for (std::size_t i = 0; i < n.operators.size(); ++i) {
      if (n.operators[i] >= n.productions.size() ||
          n.productions[n.operators[i]].kind != ProdKind::Operator)
        return fail("bad operator");
      std::uint32_t t = n.productions[n.operators[i]].tier;
      if (t != kNil && t >= n.tiers.size()) return fail("bad tier");
    }
    for (const Preference& p : n.preferences) {
      if (static_cast<int>(p.kind) > 7 || p.left >= n.operators.size()) return fail("bad preference");
      bool binary = p.kind == PrefKind::Better || p.kind == PrefKind::Indifferent;
      if (binary && (p.right >= n.operators.size() || p.right == p.left)) return fail("bad preference");
      if (p.when != kNil && (p.when >= n.productions.size() ||
                             n.productions[p.when].kind != ProdKind::PreferenceCondition))
        return fail("bad preference condition");
      if (!std::isfinite(p.weight) || !sym(p.loc, "preference", true)) return fail("bad preference");
    }
    const Policies& po = n.policies;
    if (static_cast<int>(po.tie) > 2 || static_cast<int>(po.conflict) > 1) return fail("bad policy");
    if (!range(po.none_first_action, po.none_n_actions, n.actions.size(), "policy")) return false;
    for (std::uint32_t a = po.none_first_action; a < po.none_first_action + po.none_n_actions; ++a)
      if (n.actions[a].kind != ActionKind::SetOutput || n.actions[a].is_var ||
          n.actions[a].target >= n.outputs.size())
        return fail("bad policy action");
    return true;
  }

  bool action(const Action& a, const Production& p) {
    if (static_cast<int>(a.kind) > 2) return fail("bad action kind");
    if (a.kind == ActionKind::SetOutput && a.target >= n.outputs.size()) return fail("bad action output");
    if (a.kind != ActionKind::SetOutput && (a.target >= n.slots.size() || n.slots[a.target].type != 0))
      return fail("bad action slot");
    if (a.is_var) {
      if (a.var >= p.n_vars || n.vars[p.first_var + a.var].depth == kNil) return fail("bad action variable");
    } else if (!value(a.value, "action")) {
      return false;
    }
    return true;
  }
};

}  // namespace

std::string Network::validate() const {
  Checker c{*this, {}};
  c.run();
  return c.error;
}

}  // namespace norm::rt
