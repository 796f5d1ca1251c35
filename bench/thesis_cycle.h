// The thesis cycle of the benchmarks (norm_runtime_bench's cycle/thesis,
// norm_soar_bench, norm_thesis_cycles): a perception sequence in which the
// followed person walks away and back, two others move and the environment
// changes now and then (the same frames in every benchmark, so their cycles
// can be compared), and the six input updates a cycle makes of it.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "norm/agent.h"

namespace norm::bench {

struct ThesisFrame {
  double target_distance, d2, d3;  // m: the followed person, two others
  int interaction;                 // 0 following, 1 arrived, 3 in-queue
  int topology;                    // open, corridor, nearing-intersection, on-intersection
  int density;                     // sparse, crowded
};

inline std::vector<ThesisFrame> thesis_frames(std::size_t n) {
  std::vector<ThesisFrame> out;
  std::uint64_t s = 12345;
  auto rnd = [&] {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<double>(s % 10000) / 10000.0;
  };
  double d = 2;
  int topo = 0, dens = 0, inter = 0;
  for (std::size_t i = 0; i < n; ++i) {
    d = std::clamp(d + (rnd() - 0.5) * 0.6, 0.3, 8.0);
    if (i % 40 == 0) topo = static_cast<int>(rnd() * 4) % 4;
    if (i % 25 == 0) dens = rnd() < 0.3;
    if (i % 60 == 0) inter = rnd() < 0.8 ? 0 : rnd() < 0.5 ? 1 : 3;
    out.push_back({d, 1 + 5 * rnd(), 1 + 5 * rnd(), inter, topo, dens});
  }
  return out;
}

// What a per-cycle figure includes besides the cycle: an empty timed
// interval (two clock reads), its median over 100,000 in the same run.
inline double timer_median_ns() {
  std::vector<double> ns(100000);
  for (double& x : ns) {
    auto t0 = std::chrono::steady_clock::now();
    auto t1 = std::chrono::steady_clock::now();
    x = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

// The thesis base's inputs in an agent: the environment and `people`
// people, the first one followed. set() is the cycle's six updates, through
// InputRefs made once (as Soar's side updates the WMEs it holds), or with
// by_attr by object id and AttrRef (every update checks the object and the
// schema).
class ThesisInputs {
 public:
  static constexpr const char* kTopologies[] = {"open", "corridor", "nearing-intersection", "on-intersection"};
  static constexpr const char* kInteractions[] = {"following", "arrived", "crossing", "in-queue"};
  static constexpr const char* kDensities[] = {"sparse", "crowded"};

  // An empty string when the agent took every object and value.
  ThesisInputs(rt::Agent& agent, std::size_t people, std::string& error, bool by_attr = false)
      : agent_(agent), people_(people), by_attr_(by_attr) {
    topo_ = agent.attr("environment", "topology");
    dens_ = agent.attr("environment", "density");
    dist_ = agent.attr("agent", "distance");
    inter_ = agent.attr("agent", "interaction");
    for (int i = 0; i < 4; ++i) topo_v_[i] = agent.enum_value(topo_, kTopologies[i]);
    for (int i = 0; i < 4; ++i) inter_v_[i] = agent.enum_value(inter_, kInteractions[i]);
    for (int i = 0; i < 2; ++i) dens_v_[i] = agent.enum_value(dens_, kDensities[i]);
    auto check = [&](const rt::Status& s) {
      if (!s.ok() && error.empty()) error = s.error;
    };
    check(agent.add_object("environment", &env_));
    rt::AttrRef id = agent.attr("agent", "id"), target = agent.attr("agent", "target");
    for (std::size_t k = 0; k < people_.size(); ++k) {
      check(agent.add_object("agent", &people_[k]));
      check(agent.set(people_[k], id, rt::Val::int_(static_cast<std::int64_t>(k + 1))));
      check(agent.set(people_[k], target, rt::Val::boolean(k == 0)));
      check(agent.set(people_[k], inter_, inter_v_[k == 0 ? 0 : 2]));
      check(agent.set(people_[k], dist_, rt::Val::real_(1.0 + static_cast<double>(k % 7))));
    }
    const std::size_t n = people_.size();
    check(agent.input_ref(env_, topo_, &topo_r_));
    check(agent.input_ref(env_, dens_, &dens_r_));
    check(agent.input_ref(people_[0], inter_, &inter_r_));
    for (std::size_t k = 0; k < 3; ++k) check(agent.input_ref(people_[k % n], dist_, &dist_r_[k]));
  }
  void set(const ThesisFrame& f) {
    if (by_attr_) return set_by_attr(f);
    agent_.set(topo_r_, topo_v_[f.topology]);
    agent_.set(dens_r_, dens_v_[f.density]);
    agent_.set(dist_r_[0], rt::Val::real_(f.target_distance));
    agent_.set(inter_r_, inter_v_[f.interaction]);
    agent_.set(dist_r_[1], rt::Val::real_(f.d2));
    agent_.set(dist_r_[2], rt::Val::real_(f.d3));
  }

 private:
  void set_by_attr(const ThesisFrame& f) {
    const std::size_t n = people_.size();
    agent_.set(env_, topo_, topo_v_[f.topology]);
    agent_.set(env_, dens_, dens_v_[f.density]);
    agent_.set(people_[0], dist_, rt::Val::real_(f.target_distance));
    agent_.set(people_[0], inter_, inter_v_[f.interaction]);
    agent_.set(people_[1 % n], dist_, rt::Val::real_(f.d2));
    agent_.set(people_[2 % n], dist_, rt::Val::real_(f.d3));
  }

  rt::Agent& agent_;
  rt::AttrRef topo_, dens_, dist_, inter_;
  rt::Val topo_v_[4], inter_v_[4], dens_v_[2];
  rt::ObjectId env_ = 0;
  std::vector<rt::ObjectId> people_;
  bool by_attr_;
  rt::InputRef topo_r_, dens_r_, inter_r_, dist_r_[3];  // dist_r_: the followed person, two others
};

}  // namespace norm::bench
