// Differential test of the runtime: random norm programs (rules with
// derived attributes, memory, negations, negated conjunctions, joins on
// variables, conditional preferences, tiers) under random sequences of
// working-memory changes. After every cycle the RETE (incremental) and the
// reference matcher (compiler/analysis/match.h: every production evaluated
// from scratch) must agree on the number of instances of every production,
// and the runtime's decision procedure (runtime/decide.h) must agree with
// the analysis's (compiler/analysis/decision.h) on the outcome, the
// candidates and the operators concerned; the selected instance's bindings
// must be those of an instance the reference finds, and the outputs and
// memory it writes (constants, or values of its variables) must agree.
//
// NORM_DIFF_PROGRAMS (default 10000) and NORM_DIFF_SEED set the run;
// program i is reproducible from (seed, i). NORM_DIFF_TRACE=1 prints each
// program.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "compiler/analysis/decision.h"
#include "compiler/analysis/match.h"
#include "compiler/rete/lower.h"
#include "norm/agent.h"
#include "runtime/jit/jit.h"
#include "runtime/network.h"
#include "tests/unit/rng.h"
#include "tests/unit/test_util.h"

using namespace norm;
using norm::test::Rng;

namespace {

std::size_t env_number(const char* name, std::size_t def) {
  const char* v = std::getenv(name);
  return v ? static_cast<std::size_t>(std::strtoull(v, nullptr, 10)) : def;
}

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : r_(seed) {}

  std::string program() {
    std::string out =
        "enum mode { m1 m2 m3 }\n"
        "enum kind { k1 k2 }\n"
        "input env { ^mode mode ^level length }\n"
        "input agent multiple { ^target bool unique ^kind kind ^d length ^tag int optional }\n"
        "derived { ^near bool ^close length }\n";
    out += r_.chance(50) ? "memory { ^last mode = m1 ^seen length }\n" : "memory { ^last mode ^seen length }\n";
    out += "output { ^max-speed speed = 1 m/s ^note mode = m1 ^gap length = 1 m }\n";
    bool tiers = r_.chance(20);
    if (tiers) out += "tiers t1 > t2\n";
    nrules_ = r_.below(4);
    for (std::size_t i = 0; i < nrules_; ++i) out += rule(i);
    nops_ = 2 + r_.below(4);
    for (std::size_t o = 0; o < nops_; ++o) {
      out += "operator o" + std::to_string(o + 1);
      if (tiers && r_.chance(70)) out += r_.chance(50) ? " in t1" : " in t2";
      out += "\n";
      for (const std::string& c : conditions(true)) out += "  " + c + "\n";
      // The mode as a variable: its value goes to an output or to memory.
      const bool mm = r_.chance(30);
      if (mm) out += "  (state ^env.mode <mm>)\n";
      out += "--> (^max-speed " + std::to_string(1 + r_.below(3)) + " m/s)";
      if (r_.chance(40)) out += mm && r_.chance(60) ? " (^note <mm>)" : " (^note m" + std::to_string(1 + r_.below(3)) + ")";
      if (r_.chance(30)) out += mm && r_.chance(60) ? " (state ^last <mm>)" : " (state ^last m" + std::to_string(1 + r_.below(3)) + ")";
      // A distance bound by the conditions: to the ^gap output, to memory.
      if (!lengths_.empty() && r_.chance(50)) out += " (^gap <" + r_.pick(lengths_) + ">)";
      if (!lengths_.empty() && r_.chance(30)) out += " (state ^seen <" + r_.pick(lengths_) + ">)";
      out += "\n";
    }
    std::size_t nprefs = r_.below(5);
    for (std::size_t i = 0; i < nprefs; ++i) out += preference() + "\n";
    return out;
  }

 private:
  std::string metres() {
    static const char* v[] = {"1 m", "2 m", "3 m"};
    return v[r_.below(3)];
  }
  std::string rel() {
    static const std::vector<std::string> rels = {"", "<> ", "< ", "<= ", "> ", ">= "};
    return r_.pick(rels);
  }
  std::string agent_test() {
    switch (r_.below(5)) {
      case 0: return r_.chance(70) ? "^target true" : "^target false";
      case 1: return r_.chance(70) ? "^kind k" + std::to_string(1 + r_.below(2)) : "^kind << k1 k2 >>";
      case 2: return "^tag " + rel() + std::to_string(r_.below(3));
      default: return "^d " + (r_.chance(80) ? rel() + metres() : "{ > 1 m <= 3 m }");
    }
  }
  std::string env_test() {
    if (r_.chance(55)) {
      static const std::vector<std::string> ms = {"m1", "m2", "m3", "<< m1 m2 >>", "<> m3"};
      return "^mode " + r_.pick(ms);
    }
    return "^level " + rel() + metres();
  }

