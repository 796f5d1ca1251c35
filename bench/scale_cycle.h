// The scale benchmarks' inputs (norm_runtime_bench's cycle/ops:..., and
// norm_scale_cycles for instruction and cache-miss counts): a generated
// base's environment (8 enums) and 20 people with 6 numbers each, 168
// input values, and the changes of a cycle: a number drifts by 0.1 m, an
// enum takes a random value. The same sequence in both, so their cycles
// can be compared.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "norm/agent.h"

namespace norm::bench {

class ScaleInputs {
 public:
  explicit ScaleInputs(rt::Agent& agent) : agent_(agent) {
    agent.add_object("env", &env_);
    for (std::size_t e = 0; e < 8; ++e) enums_.push_back(agent.attr("env", "e" + std::to_string(e)));
    for (std::size_t n = 0; n < 6; ++n) nums_.push_back(agent.attr("agent", "n" + std::to_string(n)));
    kind_ = agent.attr("agent", "kind");
    rt::AttrRef target = agent.attr("agent", "target");
    for (std::size_t e = 0; e < 8; ++e) agent.set(env_, enums_[e], agent.enum_value(enums_[e], "v0"));
    people_.resize(20);
    values_.resize(20 * 6);
    for (std::size_t k = 0; k < 20; ++k) {
      agent.add_object("agent", &people_[k]);
      agent.set(people_[k], target, rt::Val::boolean(k == 0));
      agent.set(people_[k], kind_, agent.enum_value(kind_, "v" + std::to_string(k % 6)));
      for (std::size_t n = 0; n < 6; ++n) {
        values_[k * 6 + n] = 1.0 + static_cast<double>(k % 5);
        agent.set(people_[k], nums_[n], rt::Val::real_(values_[k * 6 + n]));
      }
    }
  }
  // One of the 168 values changes; others_only: only people other than the
  // followed one (inputs no operator's match depends on).
  void change(bool others_only) {
    std::uint64_t which = others_only ? 16 + rnd(152) : rnd(168);
    if (which < 8) {
      agent_.set(env_, enums_[which], agent_.enum_value(enums_[which], "v" + std::to_string(rnd(6))));
      return;
    }
    std::uint64_t person = (which - 8) / 8, attr = (which - 8) % 8;
    if (attr < 6) {  // people move a little each cycle: a value drifts by 0.1 m
      double& x = values_[person * 6 + attr];
      x = std::clamp(x + (rnd(2) ? 0.1 : -0.1), 0.0, 8.0);
      agent_.set(people_[person], nums_[attr], rt::Val::real_(x));
    } else {
      agent_.set(people_[person], kind_, agent_.enum_value(kind_, "v" + std::to_string(rnd(6))));
    }
  }

 private:
  std::uint64_t rnd(std::uint64_t m) {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 7;
    s_ ^= s_ << 17;
    return s_ % m;
  }
  rt::Agent& agent_;
  rt::ObjectId env_ = 0;
  std::vector<rt::AttrRef> enums_, nums_;
  rt::AttrRef kind_;
  std::vector<rt::ObjectId> people_;
  std::vector<double> values_;
  std::uint64_t s_ = 99;
};

}  // namespace norm::bench
