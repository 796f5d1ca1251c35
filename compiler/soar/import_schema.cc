// The schema of an imported agent: from a norm module (`--schema`), or
// inferred from the values the productions test and write.
#include <fmt/format.h>

#include <algorithm>

#include "compiler/sema/units.h"
#include "compiler/soar/import_model.h"

namespace norm::soar {

AttrInfo& Importer::state_attr(const std::string& name) {
  if (!state_.count(name)) state_order_.push_back(name);
  return state_[name];
}

AttrInfo& Importer::output_attr(const std::string& name) {
  if (!outputs_.count(name)) output_order_.push_back(name);
  return outputs_[name];
}

InputInfo& Importer::input(const std::string& name) {
  if (!inputs_.count(name)) input_order_.push_back(name);
  return inputs_[name];
}

namespace {

AttrInfo from_type(const Program& p, const Type& t) {
  AttrInfo a;
  a.from_schema = true;
  a.kind = t.kind;
  a.dim = t.dim;
  if (t.kind == TypeKind::Enum) {
    a.enum_name = p.enums[t.id].name;
    a.enum_values = p.enums[t.id].values;
  }
  return a;
}

bool is_module_path(const std::string& s) {
  return s.find('/') == std::string::npos && (s.size() < 5 || s.compare(s.size() - 5, 5, ".norm") != 0);
}

}  // namespace

bool Importer::load_schema() {
  if (opts_.schema.empty()) return true;
  schema_ = is_module_path(opts_.schema)
                ? compile_source("<schema>", "import " + opts_.schema + "\n", sm_, diags_, opts_.compile)
                : compile_file(opts_.schema, sm_, diags_, opts_.compile);
  if (!schema_) return false;
  const Program& p = *schema_;
  for (const Attribute& link : p.types[kStateType].attrs) {
    if (link.origin == AttrOrigin::Input && link.type.kind == TypeKind::Object) {
      InputInfo& in = input(link.name);
      in.from_schema = true;
      in.multiple = link.multiple;
      for (const Attribute& a : p.types[link.type.id].attrs) {
        in.order.push_back(a.name);
        AttrInfo& info = in.attrs[a.name] = from_type(p, a.type);
        info.unique = a.unique;
        info.optional = a.optional;
      }
    } else if (link.origin == AttrOrigin::Derived || link.origin == AttrOrigin::Memory) {
      AttrInfo& info = state_attr(link.name) = from_type(p, link.type);
      info.derived = link.origin == AttrOrigin::Derived;
      info.memory = link.origin == AttrOrigin::Memory;
    }
  }
  for (const Output& o : p.outputs) output_attr(o.name) = from_type(p, o.type);
  return true;
}

void Importer::observe_test(const Test& t, AttrInfo& a) {
  auto see = [&](const Sym& s) {
    if (s.is_number()) {
      a.numbers = true;
      a.floats = a.floats || s.kind == Sym::Kind::Float;
    } else if (s.kind == Sym::Kind::Symbol) {
      if (std::find(a.symbols.begin(), a.symbols.end(), s.text) == a.symbols.end()) a.symbols.push_back(s.text);
    } else if (s.kind == Sym::Kind::String) {
      a.strings = true;
    }
    if (!a.loc.known()) a.loc = s.loc;
  };
  switch (t.kind) {
    case Test::Kind::Plain: see(t.operand); break;
    case Test::Kind::Relation:
      if (t.rel != "<>" && t.rel != "=" && t.rel != "<=>") a.ordered = true;
      see(t.operand);
      break;
    case Test::Kind::Disjunction:
      for (const Sym& s : t.disjuncts) see(s);
      break;
    case Test::Kind::Conjunction:
      for (const Test& k : t.conjuncts) observe_test(k, a);
      break;
  }
}

// The attribute a triple reads: nullptr for the structure (io, operator,
// the exporter's own attributes), which no schema declares.
AttrInfo* Importer::attr_at(const Role& role, const std::string& attr, Loc loc) {
  using K = Role::Kind;
  if (attr.find('*') != std::string::npos) return nullptr;
  if (role.kind == K::State) {
    static const std::set<std::string> skip = {"io", "operator", "superstate", "type", "name", "previous",
                                               "previous-since"};
    if (skip.count(attr)) return nullptr;
    return &state_attr(attr);
  }
  if (role.kind == K::Object) {
    if (schema_ && !inputs_.count(role.input))
      throw Untranslated{loc, fmt::format("the schema has no input `{}`", role.input)};
    InputInfo& in = input(role.input);
    if (in.from_schema && !in.attrs.count(attr))
      throw Untranslated{loc, fmt::format("the schema's input `{}` has no attribute `^{}`", role.input, attr)};
    if (!in.attrs.count(attr)) in.order.push_back(attr);
    return &in.attrs[attr];
  }
  if (role.kind == K::OutputLink) {
    if (schema_ && !outputs_.count(attr)) throw Untranslated{loc, fmt::format("the schema has no output `^{}`", attr)};
    return &output_attr(attr);
  }
  return nullptr;
}

// Walks every condition with its roles (a negation's own variables too) and
// records the values each attribute is tested against.
void Importer::observe(Rule& r) {
  // An input of which one production binds two objects is `multiple`.
  std::map<std::string, std::set<std::string>> objects;
  for (const NCond& c : r.lhs)
    if (c.kind == Condition::Kind::Positive)
      for (const Triple& t : c.triples)
        if (r.roles.count(t.id) && r.roles.at(t.id).kind == Role::Kind::InputLink)
          for (const ValueTest& v : t.values)
            if (v.test.kind == Test::Kind::Plain) objects[t.attr].insert(v.test.operand.text);
  std::vector<std::pair<const NCond*, std::map<std::string, Role>>> todo;
  for (const NCond& c : r.lhs) todo.push_back({&c, r.roles});
  while (!todo.empty()) {
    auto [c, roles] = todo.back();
    todo.pop_back();
    for (const NCond& k : c->conj) todo.push_back({&k, roles});
    for (const Triple& t : c->triples)
      for (const ValueTest& v : t.values)
        if (roles.count(t.id) && v.test.kind == Test::Kind::Plain && v.test.operand.kind == Sym::Kind::Var)
          if (auto role = child_role(roles.at(t.id), t.attr, v.acceptable, r.ids.count(v.test.operand.text) > 0);
              role && !roles.count(v.test.operand.text))
            roles[v.test.operand.text] = *role;
    for (const Triple& t : c->triples) {
      auto role = roles.find(t.id);
      if (role == roles.end()) continue;
      bool object_link = t.values.size() == 1 && t.values[0].test.kind == Test::Kind::Plain &&
                         roles.count(t.values[0].test.operand.text);
      if (role->second.kind == Role::Kind::InputLink && t.attr != "time" && t.attr != "cycle" && !object_link &&
          !t.absent) {
        AttrInfo* a = attr_at(Role{Role::Kind::Object, "input-link"}, t.attr, t.loc);
        for (const ValueTest& v : t.values) observe_test(v.test, *a);
        continue;
      }
      if (role->second.kind == Role::Kind::InputLink && t.attr != "time" && t.attr != "cycle") {
        if (schema_ && !inputs_.count(t.attr))
          throw Untranslated{t.loc, fmt::format("the schema has no input `{}`", t.attr)};
        input(t.attr);
        continue;
      }
      AttrInfo* a = attr_at(role->second, t.attr, t.loc);
      if (!a) continue;
      if (t.absent) a->optional = true;  // `-^attr`: perception may leave it out
      for (const ValueTest& v : t.values) observe_test(v.test, *a);
    }
  }
  for (const auto& [name, vars] : objects)
    if (vars.size() > 1 && inputs_.count(name) && !inputs_[name].from_schema) inputs_[name].multiple = true;
}

// The values operators and rules write: outputs, memory, derived attributes.
void Importer::observe_writes() {
  auto see = [&](AttrInfo& a, const RhsValue& v, const std::string& output) {
    if (v.is_call || v.value.kind == Sym::Kind::Var) return;
    Test t;
    t.operand = v.value;
    observe_test(t, a);
    if (!output.empty() && !first_output_.count(output)) first_output_[output] = v.value;
  };
  for (const auto& [op, list] : apply_outputs_)
    for (const auto& [attr, v] : list) see(output_attr(attr), v, "");
  for (const auto& [op, list] : apply_memory_)
    for (const auto& [attr, v] : list) see(state_attr(attr), v, "");
  for (const Rule& r : rules_) {
    if (r.consumed || (r.kind != Rule::Kind::Elaborate && r.kind != Rule::Kind::Propose)) continue;
    for (const Action& a : r.sp->actions) {
      if (a.is_call) continue;
      for (const Action::Attr& at : a.attrs) {
        const std::string& attr = at.path[0].text;
        for (const RhsPref& v : at.values) {
          if (r.kind == Rule::Kind::Elaborate && a.id.text == r.state && attr.find('*') == std::string::npos) {
            state_attr(attr).derived = true;
            see(state_attr(attr), v.value, "");
          } else if (r.kind == Rule::Kind::Propose && param_output_.count(attr)) {
            see(output_attr(param_output_[attr]), v.value, param_output_[attr]);
          } else if (r.kind == Rule::Kind::Propose && param_memory_.count(attr)) {
            see(state_attr(param_memory_[attr]), v.value, "");
          }
        }
      }
    }
  }
}

namespace {

std::string other_value(const std::vector<std::string>& values) {
  std::string other = "other";
  while (std::find(values.begin(), values.end(), other) != values.end()) other += "-value";
  return other;
}

}  // namespace

void Importer::settle_types() {
  auto settle = [&](AttrInfo& a, const std::string& name) {
    if (a.from_schema) return;
    bool boolean = !a.symbols.empty() && std::all_of(a.symbols.begin(), a.symbols.end(), [](const std::string& s) {
      return s == "true" || s == "false";
    });
    if (a.strings) a.kind = TypeKind::String;
    else if (boolean && !a.numbers) a.kind = TypeKind::Bool;
    else if (!a.symbols.empty() && !a.numbers) {
      a.kind = TypeKind::Enum;
      a.enum_name = name;
      a.enum_values = a.symbols;
    } else if (a.numbers && !a.floats && !a.ordered) a.kind = TypeKind::Int;
    else a.kind = TypeKind::Real;
  };
  std::set<std::string> enum_names;
  if (schema_)
    for (const EnumType& e : schema_->enums) enum_names.insert(e.name);
  auto enum_name = [&](const std::string& base) {
    std::string n = base;
    for (int k = 2; enum_names.count(n); ++k) n = fmt::format("{}-{}", base, k);
    enum_names.insert(n);
    return n;
  };
  for (const std::string& in : input_order_)
    for (const std::string& attr : inputs_[in].order) {
      AttrInfo& a = inputs_[in].attrs[attr];
      settle(a, attr);
      if (a.from_schema || a.kind != TypeKind::Enum) continue;
      a.enum_name = enum_name(attr);
      // Perception may hold a symbol no production names: one more value stands for all of them.
      a.enum_values.push_back(other_value(a.enum_values));
    }
  for (const std::string& s : state_order_) {
    AttrInfo& a = state_[s];
    settle(a, s);
    if (a.from_schema || a.kind != TypeKind::Enum) continue;
    a.enum_name = enum_name(s);
    // Tested but written by no production read here (an operator left out, or
    // code elsewhere): it may hold a symbol these productions never name.
    if (!a.derived && !a.memory) a.enum_values.push_back(other_value(a.enum_values));
  }
  for (const auto& [attr, sym] : initial_) state_[attr].initial = value(sym, state_[attr]);
  for (const std::string& o : output_order_) {
    settle(outputs_[o], o);
    if (!outputs_[o].from_schema && outputs_[o].kind == TypeKind::Enum) outputs_[o].enum_name = enum_name(o);
    if (first_output_.count(o)) outputs_[o].first_value = value(first_output_.at(o), outputs_[o]);
  }
}

namespace {

std::string type_name(const AttrInfo& a) {
  switch (a.kind) {
    case TypeKind::Bool: return "bool";
    case TypeKind::Int: return "int";
    case TypeKind::Real: return dim_name(a.dim);
    case TypeKind::Enum: return a.enum_name;
    case TypeKind::String: return "string";
    case TypeKind::Object: return "object";
  }
  return "number";
}

std::string enum_decl(const AttrInfo& a) {
  std::string s = "enum " + a.enum_name + " {";
  for (const std::string& v : a.enum_values) s += " " + v;
  return s + " }\n";
}

}  // namespace

std::string Importer::declarations() const {
  std::string s;
  if (schema_) s += "import " + (opts_.schema_import.empty() ? opts_.schema : opts_.schema_import) + "\n";
  std::string enums, inputs, derived, memory, outputs, unwritten;
  for (const std::string& name : input_order_) {
    const InputInfo& in = inputs_.at(name);
    if (in.from_schema) continue;
    inputs += fmt::format("input {}{} {{", name, in.multiple ? " multiple" : "");
    for (const std::string& attr : in.order) {
      const AttrInfo& a = in.attrs.at(attr);
      if (a.kind == TypeKind::Enum) enums += enum_decl(a);
      inputs += fmt::format(" ^{} {}{}", attr, type_name(a), a.optional ? " optional" : "");
    }
    inputs += " }\n";
  }
  for (const std::string& name : state_order_) {
    const AttrInfo& a = state_.at(name);
    if (a.from_schema) continue;
    if (a.kind == TypeKind::Enum) enums += enum_decl(a);
    std::string decl = fmt::format(" ^{} {}", name, type_name(a));
    if (a.initial) decl += " = " + *a.initial;
    (a.memory ? memory : a.derived ? derived : unwritten) += decl;
  }
  for (const std::string& name : output_order_) {
    const AttrInfo& a = outputs_.at(name);
    if (a.from_schema) continue;
    if (a.kind == TypeKind::Enum) enums += enum_decl(a);
    std::string def = a.first_value;
    if (def.empty()) def = a.kind == TypeKind::Enum ? a.enum_values.front() : a.kind == TypeKind::Bool ? "false" : "0";
    outputs += fmt::format("  ^{} {} = {}   # the default: the first value an apply rule writes\n", name,
                           type_name(a), def);
  }
  if (!inputs.empty() || !enums.empty())
    s += "# The schema, inferred from the attributes the productions test: check the types, and mark an\n"
         "# input `multiple` where the input-link holds several of it.\n";
  s += enums;
  s += inputs;
  if (!derived.empty()) s += "derived {" + derived + " }\n";
  if (!memory.empty()) s += "memory {" + memory + " }\n";
  if (!unwritten.empty())
    s += "# Tested, but written by no production read here: memory, which may hold any value or none.\n"
         "memory {" + unwritten + " }\n";
  if (!outputs.empty()) s += "output {\n" + outputs + "}\n";
  return s + "\n";
}

}  // namespace norm::soar