  std::string rule(std::size_t i) {
    std::string name = "rule r" + std::to_string(i + 1) + "\n";
    switch (r_.below(4)) {
      case 0: return name + "  (state <s> ^agent <a>)\n  (<a> " + agent_test() + ")\n--> (<s> ^near true)\n";
      case 1: return name + "  (state <s> ^agent <a>)\n  (<a> ^d <dd>)\n  (<a> " + agent_test() + ")\n--> (<s> ^close <dd>)\n";
      case 2: return name + "  (state <s> ^env.mode " + std::string(r_.chance(50) ? "m1" : "m2") + ")\n  -(state ^last m3)\n--> (<s> ^close 2 m)\n";
      default: return name + "  (state <s> ^near true)\n  -{ (state ^agent <x>) (<x> " + agent_test() + ") }\n--> (<s> ^close 1 m)\n";
    }
  }

  std::vector<std::string> conditions(bool allow_derived) {
    std::vector<std::string> cs;
    lengths_.clear();
    std::size_t na = r_.weighted({25, 50, 25});
    if (na == 0 || r_.chance(40)) {
      if (r_.chance(50)) {
        cs.push_back("(state ^env." + env_test().substr(1) + ")");
      } else {
        cs.push_back("(state ^env <e>)");
        cs.push_back("(<e> " + env_test() + (r_.chance(30) ? " " + env_test() : "") + ")");
        if (r_.chance(20)) cs.push_back("-(<e> " + env_test() + ")");
      }
    }
    std::vector<std::string> vars;
    if (na >= 1) vars.push_back("a");
    if (na >= 2) vars.push_back("b");
    for (const std::string& v : vars) {
      cs.push_back("(state ^agent <" + v + ">)");
      std::size_t k = r_.below(3);
      if (k) {
        std::string t = agent_test();
        for (std::size_t j = 1; j < k; ++j) t += " " + agent_test();
        cs.push_back("(<" + v + "> " + t + ")");
      }
      if (r_.chance(20)) cs.push_back("-(<" + v + "> " + agent_test() + ")");
    }
    if (na == 2 && r_.chance(50)) {
      static const std::vector<std::string> rels = {"", "< ", "<= ", "> ", ">= ", "<> "};
      cs.push_back("(<a> ^d <dd>)");
      cs.push_back("(<b> ^d " + r_.pick(rels) + "<dd>" + (r_.chance(40) ? offset() : "") + ")");
      lengths_.push_back("dd");
    }
    if (na == 2 && r_.chance(20)) {
      cs.push_back("(<a> ^kind <kk>)");
      cs.push_back("(<b> ^kind " + std::string(r_.chance(50) ? "" : "<> ") + "<kk>)");
    }
    if (r_.chance(15)) cs.push_back("-{ (state ^agent <x1>) (<x1> " + agent_test() + " " + agent_test() + ") }");
    if (allow_derived && nrules_ > 0 && r_.chance(35)) {
      switch (r_.below(4)) {
        case 0: cs.push_back("(state ^near true)"); break;
        case 1: cs.push_back("-(state ^near true)"); break;
        case 2: cs.push_back("(state ^close " + rel() + metres() + ")"); break;
        default:
          if (na >= 1) {
            cs.push_back("(state ^close <c>)");
            cs.push_back("(<a> ^d " + rel() + "<c>" + (r_.chance(30) ? offset() : "") + ")");
            lengths_.push_back("c");
          } else {
            cs.push_back("-(state ^close 1 m)");
          }
      }
    }
    if (r_.chance(20)) cs.push_back(r_.chance(50) ? "(state ^last m" + std::to_string(1 + r_.below(3)) + ")"
                                                  : "-(state ^last m2)");
    if (r_.chance(15)) cs.push_back(std::string(r_.chance(30) ? "-" : "") + "(state ^seen " + rel() + metres() + ")");
    // The operator applied last, and how long ago it began (the driver's
    // clock advances 0.5 s a cycle).
    if (r_.chance(15)) {
      std::string o = "o" + std::to_string(1 + r_.below(nops_));
      cs.push_back(r_.chance(30) ? "-(state ^previous " + o + ")" : "(state ^previous " + o + ")");
    }
    if (r_.chance(10)) {
      std::string t = "(state ^previous-since <ts> ^time " + rel() + "<ts> + " + (r_.chance(50) ? "1 s" : "1.5 s") + ")";
      cs.push_back(r_.chance(30) ? "-" + t : t);
    }
    if (na >= 1 && r_.chance(25)) {
      cs.push_back("(<a> ^d <ad>)");
      lengths_.push_back("ad");
    }
    return cs;
  }

