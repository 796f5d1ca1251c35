#include "experiment/binding.h"

#include <fmt/format.h>

#include <array>

#include "runtime/network.h"

namespace norm::exp {
namespace {

constexpr std::array<const char*, 4> kTopology = {"open", "corridor", "nearing-intersection",
                                                  "on-intersection"};
constexpr std::array<const char*, 2> kDensity = {"sparse", "crowded"};
constexpr std::array<const char*, 5> kInteraction = {"following", "arrived", "crossing", "in-queue",
                                                     "lost"};

struct Checker {
  const rt::Agent& agent;
  const rt::Network& net;
  const std::string& file;
  std::vector<std::string>& errors;

  void fail(const std::string& msg) { errors.push_back(file + ": error: " + msg); }

  // An input attribute perception fills: it must have the kind perception writes.
  rt::AttrRef attr(const char* input, const char* name, rt::VKind kind, const char* kind_text) {
    rt::AttrRef a = agent.attr(input, name);
    if (!a.valid()) return a;
    if (net.slots[a.slot].kind != kind) {
      fail(fmt::format("`{} ^{}` must be {} (perception provides it so)", input, name, kind_text));
      return {};
    }
    return a;
  }

  template <std::size_t N>
  void enum_values(const char* input, const char* name, const std::array<const char*, N>& names,
                   rt::AttrRef& out_attr, std::vector<rt::Val>& out) {
    rt::AttrRef a = attr(input, name, rt::VKind::Enum, "an enum");
    if (!a.valid()) return;
    out_attr = a;
    out.clear();
    std::string missing;
    for (const char* n : names) {
      rt::Val v = agent.enum_value(a, n);
      if (v.kind == rt::VKind::None)
        missing += fmt::format("{}`{}`", missing.empty() ? "" : ", ", n);
      out.push_back(v);
    }
    if (!missing.empty()) {
      const rt::Enum& e = net.enums[net.slots[a.slot].ref];
      fail(fmt::format("enum `{}` (of `{} ^{}`) has no value {}, which perception reports",
                       net.sym(e.name), input, name, missing));
      out_attr = {};
    }
  }
};

bool provided(const std::string& input, const std::string& attr) {
  if (input == "environment") return attr == "topology" || attr == "density";
  if (input == "agent")
    return attr == "id" || attr == "distance" || attr == "interaction" || attr == "target";
  return false;
}

}  // namespace

bool PerceptionBinding::bind(rt::Agent& agent, const std::string& name,
                             std::vector<std::string>& errors) {
  const rt::Network& net = agent.network();
  std::size_t before = errors.size();
  Checker c{agent, net, name, errors};
  // Every input attribute the program reads must be one perception fills.
  for (std::uint32_t t = 1; t < net.types.size(); ++t) {
    const rt::ObjType& ty = net.types[t];
    const std::string& input = net.sym(ty.name);
    for (std::uint32_t s = ty.first_slot; s < ty.first_slot + ty.n_slots; ++s) {
      const rt::Slot& sl = net.slots[s];
      if (sl.origin != rt::Origin::Input || sl.optional) continue;
      if (input != "environment" && input != "agent")
        c.fail(fmt::format(
            "input `{}` is not one perception provides (it provides `environment` and `agent`)",
            input));
      else if (!provided(input, net.sym(sl.name)))
        c.fail(
            fmt::format("`{} ^{}` is not an attribute perception provides (it is not `optional`)",
                        input, net.sym(sl.name)));
      if (input != "environment" && input != "agent") break;
    }
  }
  c.enum_values("environment", "topology", kTopology, topology_.attr, topology_.values);
  c.enum_values("environment", "density", kDensity, density_.attr, density_.values);
  c.enum_values("agent", "interaction", kInteraction, interaction_.attr, interaction_.values);
  id_ = c.attr("agent", "id", rt::VKind::Int, "an int");
  distance_ = c.attr("agent", "distance", rt::VKind::Real, "a length");
  target_ = c.attr("agent", "target", rt::VKind::Bool, "a bool");
  has_agents_ = agent.input("agent") != rt::kNoId;

  out_speed_ = agent.output("max-speed");
  if (out_speed_ == rt::kNoId || net.outputs[out_speed_].kind != rt::VKind::Real)
    c.fail("the program has no `^max-speed` output of type speed: the navigator needs one");
  out_follow_ = agent.output("follow-distance");
  if (out_follow_ != rt::kNoId && net.outputs[out_follow_].kind != rt::VKind::Real)
    c.fail("output `^follow-distance` must be a length");
  out_waypoint_ = agent.output("waypoint");
  if (out_waypoint_ != rt::kNoId) {
    const rt::Output& o = net.outputs[out_waypoint_];
    bool ok = o.kind == rt::VKind::Enum;
    if (ok) {
      const rt::Enum& e = net.enums[o.ref];
      for (std::uint32_t k = 0; k < e.n_values; ++k) {
        const std::string& v = net.sym(net.enum_values[e.first_value + k]);
        if (v == "behind")
          behind_ = rt::Val::enum_(o.ref, k);
        else if (v == "in-front")
          in_front_ = rt::Val::enum_(o.ref, k);
        else
          ok = false;
      }
    }
    if (!ok) c.fail("output `^waypoint` must be an enum of `behind` and `in-front`");
  }
  if (errors.size() != before) return false;
  if (agent.input("environment") != rt::kNoId) {
    rt::Status s = agent.add_object("environment", &env_);
    if (!s.ok()) return c.fail(s.error), false;
  }
  return true;
}

rt::Status PerceptionBinding::write(rt::Agent& agent, const sim::Percept& p) {
  if (env_ != rt::kNoId) {
    if (topology_.attr.valid())
      if (rt::Status s =
              agent.set(env_, topology_.attr, topology_.values[static_cast<std::size_t>(p.topology)]);
          !s.ok())
        return s;
    if (density_.attr.valid())
      if (rt::Status s = agent.set(env_, density_.attr, density_.values[p.crowded ? 1 : 0]);
          !s.ok())
        return s;
  }
  if (!has_agents_) return {};
  ++stamp_;
  // Removals first, so a unique value (the target) can move to a new object.
  for (const sim::PerceivedAgent& a : p.agents) {
    auto id = static_cast<std::size_t>(a.id);
    if (id >= objects_.size()) objects_.resize(id + 1, rt::kNoId), seen_.resize(id + 1, 0);
    seen_[id] = stamp_;
  }
  for (std::size_t id = 0; id < objects_.size(); ++id)
    if (objects_[id] != rt::kNoId && seen_[id] != stamp_) {
      if (rt::Status s = agent.remove_object(objects_[id]); !s.ok()) return s;
      objects_[id] = rt::kNoId;
    }
  for (const sim::PerceivedAgent& a : p.agents) {
    rt::ObjectId& o = objects_[static_cast<std::size_t>(a.id)];
    bool fresh = o == rt::kNoId;
    if (fresh) {
      if (rt::Status s = agent.add_object("agent", &o); !s.ok()) return s;
      if (id_.valid())
        if (rt::Status s = agent.set(o, id_, rt::Val::int_(a.id)); !s.ok()) return s;
    }
    if (target_.valid())
      if (rt::Status s = agent.set(o, target_, rt::Val::boolean(a.target)); !s.ok()) return s;
    if (distance_.valid())
      if (rt::Status s = agent.set(o, distance_, rt::Val::real_(a.distance)); !s.ok()) return s;
    if (interaction_.attr.valid())
      if (rt::Status s =
              agent.set(o, interaction_.attr, interaction_.values[static_cast<std::size_t>(a.interaction)]);
          !s.ok())
        return s;
  }
  return {};
}

NavSettings PerceptionBinding::read(const rt::Agent& agent) const {
  NavSettings n;
  const std::vector<rt::Val>& out = agent.outputs();
  if (out_speed_ != rt::kNoId && out[out_speed_].kind == rt::VKind::Real)
    n.max_speed = out[out_speed_].real;
  if (out_follow_ != rt::kNoId && out[out_follow_].kind == rt::VKind::Real)
    n.follow_distance = out[out_follow_].real;
  if (out_waypoint_ != rt::kNoId && out[out_waypoint_].same(in_front_))
    n.waypoint = nav::WaypointMode::InFront;
  return n;
}

}  // namespace norm::exp
