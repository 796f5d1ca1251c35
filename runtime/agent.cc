// The decision cycle and the input API. See include/norm/agent.h.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "runtime/agent_impl.h"
#include "runtime/small_sort.h"

namespace norm::rt {

namespace {
int string_order(const void* ctx, std::int64_t a, std::int64_t b) {
  const auto* impl = static_cast<const Agent::Impl*>(ctx);
  auto text = [&](std::int64_t s) -> const std::string& {
    std::size_t n = impl->net->symbols.size();
    return static_cast<std::size_t>(s) < n ? impl->net->symbols[static_cast<std::size_t>(s)]
                                           : impl->extra_symbols[static_cast<std::size_t>(s) - n];
  };
  int c = text(a).compare(text(b));
  return c < 0 ? -1 : c > 0 ? 1 : 0;
}
}  // namespace

const char* outcome_text(OutcomeKind k) {
  switch (k) {
    case OutcomeKind::Selected: return "selected";
    case OutcomeKind::Indifferent: return "indifferent";
    case OutcomeKind::Tie: return "tie";
    case OutcomeKind::Conflict: return "conflict";
    case OutcomeKind::ConstraintFailure: return "constraint-failure";
    case OutcomeKind::None: return "none";
  }
  return "?";
}

bool Decision::impasse() const {
  return outcome == OutcomeKind::Tie || outcome == OutcomeKind::Conflict ||
         outcome == OutcomeKind::ConstraintFailure || outcome == OutcomeKind::None;
}

namespace {
// Agents are numbered so an InputRef knows its agent by a number that no
// later agent reuses (an address may be).
std::uint64_t next_agent_serial() {
  static std::atomic<std::uint64_t> n{0};
  return ++n;
}
}  // namespace

Agent::Impl::Impl(NetworkPtr n, AgentOptions o)
    : net(std::move(n)), opts(o), serial(next_agent_serial()), rete(*net, this), decider(*net), rng(o.seed) {
  rete.set_string_order(string_order, this);
  rete.set_beta_index(o.beta_index);
  if (!o.flip_tables) rete.set_flip_tables(false);
  if (o.jit) {
    jit = Jit::compile(*net, jit_error);
    if (jit) rete.set_alpha_code(jit->alpha().data()), rete.set_join_code(jit->joins().data());
  }
  const Network& nw = *net;
  objects.resize(1);
  objects[0].live = true;
  objects[0].attrs.assign(nw.types[0].n_slots, kNil);
  by_type.resize(nw.types.size());
  op_count.assign(nw.operators.size(), 0);
  proposed_pos.assign(nw.operators.size(), kNil);
  proposed.reserve(nw.operators.size());
  sorted_proposed.reserve(nw.operators.size());
  for (const Output& out : nw.outputs) outputs.push_back(out.value);
  default_outputs = outputs;
  index_operators();
  time_slot = nw.find_slot(0, "time");
  cycle_slot = nw.find_slot(0, "cycle");
  if (time_slot != kNil && nw.slots[time_slot].origin != Origin::Builtin) time_slot = kNil;
  if (cycle_slot != kNil && nw.slots[cycle_slot].origin != Origin::Builtin) cycle_slot = kNil;
  find_previous_slots();
  rete.start();
  for (std::uint32_t s = 0; s < nw.types[0].n_slots; ++s)
    if (nw.slots[s].origin == Origin::Memory && nw.slots[s].has_initial) put(0, s, nw.slots[s].initial);
  elaborate();
  d.outcome = OutcomeKind::None;
}

void Agent::Impl::index_operators() {
  const Network& nw = *net;
  op_writes_memory.assign(nw.operators.size(), 0);
  op_named_first.assign(nw.operators.size() + 1, 0);
  op_named_vars.clear();
  for (std::size_t op = 0; op < nw.operators.size(); ++op) {
    const Production& p = nw.productions[nw.operators[op]];
    for (std::uint32_t a = p.first_action; a < p.first_action + p.n_actions; ++a)
      if (nw.actions[a].kind == ActionKind::WriteMemory) op_writes_memory[op] = 1;
    op_named_first[op] = static_cast<std::uint32_t>(op_named_vars.size());
    for (std::uint32_t v = p.first_var + 1; v < p.first_var + p.n_vars; ++v)
      if (nw.vars[v].depth != kNil && !nw.sym(nw.vars[v].name).empty()) op_named_vars.push_back(v);
  }
  op_named_first[nw.operators.size()] = static_cast<std::uint32_t>(op_named_vars.size());
}

void Agent::Impl::find_previous_slots() {
  const Network& nw = *net;
  previous_slot = nw.find_slot(0, "previous");
  since_slot = nw.find_slot(0, "previous-since");
  if (previous_slot == kNil || since_slot == kNil || nw.slots[previous_slot].origin != Origin::Builtin ||
      nw.slots[since_slot].origin != Origin::Builtin || nw.slots[previous_slot].kind != VKind::Enum ||
      nw.slots[previous_slot].ref >= nw.enums.size()) {
    previous_slot = since_slot = kNil;
    return;
  }
  // By name (a .normc may list the enum in any order), in linear time: a
  // base may have thousands of operators.
  const Enum& e = nw.enums[nw.slots[previous_slot].ref];
  std::unordered_map<std::string_view, std::int64_t> value_of;
  for (std::uint32_t k = 0; k < e.n_values; ++k) value_of.emplace(nw.sym(nw.enum_values[e.first_value + k]), k);
  previous_value.assign(nw.operators.size(), -1);
  for (std::uint32_t op = 0; op < nw.operators.size(); ++op) {
    auto it = value_of.find(nw.sym(nw.productions[nw.operators[op]].name));
    if (it != value_of.end()) previous_value[op] = it->second;
  }
}

// An operator was applied: ^previous names it, and ^previous-since moves to
// this cycle's time when it is not the one applied last.
void Agent::Impl::note_applied(std::uint32_t op) {
  if (previous_slot == kNil || op == previous_op || previous_value[op] < 0) return;
  previous_op = op;
  put(0, previous_slot, Val::enum_(net->slots[previous_slot].ref, previous_value[op]));
  put(0, since_slot, Val::real_(time_set ? time : 0.0));
}

void Agent::Impl::on_match(std::uint32_t production, TokenId token, bool added) {
  const Network& nw = *net;
  const Production& p = nw.productions[production];
  if (p.kind == ProdKind::Operator) {
    // The operator number: operators are listed in production order.
    auto it = std::lower_bound(nw.operators.begin(), nw.operators.end(), production);
    std::uint32_t num = static_cast<std::uint32_t>(it - nw.operators.begin());
    if (added) {
      if (op_count[num]++ == 0) {
        proposed_pos[num] = static_cast<std::uint32_t>(proposed.size());
        proposed.push_back(num);
        proposed_dirty = true;
      }
    } else if (--op_count[num] == 0) {
      std::uint32_t at = proposed_pos[num], last = proposed.back();
      proposed[at] = last;
      proposed_pos[last] = at;
      proposed.pop_back();
      proposed_pos[num] = kNil;
      proposed_dirty = true;
    }
    return;
  }
  if (p.kind != ProdKind::Rule) return;
  for (std::uint32_t a = p.first_action; a < p.first_action + p.n_actions; ++a) {
    const Action& ac = nw.actions[a];
    if (ac.kind != ActionKind::WriteDerived) continue;
    Val v = ac.is_var ? rete.binding(token, nw.vars[p.first_var + ac.var]) : ac.value;
    deltas.push_back({ac.target, v, added ? 1 : -1, production});
  }
}

std::uint64_t Agent::Impl::random() {
  std::uint64_t z = (rng += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// ---- working memory ----

void Agent::Impl::put(std::uint32_t obj, std::uint32_t slot, const Val& v) {
  Obj& o = objects[obj];
  put_at(o.attrs[slot - net->types[o.type].first_slot], obj, slot, v);
}

// The state's own slots (^cycle, ^time, each cycle): the state is object 0.
inline void Agent::Impl::put_state(std::uint32_t slot, const Val& v) {
  put_at(objects[0].attrs[slot - net->types[0].first_slot], 0, slot, v);
}

// `w`: the object's entry for the slot.
inline void Agent::Impl::put_at(WmeId& w, std::uint32_t obj, std::uint32_t slot, const Val& v) {
  if (w == kNil) {
    w = rete.add(obj, slot, v);
  } else if (!rete.wme(w).value.same(v)) {
    WmeId old = w;
    w = kNil;  // `modify` may call back into on_match; keep the table consistent
    w = rete.modify(old, v);
  }
}

void Agent::Impl::take(std::uint32_t obj, std::uint32_t slot) {
  Obj& o = objects[obj];
  WmeId& w = o.attrs[slot - net->types[o.type].first_slot];
  if (w == kNil) return;
  WmeId old = w;
  w = kNil;
  rete.remove(old);
}

std::uint32_t Agent::Impl::new_object(std::uint32_t type) {
  std::uint32_t id;
  if (free_obj != kNil) {
    id = free_obj;
    free_obj = objects[id].next_free;
  } else {
    id = static_cast<std::uint32_t>(objects.size());
    objects.emplace_back();
  }
  Obj& o = objects[id];
  o.type = type;
  o.live = true;
  ++o.generation;
  o.attrs.assign(net->types[type].n_slots, kNil);
  by_type[type].push_back(id);
  o.link = rete.add(0, net->types[type].link, Val::object(id));
  return id;
}

void Agent::Impl::drop_object(std::uint32_t id) {
  Obj& o = objects[id];
  for (WmeId& w : o.attrs)
    if (w != kNil) {
      WmeId old = w;
      w = kNil;
      rete.remove(old);
    }
  rete.remove(o.link);
  o.link = kNil;
  o.live = false;
  ++o.generation;
  auto& list = by_type[o.type];
  list.erase(std::find(list.begin(), list.end(), id));
  o.next_free = free_obj;
  free_obj = id;
}

Status Agent::Impl::check_value(std::uint32_t slot, Val& v) const {
  const Network& nw = *net;
  const Slot& s = nw.slots[slot];
  auto name = [&] { return "^" + nw.sym(s.name); };
  if (v.kind == VKind::Int && s.kind == VKind::Real) v = Val::real_(static_cast<double>(v.integer));
  if (v.kind != s.kind) {
    static const char* kinds[] = {"nothing", "a bool", "an int", "a number", "an enum value", "a string", "an object"};
    return Status::fail(name() + " wants " + kinds[static_cast<int>(s.kind)] + ", not " +
                        kinds[static_cast<int>(v.kind)]);
  }
  if (v.kind == VKind::Real && !std::isfinite(v.real))
    return Status::fail(name() + " must be a finite number, not " + (std::isnan(v.real) ? "NaN" : "infinite"));
  if (v.kind == VKind::Enum &&
      (v.aux != s.ref || v.integer < 0 || static_cast<std::uint64_t>(v.integer) >= nw.enums[s.ref].n_values))
    return Status::fail(name() + ": not a value of enum " + nw.sym(nw.enums[s.ref].name));
  if (v.kind == VKind::Bool && v.integer != 0 && v.integer != 1) return Status::fail(name() + ": bad bool");
  if (v.kind == VKind::String &&
      (v.integer < 0 || static_cast<std::size_t>(v.integer) >= nw.symbols.size() + extra_symbols.size()))
    return Status::fail(name() + ": unknown string symbol");
  return {};
}

// Rules fire and retract in waves until nothing changes.
bool Agent::Impl::elaborate() {
  std::uint32_t waves = 0;
  while (!deltas.empty()) {
    if (++waves > opts.max_elaborations) {
      elaboration_error = "runaway rules: still firing after " + std::to_string(opts.max_elaborations) +
                          " elaboration waves (last: rule `" +
                          net->sym(net->productions[deltas.back().production].name) + "`)";
      return false;  // what is pending stays pending: the next cycle goes on from here
    }
    work.swap(deltas);
    for (const Delta& dl : work) {
      std::size_t i = 0;
      while (i < derived.size() && !(derived[i].slot == dl.slot && derived[i].value.same(dl.value))) ++i;
      if (dl.sign > 0) {
        if (std::find(d.fired.begin(), d.fired.end(), dl.production) == d.fired.end())
          d.fired.push_back(dl.production);
        if (i < derived.size()) {
          ++derived[i].support;
        } else {
          derived.push_back({dl.slot, dl.value, kNil, 1});
          derived.back().wme = rete.add(0, dl.slot, dl.value);
        }
      } else if (i < derived.size() && --derived[i].support == 0) {
        WmeId w = derived[i].wme;
        derived[i] = derived.back();
        derived.pop_back();
        rete.remove(w);
      }
    }
    work.clear();
  }
  return true;
}

void Agent::Impl::apply(std::uint32_t op, TokenId instance) {
  const Network& nw = *net;
  const Production& p = nw.productions[nw.operators[op]];
  assign_small(outputs, default_outputs);
  const Action* acts = nw.actions.data() + p.first_action;
  if (!op_writes_memory[op]) {  // outputs only: nothing propagates, the instance stays as it is
    for (std::uint32_t i = 0; i < p.n_actions; ++i)
      if (acts[i].kind == ActionKind::SetOutput)
        outputs[acts[i].target] = acts[i].is_var ? rete.binding(instance, nw.vars[p.first_var + acts[i].var]) : acts[i].value;
    return;
  }
  // Every value is read from the instance before anything is written: a
  // memory write propagates at once and may retract this very instance
  // (`(state ^last m1) --> (state ^last m2) (^gap <dd>)`), after which its
  // token no longer holds <dd>.
  action_values.clear();
  for (std::uint32_t a = p.first_action; a < p.first_action + p.n_actions; ++a) {
    const Action& ac = nw.actions[a];
    action_values.push_back(ac.is_var ? rete.binding(instance, nw.vars[p.first_var + ac.var]) : ac.value);
  }
  for (std::uint32_t i = 0; i < p.n_actions; ++i) {
    const Action& ac = nw.actions[p.first_action + i];
    if (ac.kind == ActionKind::SetOutput) outputs[ac.target] = action_values[i];
    else if (ac.kind == ActionKind::WriteMemory) put(0, ac.target, action_values[i]);
  }
}

// ---- the public face ----

Agent::Agent(NetworkPtr net, AgentOptions opts) : impl_(std::make_unique<Impl>(std::move(net), opts)) {}
Agent::~Agent() = default;

const Network& Agent::network() const { return *impl_->net; }

std::uint32_t Agent::input(std::string_view name) const {
  std::uint32_t t = impl_->net->find_type(name);
  return t == 0 ? kNoId : t;
}

AttrRef Agent::attr(std::string_view input_name, std::string_view a) const {
  std::uint32_t t = input(input_name);
  if (t == kNoId) return {};
  return {impl_->net->find_slot(t, a)};
}

std::uint32_t Agent::output(std::string_view name) const { return impl_->net->find_output(name); }
std::uint32_t Agent::operator_number(std::string_view name) const { return impl_->net->find_operator(name); }
std::string_view Agent::operator_name(std::uint32_t op) const {
  const Network& nw = *impl_->net;
  return op < nw.operators.size() ? std::string_view(nw.sym(nw.productions[nw.operators[op]].name)) : "";
}
std::string_view Agent::output_name(std::uint32_t out) const {
  const Network& nw = *impl_->net;
  return out < nw.outputs.size() ? std::string_view(nw.sym(nw.outputs[out].name)) : "";
}

Val Agent::enum_value(AttrRef a, std::string_view name) const {
  const Network& nw = *impl_->net;
  if (!a.valid() || a.slot >= nw.slots.size() || nw.slots[a.slot].kind != VKind::Enum) return Val::none();
  const Enum& e = nw.enums[nw.slots[a.slot].ref];
  for (std::uint32_t i = 0; i < e.n_values; ++i)
    if (nw.sym(nw.enum_values[e.first_value + i]) == name) return Val::enum_(nw.slots[a.slot].ref, i);
  return Val::none();
}

VKind Agent::attr_kind(AttrRef a) const {
  const Network& nw = *impl_->net;
  return a.valid() && a.slot < nw.slots.size() ? nw.slots[a.slot].kind : VKind::None;
}

VKind Agent::output_kind(std::uint32_t out) const {
  const Network& nw = *impl_->net;
  return out < nw.outputs.size() ? nw.outputs[out].kind : VKind::None;
}

std::uint32_t Agent::operator_count() const {
  return static_cast<std::uint32_t>(impl_->net->operators.size());
}

std::uint32_t Agent::output_count() const { return static_cast<std::uint32_t>(impl_->net->outputs.size()); }

std::string Agent::symbol_text(const Val& v) const {
  const Network& nw = *impl_->net;
  if (v.kind == VKind::Enum && v.aux < nw.enums.size() && v.integer >= 0 &&
      static_cast<std::uint64_t>(v.integer) < nw.enums[v.aux].n_values)
    return nw.sym(nw.enum_values[nw.enums[v.aux].first_value + static_cast<std::uint32_t>(v.integer)]);
  if (v.kind != VKind::String || v.integer < 0) return "";
  auto i = static_cast<std::size_t>(v.integer);
  if (i < nw.symbols.size()) return nw.symbols[i];
  i -= nw.symbols.size();
  return i < impl_->extra_symbols.size() ? impl_->extra_symbols[i] : "";
}

Val Agent::string_value(std::string_view text) {
  Impl& m = *impl_;
  std::uint32_t s = m.net->find_symbol(text);
  if (s != kNil) return Val::string(s);
  for (std::size_t i = 0; i < m.extra_symbols.size(); ++i)
    if (m.extra_symbols[i] == text) return Val::string(static_cast<std::uint32_t>(m.net->symbols.size() + i));
  m.extra_symbols.emplace_back(text);
  return Val::string(static_cast<std::uint32_t>(m.net->symbols.size() + m.extra_symbols.size() - 1));
}

std::string Agent::format(const Val& v, AttrRef a) const {
  const Network& nw = *impl_->net;
  if (v.kind == VKind::String && static_cast<std::size_t>(v.integer) >= nw.symbols.size())
    return "\"" + impl_->extra_symbols[static_cast<std::size_t>(v.integer) - nw.symbols.size()] + "\"";
  DimCode dim = a.valid() && a.slot < nw.slots.size() ? nw.slots[a.slot].dim : 0;
  return nw.format(v, dim);
}

std::string Agent::format_output(std::uint32_t out) const {
  const Network& nw = *impl_->net;
  return nw.format(impl_->outputs[out], nw.outputs[out].dim);
}

Status Agent::add_object(std::string_view input_name, ObjectId* out) {
  Impl& m = *impl_;
  std::uint32_t t = input(input_name);
  if (t == kNoId) return Status::fail("unknown input `" + std::string(input_name) + "`");
  const Slot& link = m.net->slots[m.net->types[t].link];
  if (!link.multiple && !m.by_type[t].empty())
    return Status::fail("input `" + std::string(input_name) + "` is not `multiple`: it has an object already");
  std::uint32_t id = m.new_object(t);
  if (out) *out = id;
  return {};
}

Status Agent::remove_object(ObjectId id) {
  Impl& m = *impl_;
  if (id == 0 || id >= m.objects.size() || !m.objects[id].live) return Status::fail("no such object");
  m.drop_object(id);
  return {};
}

// The checks every update of an input object makes first.
Status Agent::Impl::check_target(ObjectId id, AttrRef a) const {
  if (id == 0 || id >= objects.size() || !objects[id].live) return Status::fail("no such object");
  const ObjType& t = net->types[objects[id].type];
  if (!a.valid() || a.slot < t.first_slot || a.slot >= t.first_slot + t.n_slots)
    return Status::fail("attribute is not one of input `" + net->sym(t.name) + "`");
  return {};
}

// Whether a value of an attribute's kind is one set takes without its
// checks (a finite number; an enum value of the attribute's enum, aux, of
// n_values; a bool of 0 or 1; any int), for a plain update and an InputRef.
static inline bool fits(VKind kind, std::uint32_t aux, std::uint32_t n_values, const Val& v) {
  switch (kind) {
    case VKind::Real: return std::isfinite(v.real);
    case VKind::Enum: return v.aux == aux && static_cast<std::uint64_t>(v.integer) < n_values;  // < 0: huge
    case VKind::Bool: return v.integer == 0 || v.integer == 1;
    case VKind::Int: return true;
    default: return false;
  }
}

// The common update, decided in one pass: a live object's own attribute,
// given a valid value of its kind (no int to number conversion), not
// unique (no scan of the other objects). It passes exactly what the
// checks of `set` pass for such updates (anything else takes those checks,
// which word the errors) and gives the object's entry for the slot.
inline WmeId* Agent::Impl::plain_update(ObjectId id, AttrRef a, const Val& v) {
  if (id == 0 || id >= objects.size()) return nullptr;
  Obj& o = objects[id];
  if (!o.live) return nullptr;
  const Network& nw = *net;
  const ObjType& t = nw.types[o.type];
  std::uint32_t local = a.slot - t.first_slot;
  if (local >= t.n_slots) return nullptr;  // unsigned: below first_slot (and kNoId) too
  const Slot& s = nw.slots[a.slot];
  if (v.kind != s.kind || s.unique) return nullptr;
  const std::uint32_t n_values = v.kind == VKind::Enum ? nw.enums[s.ref].n_values : 0;
  return fits(v.kind, s.ref, n_values, v) ? &o.attrs[local] : nullptr;
}

Status Agent::set(ObjectId id, AttrRef a, const Val& value) {
  Impl& m = *impl_;
  if (WmeId* w = m.plain_update(id, a, value)) {
    m.put_at(*w, id, a.slot, value);
    return {};
  }
  return m.checked_set(id, a, value);
}

// Every other update: the checks, in order, each with its error.
Status Agent::Impl::checked_set(ObjectId id, AttrRef a, const Val& value) {
  const Network& nw = *net;
  if (Status s = check_target(id, a); !s.ok()) return s;
  const ObjType& t = nw.types[objects[id].type];
  Val v = value;
  Status s = check_value(a.slot, v);
  if (!s.ok()) return s;
  const Slot& sl = nw.slots[a.slot];
  if (sl.unique && !(v.kind == VKind::Bool && v.integer == 0)) {
    for (std::uint32_t other : by_type[objects[id].type]) {
      if (other == id) continue;
      WmeId w = objects[other].attrs[a.slot - t.first_slot];
      if (w != kNil && rete.wme(w).value.same(v))
        return Status::fail("^" + nw.sym(sl.name) + " is unique: another " + nw.sym(t.name) + " has it");
    }
  }
  put(id, a.slot, v);
  return {};
}

Status Agent::input_ref(ObjectId id, AttrRef a, InputRef* out) const {
  const Impl& m = *impl_;
  if (Status s = m.check_target(id, a); !s.ok()) return s;
  if (!out) return {};
  const Network& nw = *m.net;
  const Slot& s = nw.slots[a.slot];
  InputRef r;
  r.agent_ = m.serial;
  r.object_ = id;
  r.generation_ = m.objects[id].generation;
  r.slot_ = a.slot;
  r.local_ = a.slot - nw.types[m.objects[id].type].first_slot;
  r.kind_ = s.unique ? VKind::None : s.kind;
  if (s.kind == VKind::Enum) r.aux_ = s.ref, r.n_values_ = nw.enums[s.ref].n_values;
  *out = r;
  return {};
}

Status Agent::set(const InputRef& r, const Val& v) {
  Impl& m = *impl_;
  // A reference of this agent names an object index it has made, so the
  // index is in range; the generation says whether it is the same object.
  if (r.agent_ == m.serial) {
    Impl::Obj& o = m.objects[r.object_];
    if (o.generation == r.generation_ && v.kind == r.kind_ && fits(r.kind_, r.aux_, r.n_values_, v)) {
      m.put_at(o.attrs[r.local_], r.object_, r.slot_, v);
      return {};
    }
  }
  return m.checked_ref_set(r, v);
}

// A reference the fast path did not take: another agent's, a removed
// object's, or a value that needs set's checks (and their errors).
Status Agent::Impl::checked_ref_set(const InputRef& r, const Val& value) {
  if (r.agent_ == 0) return Status::fail("input reference not made by input_ref");
  if (r.agent_ != serial) return Status::fail("input reference of another agent");
  if (objects[r.object_].generation != r.generation_) return Status::fail("no such object");
  return checked_set(r.object_, AttrRef{r.slot_}, value);
}

Status Agent::unset(ObjectId id, AttrRef a) {
  Impl& m = *impl_;
  if (Status s = m.check_target(id, a); !s.ok()) return s;
  m.take(id, a.slot);
  return {};
}

void Agent::set_time(double seconds) {
  impl_->time = seconds;
  impl_->time_set = true;
}

const Decision& Agent::step() {
  Impl& m = *impl_;
  const Network& nw = *m.net;
  auto t0 = m.opts.timing ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  Decision& d = m.d;
  // candidates and involved are assigned below (kept, not cleared, so that a
  // list of the same length is written in place)
  d.bindings.clear();
  d.fired.clear();
  d.error.clear();
  d.selected = kNoId;
  d.by_policy = false;
  d.cycle = ++m.cycle;
  if (m.cycle_slot != kNil) m.put_state(m.cycle_slot, Val::int_(static_cast<std::int64_t>(m.cycle)));
  if (m.time_slot != kNil) m.put_state(m.time_slot, Val::real_(m.time_set ? m.time : 0.0));

  if (!m.elaborate()) {
    d.candidates.clear();
    d.involved.clear();
    d.error = m.elaboration_error;
    d.outcome = OutcomeKind::None;
    m.holding = kNoId;
    d.nanos = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
    return d;
  }
  if (m.proposed_dirty) {
    assign_small(m.sorted_proposed, m.proposed);
    sort_small(m.sorted_proposed);
    m.proposed_dirty = false;
    ++m.proposed_epoch;
  }
  assign_small(d.candidates, m.sorted_proposed);
  d.outcome = m.decider.decide(
      d.candidates, m.proposed_epoch,
      [&](std::uint32_t prod) { return m.rete.token_count(nw.productions[prod].node) > 0; }, d.involved, m.weights);

  std::uint32_t chosen = kNoId;
  switch (d.outcome) {
    case OutcomeKind::Selected: chosen = d.involved[0]; break;
    case OutcomeKind::Indifferent: {
      // The operator already selected stays while it is one of the
      // indifferent winners: Soar removes it from the slot only when the
      // preferences no longer name it among them
      // (decision_consistent_with_current_preferences), so it draws anew
      // only then.
      if (std::find(d.involved.begin(), d.involved.end(), m.holding) != d.involved.end()) {
        chosen = m.holding;
        break;
      }
      // Soar's softmax over the numeric indifferences (0 where there is
      // none); uniform when there are none.
      double mx = *std::max_element(m.weights.begin(), m.weights.end());
      double total = 0;
      for (double& w : m.weights) total += (w = std::exp(w - mx));
      double u = static_cast<double>(m.random() >> 11) * 0x1.0p-53 * total;
      std::size_t i = 0;
      while (i + 1 < m.weights.size() && u >= m.weights[i]) u -= m.weights[i++];
      chosen = d.involved[i];
      break;
    }
    case OutcomeKind::Tie:
      if (nw.policies.tie == Policies::Tie::First) {
        chosen = d.involved[0];
        d.by_policy = true;
      } else if (nw.policies.tie == Policies::Tie::Error) {
        d.error = "tie impasse (on tie error)";
      } else {
        d.by_policy = true;  // keep-previous (the default): the outputs stay by the policy
      }
      break;
    case OutcomeKind::Conflict:
      if (nw.policies.conflict == Policies::Conflict::Error) d.error = "conflict impasse (on conflict error)";
      else d.by_policy = true;  // keep-previous
      break;
    case OutcomeKind::None:
      if (nw.policies.none_keep_previous) {
        d.by_policy = true;
      } else if (nw.policies.none_behavior) {
        for (std::size_t i = 0; i < m.outputs.size(); ++i) m.outputs[i] = nw.outputs[i].value;
        for (std::uint32_t a = nw.policies.none_first_action;
             a < nw.policies.none_first_action + nw.policies.none_n_actions; ++a)
          m.outputs[nw.actions[a].target] = nw.actions[a].value;
        d.by_policy = true;
      }
      break;
    case OutcomeKind::ConstraintFailure: break;
  }
  // An impasse empties Soar's slot: after it, the next winner is drawn anew.
  bool in_slot = d.outcome == OutcomeKind::Selected || d.outcome == OutcomeKind::Indifferent;
  m.holding = in_slot ? chosen : kNoId;
  if (in_slot) d.involved.clear();
  if (chosen != kNoId) {
    const Production& p = nw.productions[nw.operators[chosen]];
    TokenId inst = m.rete.oldest_token(p.node);
    for (std::uint32_t i = m.op_named_first[chosen]; i < m.op_named_first[chosen + 1]; ++i) {
      const Var& var = nw.vars[m.op_named_vars[i]];
      d.bindings.push_back({nw.sym(var.name), m.rete.binding(inst, var)});
    }
    d.selected = chosen;
    m.apply(chosen, inst);
    m.note_applied(chosen);
    if (!m.elaborate()) d.error = m.elaboration_error;
  }
  if (m.opts.timing)
    d.nanos = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
  return d;
}

const Decision& Agent::last() const { return impl_->d; }
const std::vector<Val>& Agent::outputs() const { return impl_->outputs; }
std::uint32_t Agent::instance_count(std::uint32_t production) const {
  const Network& nw = *impl_->net;
  return production < nw.productions.size() ? impl_->rete.token_count(nw.productions[production].node) : 0;
}
std::uint32_t Agent::live_elements() const { return impl_->rete.live_wmes(); }
std::uint32_t Agent::live_tokens() const { return impl_->rete.live_tokens(); }
std::uint64_t Agent::token_activity() const { return impl_->rete.token_activity(); }
std::uint64_t Agent::alpha_tests() const { return impl_->rete.alpha_tests(); }

}  // namespace norm::rt

namespace norm::rt {
const std::string& Agent::jit_error() const {
  return impl_->jit_error;
}
std::size_t Agent::jit_compiled() const {
  return impl_->jit ? impl_->jit->compiled() : 0;
}
std::size_t Agent::jit_compiled_joins() const {
  return impl_->jit ? impl_->jit->compiled_joins() : 0;
}
double Agent::jit_compile_ms() const {
  return impl_->jit ? impl_->jit->compile_ms() : 0;
}
}  // namespace norm::rt