  std::string offset() {
    static const std::vector<std::string> offs = {" + 0.5 m", " - 0.5 m", " + 1 m", " - 1.5 m"};
    return r_.pick(offs);
  }

  std::string preference() {
    std::size_t a = r_.below(nops_), b = (a + 1 + r_.below(nops_ - 1)) % nops_;
    std::string out = "prefer o" + std::to_string(a + 1) + " ";
    switch (r_.weighted({30, 15, 5, 8, 8, 8, 6, 6})) {
      case 0: out += "> o" + std::to_string(b + 1); break;
      case 1: out += "= o" + std::to_string(b + 1); break;
      case 2: out += "= 0.5"; break;
      case 3: out += "best"; break;
      case 4: out += "worst"; break;
      case 5: out += "reject"; break;
      case 6: out += "require"; break;
      default: out += "prohibit"; break;
    }
    if (r_.chance(20)) out += " when (state ^agent <a>) (<a> " + agent_test() + ")";
    return out;
  }

  Rng r_;
  std::size_t nops_ = 2, nrules_ = 0;
  std::vector<std::string> lengths_;  // length variables the last conditions() bound
};

// The reference side: a WorkingMemory kept in step with the agent.
struct Mirror {
  const Program& p;
  WorkingMemory wm;
  std::vector<rt::ObjectId> ids;  // agent object id of wm.objects[i]
  std::vector<Value> outputs;
};

Value enum_value(const Program& p, const char* en, std::int64_t i) {
  Value v;
  v.kind = TypeKind::Enum;
  for (std::size_t e = 0; e < p.enums.size(); ++e)
    if (p.enums[e].name == en) v.enum_id = static_cast<Index>(e);
  v.integer = i;
  return v;
}
Value real(double d, Dim dim = Dim::Length) {
  Value v;
  v.kind = TypeKind::Real;
  v.dim = dim;
  v.real = d;
  return v;
}
Value boolean(bool b) {
  Value v;
  v.kind = TypeKind::Bool;
  v.integer = b;
  return v;
}
Value integer(std::int64_t i) {
  Value v;
  v.kind = TypeKind::Int;
  v.integer = i;
  return v;
}

rt::Val to_rt(const Value& v) {
  switch (v.kind) {
    case TypeKind::Bool: return rt::Val::boolean(v.integer != 0);
    case TypeKind::Int: return rt::Val::int_(v.integer);
    case TypeKind::Real: return rt::Val::real_(v.real);
    case TypeKind::Enum: return rt::Val::enum_(v.enum_id, v.integer);
    default: return rt::Val::none();
  }
}

class Driver {
 public:
  Driver(const Program& p, rt::NetworkPtr net, std::uint64_t seed, bool jit = false, bool beta_index = true,
         bool flip_tables = true)
      : p_(p),
        agent_(net, rt::AgentOptions{seed, 100, true, jit, beta_index, flip_tables}),
        m_{p, WorkingMemory::empty(p), {}, {}},
        r_(seed) {
    for (const Output& o : p.outputs) m_.outputs.push_back(o.default_value);
    const ObjectType& st = p.types[kStateType];
    for (std::size_t a = 0; a < st.attrs.size(); ++a)
      if (st.attrs[a].origin == AttrOrigin::Memory && st.attrs[a].initial) m_.wm.state[a] = st.attrs[a].initial;
    env_t_ = st.attrs[st.find("env")].type.id;
    agent_t_ = st.attrs[st.find("agent")].type.id;
  }

  const std::string& jit_error() const { return agent_.jit_error(); }

  // One random change to both memories.
  void change() {
    std::size_t nagents = 0;
    for (const WmObject& o : m_.wm.objects) nagents += o.type == agent_t_;
    switch (r_.weighted({15, 20, 10, 45, 10})) {
      case 0: toggle_env(); break;
      case 1: if (nagents < 3) add_agent(); break;
      case 2: if (nagents > 0) remove_agent(); break;
      case 3: modify(); break;
      default: if (has_env()) set_env_attr(r_.chance(50) ? "mode" : "level"); break;
    }
  }

  // Steps both and compares; returns "" or what differs.
  std::string step_and_compare() {
    // The clock: 0.5 s a cycle, on both sides (^time).
    clock_ += 0.5;
    agent_.set_time(clock_);
    const ObjectType& st = p_.types[kStateType];
    m_.wm.state[st.find("time")] = real(clock_, Dim::Time);
    const rt::Decision& d = agent_.step();
    if (!d.error.empty()) return "runtime error: " + d.error;
    if (std::getenv("NORM_DIFF_TRACE"))
      std::fprintf(stderr, "cycle %llu: %s %s\n%s", static_cast<unsigned long long>(d.cycle),
                   rt::outcome_text(d.outcome), std::string(agent_.operator_name(d.selected)).c_str(),
                   agent_.working_memory().c_str());
    WorkingMemory wm = m_.wm;
    elaborate(p_, wm);
    std::vector<Index> ops = p_.operators();
    std::vector<Index> cands = proposed(p_, wm);
    std::vector<std::uint32_t> want_c;
    for (Index c : cands) want_c.push_back(static_cast<std::uint32_t>(std::find(ops.begin(), ops.end(), c) - ops.begin()));
    if (want_c != d.candidates) return "candidates differ\n  memory: " + format_wm(p_, wm);
    Outcome o = decide(p_, table_, cands, active_preferences(p_, wm));
    auto nums = [&](const std::vector<Index>& v) {
      std::vector<std::uint32_t> out;
      for (Index x : v) out.push_back(static_cast<std::uint32_t>(std::find(ops.begin(), ops.end(), x) - ops.begin()));
      std::sort(out.begin(), out.end());
      return out;
    };
    if (static_cast<int>(o.kind) != static_cast<int>(d.outcome))
      return std::string("outcome: reference ") + outcome_kind_text(o.kind) + ", runtime " + rt::outcome_text(d.outcome) +
             "\n  memory: " + format_wm(p_, wm);
    std::vector<std::uint32_t> inv = d.involved;
    std::sort(inv.begin(), inv.end());
    if (o.kind == Outcome::Kind::Selected && nums(o.winners) != std::vector<std::uint32_t>{d.selected})
      return "different winner";
    if (o.kind == Outcome::Kind::Indifferent) {
      std::vector<std::uint32_t> w = nums(o.winners);
      if (std::find(w.begin(), w.end(), d.selected) == w.end()) return "indifferent pick outside the set";
    }
    if ((o.kind == Outcome::Kind::Tie || o.kind == Outcome::Kind::Conflict ||
         o.kind == Outcome::Kind::ConstraintFailure) && nums(o.involved) != inv)
      return "impasse sets differ";
    // apply on the reference side, with the runtime's pick among indifferent
    // ones and the instance whose bindings the runtime reports
    if (d.selected != rt::kNoId) {
      const Production& pr = p_.productions[ops[d.selected]];
      std::string why;
      const std::vector<std::optional<Value>>* inst = instance_of(ops[d.selected], wm, d, why);
      if (!inst) return why + "\n  memory: " + format_wm(p_, wm);
      for (std::size_t i = 0; i < m_.outputs.size(); ++i) m_.outputs[i] = p_.outputs[i].default_value;
      for (const Action& a : pr.actions) {
        Value v = a.is_var ? (*inst)[a.var].value_or(Value{}) : a.value;
        var_actions_ += a.is_var;
        if (a.kind == Action::Kind::SetOutput) m_.outputs[a.target] = v;
        if (a.kind == Action::Kind::WriteMemory) m_.wm.state[a.target] = v;
      }
      note_previous(ops[d.selected]);
    }
    for (std::size_t i = 0; i < m_.outputs.size(); ++i)
      if (!to_rt(m_.outputs[i]).same(d.outputs[i])) {
        std::string b;
        for (const rt::Binding& x : d.bindings)
          b += " <" + std::string(x.name) + ">=" + std::to_string(x.value.real) + "/" + std::to_string(x.value.integer);
        return "output " + p_.outputs[i].name + " differs: reference " + p_.format(m_.outputs[i]) + ", runtime " +
               agent_.format_output(static_cast<std::uint32_t>(i)) + " (selected " + std::string(agent_.operator_name(d.selected)) +
               ", bindings" + b + ")\n  memory: " + format_wm(p_, wm);
      }
    // Instances after apply: the memory writes of this cycle are in.
    WorkingMemory after = m_.wm;
    elaborate(p_, after);
    for (std::size_t i = 0; i < p_.productions.size(); ++i) {
      std::size_t want = count_instances(p_, static_cast<Index>(i), after);
      std::size_t got = agent_.instance_count(static_cast<std::uint32_t>(i));
      if (want != got)
        return "production " + p_.productions[i].name + ": reference " + std::to_string(want) + " instances, rete " +
               std::to_string(got) + "\n  memory: " + format_wm(p_, after);
    }
    return "";
  }

 private:
  // The reference side of ^previous and ^previous-since (docs/language.md,
  // section 5b): the applied operator's name; the time it began, when it is
  // not the one applied before.
  void note_previous(Index op) {
    const ObjectType& st = p_.types[kStateType];
    Index prev = st.find("previous"), since = st.find("previous-since");
    if (prev == kNone || since == kNone) return;
    const EnumType& e = p_.enums[st.attrs[prev].type.id];
    Value v;
    v.kind = TypeKind::Enum;
    v.enum_id = st.attrs[prev].type.id;
    v.integer = std::find(e.values.begin(), e.values.end(), p_.productions[op].name) - e.values.begin();
    if (m_.wm.state[prev] && *m_.wm.state[prev] == v) return;
    m_.wm.state[prev] = v;
    m_.wm.state[since] = real(clock_, Dim::Time);
  }

  // The reference instance of `op` whose value bindings are the runtime's
  // (every named value variable, by name); null, with `why`, when the
  // runtime reports bindings no reference instance has.
  const std::vector<std::optional<Value>>* instance_of(Index op, const WorkingMemory& wm, const rt::Decision& d,
                                                        std::string& why) {
    const Production& pr = p_.productions[op];
    insts_ = instance_values(p_, op, wm);
    std::string got;
    for (const rt::Binding& b : d.bindings) got += " <" + std::string(b.name) + ">";
    for (const auto& inst : insts_) {
      bool same = true;
      for (std::size_t v = 1; v < pr.vars.size() && same; ++v) {
        if (pr.vars[v].name.empty() || pr.vars[v].type.kind == TypeKind::Object) continue;
        auto it = std::find_if(d.bindings.begin(), d.bindings.end(),
                               [&](const rt::Binding& b) { return b.name == pr.vars[v].name; });
        if (it == d.bindings.end() && !inst[v]) continue;  // local to a negation: neither side binds it
        same = it != d.bindings.end() && inst[v] && to_rt(*inst[v]).same(it->value);
      }
      if (same) {
        ++checked_bindings_;
        return &inst;
      }
    }
    why = "the runtime applies " + pr.name + " with bindings" + got + " that no reference instance has (" +
          std::to_string(insts_.size()) + " instances)";
    return nullptr;
  }

 public:
  std::size_t checked_bindings() const { return checked_bindings_; }
  std::size_t var_actions() const { return var_actions_; }

 private:
  bool has_env() const {
    for (const WmObject& o : m_.wm.objects)
      if (o.type == env_t_) return true;
    return false;
  }
  std::size_t find_env() const {
    for (std::size_t i = 0; i < m_.wm.objects.size(); ++i)
      if (m_.wm.objects[i].type == env_t_) return i;
    return 0;
  }
  Value random_length() { return real(0.5 * static_cast<double>(1 + r_.below(7))); }

  void set(std::size_t obj, const char* input, const char* attr, const Value& v) {
    const ObjectType& t = p_.types[m_.wm.objects[obj].type];
    m_.wm.objects[obj].attrs[t.find(attr)] = v;
    rt::Status s = agent_.set(m_.ids[obj], agent_.attr(input, attr), to_rt(v));
    REQUIRE_MESSAGE(s.ok(), s.error);
  }
  void toggle_env() {
    if (has_env()) {
      std::size_t i = find_env();
      REQUIRE(agent_.remove_object(m_.ids[i]).ok());
      m_.wm.objects.erase(m_.wm.objects.begin() + static_cast<std::ptrdiff_t>(i));
      m_.ids.erase(m_.ids.begin() + static_cast<std::ptrdiff_t>(i));
      return;
    }
    rt::ObjectId id;
    REQUIRE(agent_.add_object("env", &id).ok());
    m_.wm.objects.push_back({env_t_, std::vector<std::optional<Value>>(p_.types[env_t_].attrs.size())});
    m_.ids.push_back(id);
    set_env_attr("mode");
    set_env_attr("level");
  }
  void set_env_attr(const char* attr) {
    std::size_t i = find_env();
    if (std::string(attr) == "mode") set(i, "env", "mode", enum_value(p_, "mode", static_cast<std::int64_t>(r_.below(3))));
    else set(i, "env", "level", random_length());
  }
  bool other_target(std::size_t self) const {
    const ObjectType& t = p_.types[agent_t_];
    Index ta = t.find("target");
    for (std::size_t i = 0; i < m_.wm.objects.size(); ++i)
      if (i != self && m_.wm.objects[i].type == agent_t_ && m_.wm.objects[i].attrs[ta] &&
          m_.wm.objects[i].attrs[ta]->integer == 1)
        return true;
    return false;
  }
  void add_agent() {
    rt::ObjectId id;
    REQUIRE(agent_.add_object("agent", &id).ok());
    m_.wm.objects.push_back({agent_t_, std::vector<std::optional<Value>>(p_.types[agent_t_].attrs.size())});
    m_.ids.push_back(id);
    std::size_t i = m_.wm.objects.size() - 1;
    set(i, "agent", "target", boolean(r_.chance(50) && !other_target(i)));
    set(i, "agent", "kind", enum_value(p_, "kind", static_cast<std::int64_t>(r_.below(2))));
    set(i, "agent", "d", random_length());
    if (r_.chance(60)) set(i, "agent", "tag", integer(static_cast<std::int64_t>(r_.below(3))));
  }
  std::size_t random_agent() {
    std::vector<std::size_t> as;
    for (std::size_t i = 0; i < m_.wm.objects.size(); ++i)
      if (m_.wm.objects[i].type == agent_t_) as.push_back(i);
    return as.empty() ? static_cast<std::size_t>(-1) : r_.pick(as);
  }
  void remove_agent() {
    std::size_t i = random_agent();
    REQUIRE(agent_.remove_object(m_.ids[i]).ok());
    m_.wm.objects.erase(m_.wm.objects.begin() + static_cast<std::ptrdiff_t>(i));
    m_.ids.erase(m_.ids.begin() + static_cast<std::ptrdiff_t>(i));
  }
  void modify() {
    std::size_t i = random_agent();
    if (i == static_cast<std::size_t>(-1)) return;
    switch (r_.below(5)) {
      case 0: set(i, "agent", "target", boolean(r_.chance(50) && !other_target(i))); break;
      case 1: set(i, "agent", "kind", enum_value(p_, "kind", static_cast<std::int64_t>(r_.below(2)))); break;
      case 2: {
        if (r_.chance(50)) {
          set(i, "agent", "tag", integer(static_cast<std::int64_t>(r_.below(3))));
        } else {
          m_.wm.objects[i].attrs[p_.types[agent_t_].find("tag")].reset();
          REQUIRE(agent_.unset(m_.ids[i], agent_.attr("agent", "tag")).ok());
        }
        break;
      }
      default: set(i, "agent", "d", random_length()); break;
    }
  }

  const Program& p_;
  rt::Agent agent_;
  Mirror m_;
  Rng r_;
  PreferenceTable table_{p_};
  Index env_t_ = 0, agent_t_ = 0;
  std::vector<std::vector<std::optional<Value>>> insts_;
  std::size_t checked_bindings_ = 0, var_actions_ = 0;
  double clock_ = 0;  // s: ^time of the current cycle
};

}  // namespace

namespace {

// Programs [first, first + programs) of the run; `part` names the quarter.
void differential(std::size_t part) {
  const std::size_t total = env_number("NORM_DIFF_PROGRAMS", 10000);
  const std::size_t quarter = (total + 3) / 4;
  const std::size_t first = env_number("NORM_DIFF_FIRST", 0) + part * quarter;
  const std::size_t programs = std::min(quarter, total - std::min(total, part * quarter));
  if (programs == 0) return;  // a small NORM_DIFF_PROGRAMS: nothing left for this part
  std::uint64_t seed = env_number("NORM_DIFF_SEED", 20261212);
  bool trace = std::getenv("NORM_DIFF_TRACE") != nullptr;
  std::size_t disagreements = 0, cycles = 0, refused = 0, bindings = 0, var_actions = 0;
  for (std::size_t i = first; i < first + programs; ++i) {
    std::uint64_t s = seed * 1000003 + i;
    std::string text = Gen(s).program();
    if (trace) std::fprintf(stderr, "--- program %zu\n%s", i, text.c_str());
    norm::test::Result r = norm::test::compile(text);
    if (!r.program) {
      ++refused;
      if (refused <= 3) MESSAGE("refused program " << i << ":\n" << text << r.text);
      continue;
    }
    // Variant 1: the plain network and matcher (no reordering, sharing,
    // beta index or flip tables: a change is tested memory by memory).
    // Variant 2: the first network again, its tests in native code (when
    // the build has the JIT; no flip tables, so the native alpha tests
    // decide): each must agree with the same reference.
    for (int variant = 0; variant < (rt::jit_available() ? 3 : 2); ++variant) {
      LowerOptions lo;
      lo.reorder = lo.share = variant != 1;  // the plain network must agree too
      auto net = std::make_shared<const rt::Network>(lower(*r.program, nullptr, lo));
      REQUIRE(net->validate() == "");
      // (and the plain matcher: right activations scan whole memories)
      Driver dr(*r.program, net, s, variant == 2, variant != 1, variant == 0);
      if (variant == 2) REQUIRE_MESSAGE(dr.jit_error().empty(), dr.jit_error());
      for (int step = 0; step < 16; ++step) {
        std::size_t changes = 1 + (s + static_cast<std::uint64_t>(step)) % 3;
        for (std::size_t c = 0; c < changes; ++c) dr.change();
        std::string diff = dr.step_and_compare();
        ++cycles;
        if (!diff.empty()) {
          ++disagreements;
          if (disagreements <= 5)
            MESSAGE("program " << i << " (variant " << variant << ") cycle " << step + 1 << ": " << diff << "\n" << text);
          break;
        }
      }
      bindings += dr.checked_bindings();
      var_actions += dr.var_actions();
    }
  }
  MESSAGE("programs " << first << " to " << first + programs - 1 << ": " << programs << " programs, " << cycles << " cycles, " << refused << " refused, " << disagreements
                   << " disagreements; " << bindings << " selected instances' bindings checked, "
                   << var_actions << " variable-valued writes applied");
  // Floors (about half of what the default run sees), so that a generator
  // change cannot quietly stop exercising instances and variable actions.
  CHECK(bindings * 5 > cycles);
  CHECK(var_actions * 40 > cycles);
  CHECK(refused * 100 <= programs);  // the generator writes valid programs
  CHECK(disagreements == 0);
}

}  // namespace

// The run in four parts (the same programs, seeds and checks as one run of
// NORM_DIFF_PROGRAMS), so that ctest spreads them over the cores.
TEST_CASE("rete and decisions agree with the reference on random programs and change sequences, part 1") {
  differential(0);
}
TEST_CASE("rete and decisions agree with the reference on random programs and change sequences, part 2") {
  differential(1);
}
TEST_CASE("rete and decisions agree with the reference on random programs and change sequences, part 3") {
  differential(2);
}
TEST_CASE("rete and decisions agree with the reference on random programs and change sequences, part 4") {
  differential(3);
}
