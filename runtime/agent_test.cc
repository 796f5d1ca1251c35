// The runtime through its public API: the thesis's outcomes as Soar 9.6
// gives them, impasse policies, memory, explanations, bad input.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "compiler/rete/lower.h"
#include "norm/agent.h"
#include "norm/compile.h"
#include "runtime/network.h"
#include "runtime/normc.h"
#include "tests/unit/test_util.h"

using namespace norm;

namespace {

rt::NetworkPtr net_of(const std::string& text) {
  test::Result r = test::compile(text);
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  return std::make_shared<const rt::Network>(lower(*r.program, nullptr));
}

rt::NetworkPtr thesis() {
  std::string error;
  rt::NetworkPtr n = rt::compile_norm(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", error);
  REQUIRE_MESSAGE(n != nullptr, error);
  return n;
}

// One perception: environment and the followed person.
struct Perception {
  const char* topology = "open";
  const char* density = "sparse";
  const char* interaction = "following";
  double distance = 2;
};

rt::Frame frame(const Perception& p) {
  rt::Frame f;
  f.objects.push_back({"environment", {}, {{"topology", p.topology}, {"density", p.density}}});
  f.objects.push_back({"agent",
                       {{"id", rt::Val::int_(1)}, {"target", rt::Val::boolean(true)}, {"distance", rt::Val::real_(p.distance)}},
                       {{"interaction", p.interaction}}});
  return f;
}

std::vector<std::string> names(const rt::Agent& a, const std::vector<std::uint32_t>& ops) {
  std::vector<std::string> out;
  for (std::uint32_t o : ops) out.emplace_back(a.operator_name(o));
  std::sort(out.begin(), out.end());
  return out;
}

const rt::Decision& run(rt::Agent& a, const Perception& p) {
  rt::Status s = a.set_frame(frame(p));
  REQUIRE_MESSAGE(s.ok(), s.error);
  return a.step();
}

}  // namespace

TEST_CASE("the thesis rules give the outcomes Soar 9.6 gives") {
  rt::Agent a(thesis());
  SUBCASE("queueing with corridor-follow: a tie impasse") {
    const rt::Decision& d = run(a, {"corridor", "sparse", "in-queue", 2});
    CHECK(d.outcome == rt::OutcomeKind::Tie);
    CHECK(names(a, d.involved) == std::vector<std::string>{"corridor-follow", "queueing"});
  }
  SUBCASE("arrived with a topology operator: a tie impasse") {
    const rt::Decision& d = run(a, {"open", "sparse", "arrived", 2});
    CHECK(d.outcome == rt::OutcomeKind::Tie);
    CHECK(names(a, d.involved) == std::vector<std::string>{"arrived", "follow"});
  }
  SUBCASE("corridor-pursuit with crowded-environment: crowded-environment") {
    const rt::Decision& d = run(a, {"corridor", "crowded", "following", 6});
    CHECK(d.outcome == rt::OutcomeKind::Selected);
    CHECK(a.operator_name(d.selected) == "crowded-environment");
    CHECK(a.format_output(a.output("max-speed")) == "0.4 m/s");
  }
  SUBCASE("three candidates, one binary = between two of them: a tie") {
    // follow = crowded-environment, and arrived > crowded-environment: with
    // all three proposed, arrived and follow are not ordered.
    const rt::Decision& d = run(a, {"open", "crowded", "arrived", 2});
    CHECK(d.outcome == rt::OutcomeKind::Tie);
    CHECK(names(a, d.involved) == std::vector<std::string>{"arrived", "follow"});
  }
  SUBCASE("follow = crowded-environment alone: indifferent, one is selected") {
    const rt::Decision& d = run(a, {"open", "crowded", "following", 2});
    CHECK(d.outcome == rt::OutcomeKind::Indifferent);
    std::string sel(a.operator_name(d.selected));
    CHECK((sel == "follow" || sel == "crowded-environment"));
  }
  SUBCASE("exactly 4 m: nothing is proposed") {
    const rt::Decision& d = run(a, {"open", "sparse", "following", 4});
    CHECK(d.outcome == rt::OutcomeKind::None);
    CHECK(d.candidates.empty());
  }
}

TEST_CASE("an impasse keeps the previous outputs by default") {
  rt::Agent a(thesis());
  run(a, {"open", "sparse", "following", 6});  // pursuit: 1.0 m/s
  CHECK(a.format_output(a.output("max-speed")) == "1 m/s");
  run(a, {"open", "crowded", "following", 6});  // crowded-environment: 0.4 m/s
  const rt::Decision& d = run(a, {"open", "sparse", "following", 4});
  CHECK(d.outcome == rt::OutcomeKind::None);
  CHECK(!d.by_policy);
  CHECK(a.format_output(a.output("max-speed")) == "0.4 m/s");
}

TEST_CASE("impasse policies") {
  std::string base = std::string(test::kSchema) +
                     "operator a (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.5 m/s)\n"
                     "operator b (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.6 m/s)\n";
  auto one = [](rt::Agent& ag) {
    rt::ObjectId o;
    REQUIRE(ag.add_object("agent", &o).ok());
    REQUIRE(ag.set(o, ag.attr("agent", "target"), rt::Val::boolean(true)).ok());
    return &ag.step();
  };
  SUBCASE("on tie first") {
    rt::Agent ag(net_of(base + "on tie first\n"));
    const rt::Decision* d = one(ag);
    CHECK(d->outcome == rt::OutcomeKind::Tie);
    CHECK(d->by_policy);
    CHECK(ag.operator_name(d->selected) == "a");
    CHECK(ag.format_output(ag.output("max-speed")) == "0.5 m/s");
  }
  SUBCASE("on tie keep-previous, the default: the outputs stay, by the policy") {
    for (const std::string& policy : {std::string(), std::string("on tie keep-previous\n")}) {
      rt::Agent ag(net_of(base + policy));
      const rt::Decision* d = one(ag);
      CHECK(d->outcome == rt::OutcomeKind::Tie);
      CHECK(d->selected == rt::kNoId);
      CHECK(d->by_policy);
      CHECK(d->error.empty());
    }
  }
  SUBCASE("on none keep-previous") {
    rt::Agent ag(net_of(base + "on none keep-previous\n"));
    const rt::Decision& d = ag.step();
    CHECK(d.outcome == rt::OutcomeKind::None);
    CHECK(d.by_policy);
  }
  SUBCASE("on tie error") {
    rt::Agent ag(net_of(base + "on tie error\n"));
    const rt::Decision* d = one(ag);
    CHECK(d->error == "tie impasse (on tie error)");
    CHECK(d->selected == rt::kNoId);
    CHECK(!d->by_policy);
  }
  SUBCASE("on none BEHAVIOR") {
    rt::Agent ag(net_of(base + "on none slowed\n"));
    const rt::Decision& d = ag.step();  // nobody there: nothing proposed
    CHECK(d.outcome == rt::OutcomeKind::None);
    CHECK(d.by_policy);
    CHECK(ag.format_output(ag.output("max-speed")) == "0.4 m/s");
  }
  SUBCASE("conflict") {
    rt::Agent ag(net_of(base + "prefer a > b\nprefer b > a\non conflict error\n"));
    const rt::Decision* d = one(ag);
    CHECK(d->outcome == rt::OutcomeKind::Conflict);
    CHECK(d->error == "conflict impasse (on conflict error)");
  }
  SUBCASE("require twice: constraint failure") {
    rt::Agent ag(net_of(base + "prefer a require\nprefer b require\n"));
    CHECK(one(ag)->outcome == rt::OutcomeKind::ConstraintFailure);
  }
}

TEST_CASE("numeric indifference selects by the seed, the same way every run") {
  std::string text = std::string(test::kSchema) +
                     "operator a (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.5 m/s)\n"
                     "operator b (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.6 m/s)\n"
                     "prefer a = 0.2\nprefer b = 0.9\n";
  rt::NetworkPtr n = net_of(text);
  // Each draw follows a cycle with nothing proposed (a none impasse empties
  // the slot), so every one of the 200 is a new draw.
  auto picks = [&](std::uint64_t seed) {
    rt::Agent ag(n, rt::AgentOptions{seed, 100, true});
    rt::ObjectId o;
    ag.add_object("agent", &o);
    rt::AttrRef target = ag.attr("agent", "target");
    std::string s;
    for (int i = 0; i < 200; ++i) {
      ag.set(o, target, rt::Val::boolean(true));
      s += ag.operator_name(ag.step().selected);
      ag.set(o, target, rt::Val::boolean(false));
      REQUIRE(ag.step().outcome == rt::OutcomeKind::None);
    }
    return s;
  };
  CHECK(picks(7) == picks(7));
  CHECK(picks(7) != picks(8));
  std::string p = picks(7);
  std::size_t bs = static_cast<std::size_t>(std::count(p.begin(), p.end(), 'b'));
  CHECK(bs > 100);  // b has the larger weight: exp(0.9) vs exp(0.2), about 2 to 1
  CHECK(bs < 185);
}

TEST_CASE("an indifferent operator stays selected while it is among the winners, as Soar keeps it") {
  // Soar removes the operator from its slot only when the preferences no
  // longer name it among the winners (consistency.cpp): no new draw while
  // it is one of them, a new one when it drops out or an impasse comes
  // between.
  std::string text = std::string(test::kSchema) +
                     "operator a (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.5 m/s)\n"
                     "operator b (state ^agent <x>) (<x> ^target true) --> (^max-speed 0.6 m/s)\n"
                     "operator c (state ^agent <x>) (<x> ^target true ^distance < 2 m) --> (^max-speed 0.7 m/s)\n"
                     "prefer a = b\nprefer a = c\nprefer b = c\n"
                     "prefer c > a\n";
  rt::NetworkPtr n = net_of(text);
  std::size_t redraws = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    rt::Agent ag(n, rt::AgentOptions{seed, 100, true});
    rt::ObjectId o;
    ag.add_object("agent", &o);
    rt::AttrRef target = ag.attr("agent", "target"), dist = ag.attr("agent", "distance");
    ag.set(o, dist, rt::Val::real_(3.0));
    ag.set(o, target, rt::Val::boolean(true));
    const rt::Decision& first = ag.step();
    REQUIRE(first.outcome == rt::OutcomeKind::Indifferent);
    std::string held(ag.operator_name(first.selected));
    // The same winners for 50 cycles (the distance moves, the match stays):
    // the same operator every time.
    for (int i = 0; i < 50; ++i) {
      ag.set(o, dist, rt::Val::real_(3.0 + 0.01 * i));
      CHECK(ag.operator_name(ag.step().selected) == held);
    }
    // c comes in and beats a: if a was held it must go (to b or c); b stays.
    ag.set(o, dist, rt::Val::real_(1.0));
    std::string now(ag.operator_name(ag.step().selected));
    if (held == "a") CHECK(now != "a");
    else CHECK(now == held);
    // An impasse between (nothing proposed) empties the slot: over the
    // seeds, the draw after it differs from the held one at times.
    ag.set(o, target, rt::Val::boolean(false));
    REQUIRE(ag.step().outcome == rt::OutcomeKind::None);
    ag.set(o, target, rt::Val::boolean(true));
    redraws += ag.operator_name(ag.step().selected) != now;
  }
  CHECK(redraws > 5);
  CHECK(redraws < 35);
}

TEST_CASE("memory persists across cycles and rules retract") {
  std::string text = std::string(test::kSchema) +
                     "derived { ^close bool }\nmemory { ^seen-close bool = false }\n"
                     "rule close (state <s> ^agent <a>) (<a> ^distance < 1 m) --> (<s> ^close true)\n"
                     "operator note (state ^close true ^seen-close false) --> (state ^seen-close true)\n"
                     "operator remember (state ^seen-close true) -(state ^close true) --> slowed\n"
                     "operator idle -(state ^close true) (state ^seen-close false) --> (^max-speed 1 m/s)\n";
  rt::Agent ag(net_of(text));
  rt::ObjectId o;
  ag.add_object("agent", &o);
  rt::AttrRef d = ag.attr("agent", "distance");
  ag.set(o, d, rt::Val::real_(3));
  CHECK(ag.operator_name(ag.step().selected) == "idle");
  ag.set(o, d, rt::Val::real_(0.5));
  const rt::Decision& d2 = ag.step();
  CHECK(ag.operator_name(d2.selected) == "note");
  CHECK(d2.fired.size() == 1);
  ag.set(o, d, rt::Val::real_(3));  // the rule retracts ^close; the memory stays
  CHECK(ag.operator_name(ag.step().selected) == "remember");
  CHECK(ag.format_output(ag.output("max-speed")) == "0.4 m/s");
}

TEST_CASE("runaway rules are stopped with an error") {
  std::string text = std::string(test::kSchema) +
                     "derived { ^a bool ^b bool }\n"
                     "rule r1 (state <s>) -(state ^b true) --> (<s> ^a true)\n"
                     "rule r2 (state <s> ^a true) --> (<s> ^b true)\n"
                     "operator go (state ^agent <x>) --> (^max-speed 1 m/s)\n";
  test::Result r = test::compile(text);
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  rt::Agent ag(std::make_shared<const rt::Network>(lower(*r.program, nullptr)), rt::AgentOptions{1, 20, true});
  const rt::Decision& d = ag.step();
  CHECK(d.error.find("runaway rules: still firing after 20 elaboration waves") == 0);
  ag.step();  // and the agent keeps running
}

TEST_CASE("bad input is refused with a clear error, and the agent keeps running") {
  rt::Agent a(thesis());
  run(a, {"open", "sparse", "following", 6});
  rt::Frame f = frame({"open", "sparse", "following", 2});
  SUBCASE("NaN") {
    f.objects[1].attrs[2].second = rt::Val::real_(std::numeric_limits<double>::quiet_NaN());
    CHECK(a.set_frame(f).error == "object 2 (agent): ^distance must be a finite number, not NaN");
  }
  SUBCASE("infinity") {
    f.objects[1].attrs[2].second = rt::Val::real_(HUGE_VAL);
    CHECK(a.set_frame(f).error == "object 2 (agent): ^distance must be a finite number, not infinite");
  }
  SUBCASE("unknown object") {
    f.objects.push_back({"robot", {}, {}});
    CHECK(a.set_frame(f).error == "object 3 (robot): unknown input `robot`");
  }
  SUBCASE("unknown attribute") {
    f.objects[1].attrs.emplace_back("speed", rt::Val::real_(1));
    CHECK(a.set_frame(f).error == "object 2 (agent): `agent` has no attribute ^speed");
  }
  SUBCASE("wrong type") {
    f.objects[1].attrs[1].second = rt::Val::real_(1);
    CHECK(a.set_frame(f).error == "object 2 (agent): ^target wants a bool, not a number");
  }
  SUBCASE("bad enum value") {
    f.objects[0].symbols[0].second = "hallway";
    CHECK(a.set_frame(f).error ==
          "object 1 (environment): ^topology `hallway` is not a value of topology (open, corridor, "
          "nearing-intersection, on-intersection)");
  }
  SUBCASE("missing attribute") {
    f.objects[1].attrs.pop_back();
    CHECK(a.set_frame(f).error == "object 2 (agent): ^distance is missing (it is not optional)");
  }
  SUBCASE("a single input twice") {
    f.objects.push_back(f.objects[0]);
    CHECK(a.set_frame(f).error == "object 3 (environment): input `environment` is not `multiple` and appears twice");
  }
  SUBCASE("unique broken") {
    f.objects.push_back(f.objects[1]);
    f.objects[2].attrs[0].second = rt::Val::int_(2);
    CHECK(a.set_frame(f).error == "objects 2 and 3: ^target is unique, both have true");
  }
  // Nothing changed: the previous perception still holds.
  CHECK(a.operator_name(a.step().selected) == "pursuit");
  // The typed API checks the same way.
  rt::ObjectId o;
  CHECK(a.add_object("environment", &o).error == "input `environment` is not `multiple`: it has an object already");
  CHECK(a.set(999, a.attr("agent", "distance"), rt::Val::real_(1)).error == "no such object");
  CHECK(!a.attr("agent", "nope").valid());
}

// set_frame finds clashes of unique values by sorting them (a frame may
// hold many people); the plain pairwise search here is the oracle: the
// first pair (i, j) in object order that shares an id, or a true ^target.
TEST_CASE("a clash of unique values in a large frame is named as the pairwise search names it") {
  rt::Agent a(thesis());
  rt::Frame base = frame({"open", "sparse", "following", 2});
  std::uint64_t rng = 12345;
  auto next = [&](std::uint64_t n) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (rng >> 33) % n;
  };
  for (int trial = 0; trial < 40; ++trial) {
    std::size_t n = 200 + next(800);
    rt::Frame f;
    f.objects.push_back(base.objects[0]);
    std::vector<std::int64_t> id(n);
    std::vector<bool> target(n);
    for (std::size_t k = 0; k < n; ++k) {
      id[k] = static_cast<std::int64_t>(k + 1);
      target[k] = false;
    }
    // a few clashes of either kind, at random places (some trials none)
    for (std::uint64_t c = next(4); c > 0; --c) {
      if (next(2)) id[next(n)] = id[next(n)];
      else target[next(n)] = true;
    }
    if (trial % 5 == 0) target[next(n)] = true;  // one true target alone is no clash
    for (std::size_t k = 0; k < n; ++k) {
      rt::Frame::Object o = base.objects[1];
      o.attrs[0].second = rt::Val::int_(id[k]);
      o.attrs[1].second = rt::Val::boolean(target[k]);
      f.objects.push_back(o);
    }
    std::string want;
    for (std::size_t i = 0; i < n && want.empty(); ++i)
      for (std::size_t j = i + 1; j < n && want.empty(); ++j) {
        std::string pair = "objects " + std::to_string(i + 2) + " and " + std::to_string(j + 2) + ": ";
        if (id[i] == id[j]) want = pair + "^id is unique, both have " + std::to_string(id[i]);
        else if (target[i] && target[j]) want = pair + "^target is unique, both have true";
      }
    CAPTURE(trial);
    CHECK(a.set_frame(f).error == want);
  }
}

TEST_CASE("why and why-not name the first failing condition") {
  rt::Agent a(thesis());
  // far from the person in a corridor: pursuit's person conditions hold
  // (they come first in its network), its topology fails
  run(a, {"corridor", "sparse", "following", 6});
  std::string why = a.why("corridor-pursuit");
  CHECK(why.find("`corridor-pursuit` matches (1 instance)") == 0);
  std::string not_ = a.why_not("pursuit");
  CHECK(not_.find("`pursuit` does not match") == 0);
  CHECK(not_.find("3. (<a> ^distance > 4 m)   1 match") != std::string::npos);
  CHECK(not_.find("5. (<*2> ^topology open)   0 matches   <- the first condition that fails") != std::string::npos);
  CHECK(not_.find("(E1 ^topology corridor)   fails the test") != std::string::npos);
  // and near the person, the distance is the first to fail
  run(a, {"corridor", "sparse", "following", 2});
  std::string near = a.why_not("pursuit");
  CHECK(near.find("3. (<a> ^distance > 4 m)   0 matches   <- the first condition that fails") != std::string::npos);
  CHECK(near.find("(A2 ^distance 2 m)   fails the test") != std::string::npos);
  CHECK(near.find("5. (<*2> ^topology open)   (not reached)") != std::string::npos);
  std::string chain = a.preference_chain();
  CHECK(chain.find("outcome: selected, applied corridor-follow") != std::string::npos);
}

TEST_CASE(".normc round trip, and every damaged file is refused") {
  rt::NetworkPtr n = thesis();
  std::vector<std::uint8_t> bytes = rt::write_normc(*n);
  rt::Network back;
  std::string error;
  REQUIRE(rt::read_normc(bytes, back, error));
  CHECK(rt::write_normc(back) == bytes);
  // the loaded network decides as the compiled one does
  rt::Agent a(std::make_shared<const rt::Network>(back));
  CHECK(a.operator_name(run(a, {"corridor", "crowded", "following", 6}).selected) == "crowded-environment");

  for (std::size_t len = 0; len < bytes.size(); ++len) {
    std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(len));
    rt::Network out;
    std::string e;
    CHECK_FALSE(rt::read_normc(cut, out, e));
    CHECK(!e.empty());
  }
  std::size_t refused = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::vector<std::uint8_t> bad = bytes;
    bad[i] ^= 0x5a;
    rt::Network out;
    std::string e;
    refused += !rt::read_normc(bad, out, e);
  }
  CHECK(refused == bytes.size());
  std::vector<std::uint8_t> v2 = bytes;
  v2[8] = 1;
  CHECK((rt::read_normc(v2, back, error), error) ==
        ".normc version 1, this runtime reads version 2: rebuild it with `norm build`");
  std::vector<std::uint8_t> magic = bytes;
  magic[0] = 'X';
  CHECK((rt::read_normc(magic, back, error), error) == "not a .normc file (bad magic)");
}

TEST_CASE("a .normc damaged behind a valid checksum is refused by validation, or runs safely") {
  // The checksum catches accidents; validation catches the rest: damage the
  // payload, then recompute the checksum as a forger would.
  rt::NetworkPtr n = thesis();
  std::vector<std::uint8_t> bytes = rt::write_normc(*n);
  auto reseal = [](std::vector<std::uint8_t>& b) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t i = 32; i < b.size(); ++i) h = (h ^ b[i]) * 0x100000001b3ull;
    for (int k = 0; k < 8; ++k) b[24 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(h >> (8 * k));
  };
  std::size_t accepted = 0;
  for (std::size_t i = 32; i < bytes.size(); ++i) {
    for (std::uint8_t x : {std::uint8_t(0x01), std::uint8_t(0x80), std::uint8_t(0xff)}) {
      std::vector<std::uint8_t> bad = bytes;
      bad[i] ^= x;
      reseal(bad);
      auto out = std::make_shared<rt::Network>();
      std::string e;
      if (!rt::read_normc(bad, *out, e)) continue;
      ++accepted;
      // A network that passes validation must run without harm.
      rt::Agent a(out);
      rt::Frame f = frame({"open", "crowded", "arrived", 2});
      (void)a.set_frame(f);
      a.step();
      a.why("pursuit");
      a.preference_chain();
    }
  }
  MESSAGE(accepted << " of " << 3 * (bytes.size() - 32) << " resealed damages passed validation and ran");
}

TEST_CASE("agents on different threads share one network and decide as alone") {
  rt::NetworkPtr n = thesis();
  static const char* topologies[] = {"open", "corridor", "nearing-intersection", "on-intersection"};
  static const char* interactions[] = {"following", "arrived", "in-queue", "lost"};
  auto run_all = [&](std::string& out) {
    rt::Agent a(n, rt::AgentOptions{3, 100, false});
    for (int i = 0; i < 2000; ++i) {
      Perception p{topologies[i / 7 % 4], i % 5 == 0 ? "crowded" : "sparse", interactions[i / 11 % 4],
                   0.5 + (i * 37 % 80) / 10.0};
      (void)a.set_frame(frame(p));
      const rt::Decision& d = a.step();
      out += std::to_string(d.selected) + rt::outcome_text(d.outcome) + ";";
    }
  };
  std::string alone, t1, t2;
  run_all(alone);
  std::thread a([&] { run_all(t1); }), b([&] { run_all(t2); });
  a.join();
  b.join();
  CHECK(t1 == alone);
  CHECK(t2 == alone);
}

// InputRef's set takes a short path of its own; set by id and AttrRef,
// with its checks, is the oracle: every update, good or bad, is made in
// both agents, and the errors, the decisions and the working memories must
// be the same.
TEST_CASE("an update through an InputRef does and refuses what the same update by id and attribute does") {
  rt::NetworkPtr n = thesis();
  rt::Agent a(n), b(n);  // a: through references; b: by id and attribute
  const char* attrs[] = {"id", "target", "interaction", "distance", "topology", "density"};
  std::vector<rt::AttrRef> refs_of;  // by attrs[] index, resolved in b
  for (int k = 0; k < 6; ++k) refs_of.push_back(b.attr(k < 4 ? "agent" : "environment", attrs[k]));
  struct Target {
    rt::ObjectId id;
    int attr;  // attrs[] index
    rt::InputRef ref;
  };
  std::vector<Target> targets, stale;
  auto add = [&](const char* input) {
    rt::ObjectId ia = 0, ib = 0;
    REQUIRE(a.add_object(input, &ia).ok());
    REQUIRE(b.add_object(input, &ib).ok());
    REQUIRE(ia == ib);
    bool env = std::string_view(input) == "environment";
    for (int k = env ? 4 : 0; k < (env ? 6 : 4); ++k) {
      Target t{ia, k, {}};
      REQUIRE(a.input_ref(ia, a.attr(input, attrs[k]), &t.ref).ok());
      CHECK(t.ref.valid());
      targets.push_back(t);
    }
  };
  add("environment");
  for (int p = 0; p < 4; ++p) add("agent");
  std::uint64_t rng = 777;
  auto next = [&](std::uint64_t m) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (rng >> 33) % m;
  };
  // A value for attribute k: mostly good ones, and every kind of bad one.
  auto value = [&](int k) -> rt::Val {
    const rt::AttrRef at = refs_of[static_cast<std::size_t>(k)];
    switch (next(12)) {
      case 0: return rt::Val::none();
      case 1: return rt::Val::real_(std::numeric_limits<double>::quiet_NaN());
      case 2: return rt::Val::real_(-std::numeric_limits<double>::infinity());
      case 3: return rt::Val::boolean(next(2) != 0);
      case 4: return rt::Val::int_(static_cast<std::int64_t>(next(6)));  // an int where a number is wanted: converted
      case 5: return b.enum_value(refs_of[next(2) ? 2 : 4], next(2) ? "open" : "following");  // maybe another enum's
      case 6: {
        rt::Val v = b.enum_value(refs_of[2], "following");
        v.integer = next(2) ? 99 : -1;  // out of the enum's range
        return v;
      }
      default: break;
    }
    switch (k) {
      case 0: return rt::Val::int_(static_cast<std::int64_t>(1 + next(6)));  // unique: clashes now and then
      case 1: return rt::Val::boolean(next(5) == 0);                         // unique when true
      case 2: return b.enum_value(at, next(2) ? "following" : next(2) ? "in-queue" : "arrived");
      case 3: return rt::Val::real_(0.2 + static_cast<double>(next(80)) / 10.0);
      case 4: return b.enum_value(at, next(2) ? "open" : "corridor");
      default: return b.enum_value(at, next(3) == 0 ? "crowded" : "sparse");
    }
  };
  std::size_t refused = 0, stale_refused = 0;
  for (int step = 0; step < 4000; ++step) {
    const Target& t = targets[next(targets.size())];
    rt::Val v = value(t.attr);
    std::string ea = a.set(t.ref, v).error;
    std::string eb = b.set(t.id, refs_of[static_cast<std::size_t>(t.attr)], v).error;
    CHECK_MESSAGE(ea == eb, "update ", step, " of ^", attrs[t.attr]);
    refused += !eb.empty();
    if (step % 7 == 6) {
      const rt::Decision& da = a.step();
      const rt::Decision& db = b.step();
      CHECK(da.selected == db.selected);
      CHECK(da.outcome == db.outcome);
      for (std::uint32_t o = 0; o < a.output_count(); ++o) CHECK(a.format_output(o) == b.format_output(o));
      CHECK(a.working_memory() == b.working_memory());
    }
    if (step % 501 == 500) {  // a person leaves and another comes (maybe under the same id)
      rt::ObjectId gone = targets[1 + 4 * next(4)].id;
      REQUIRE(a.remove_object(gone).ok());
      REQUIRE(b.remove_object(gone).ok());
      for (auto it = targets.begin(); it != targets.end();)
        if (it->id == gone) stale.push_back(*it), it = targets.erase(it);
        else ++it;
      add("agent");
    }
    if (!stale.empty() && step % 13 == 0) {  // an old reference changes nothing, whoever has its id now
      const Target& s = stale[next(stale.size())];
      std::string before = a.working_memory();
      CHECK(a.set(s.ref, value(s.attr)).error == "no such object");
      CHECK(a.working_memory() == before);
      ++stale_refused;
    }
  }
  CHECK(a.working_memory() == b.working_memory());
  CHECK(refused > 500);  // the bad values were tried, and refused alike
  CHECK(stale_refused > 50);
}

TEST_CASE("an InputRef is refused when no agent made it, or another one did") {
  rt::NetworkPtr n = thesis();
  rt::Agent a(n), other(n);
  rt::ObjectId p = 0, q = 0;
  REQUIRE(a.add_object("agent", &p).ok());
  REQUIRE(other.add_object("agent", &q).ok());
  rt::AttrRef distance = a.attr("agent", "distance");
  rt::InputRef none, mine, theirs;
  CHECK(!none.valid());
  CHECK(a.set(none, rt::Val::real_(1)).error == "input reference not made by input_ref");
  REQUIRE(other.input_ref(q, distance, &theirs).ok());
  CHECK(a.set(theirs, rt::Val::real_(1)).error == "input reference of another agent");
  CHECK(a.input_ref(999, distance, &mine).error == "no such object");
  CHECK(a.input_ref(p, a.attr("environment", "topology"), &mine).error == "attribute is not one of input `agent`");
  CHECK(a.input_ref(p, rt::AttrRef{}, &mine).error == "attribute is not one of input `agent`");
  CHECK(!mine.valid());
  REQUIRE(a.input_ref(p, distance, &mine).ok());
  CHECK(a.set(mine, rt::Val::real_(2.5)).ok());
  CHECK(a.working_memory().find("^distance 2.5") != std::string::npos);
  CHECK(a.set(mine, rt::Val::boolean(true)).error == "^distance wants a number, not a bool");
  REQUIRE(a.remove_object(p).ok());
  CHECK(a.set(mine, rt::Val::real_(1)).error == "no such object");
}

TEST_CASE("an operator's variables are read before its memory writes retract its instance") {
  // Writing ^last m2 retracts the instance (it needs ^last m1) at once, and
  // `p` then matches, so the freed token is reused; the output must still
  // get the instance's <dd>. (Found by the differential test, on the plain
  // network: no reordering, no sharing.)
  test::Result r = test::compile(R"(
enum mode { m1 m2 }
input agent multiple { ^d length }
memory { ^last mode = m1 }
output { ^gap length = 1 m }
operator o (state ^agent <a> ^last m1) (<a> ^d <dd>) --> (state ^last m2) (^gap <dd>)
operator p (state ^agent <a> ^last m2) (<a> ^d <e>) --> (^gap <e>)
)");
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  for (bool plain : {true, false}) {
    CAPTURE(plain);
    LowerOptions lo;
    lo.reorder = lo.share = !plain;
    rt::Agent ag(std::make_shared<const rt::Network>(lower(*r.program, nullptr, lo)));
    rt::Frame f;
    f.objects.push_back({"agent", {{"d", rt::Val::real_(2.5)}}, {}});
    f.objects.push_back({"agent", {{"d", rt::Val::real_(3.5)}}, {}});
    REQUIRE(ag.set_frame(f).ok());
    const rt::Decision& d = ag.step();
    REQUIRE(d.outcome == rt::OutcomeKind::Selected);
    REQUIRE(ag.operator_name(d.selected) == "o");
    CHECK(ag.format_output(ag.output("gap")) == "2.5 m");
  }
}

namespace {

// The three agents the tests of value changes run: 0 the network as
// compiled (reordered, shared) with the flip tables, 1 the plain network,
// 2 the compiled network without the tables (the constants' index and the
// memories' tests decide).
std::unique_ptr<rt::Agent> variant_agent(const Program& p, int variant) {
  LowerOptions lo;
  lo.reorder = lo.share = variant != 1;
  rt::AgentOptions ao;
  ao.flip_tables = variant != 2;
  return std::make_unique<rt::Agent>(std::make_shared<const rt::Network>(lower(p, nullptr, lo)), ao);
}

}  // namespace

// The beta index keeps, for each object, the list of classes whose filing
// holds tokens for it while that list is short, and only their count past
// 64 (the followed person, whom every operator's partial matches wait
// for). 240 operators with distinct chains below `(<a> ^target true)`
// give the followed person and the environment hundreds of such classes;
// moving the target between people empties one count and fills another.
// The plain scan (AgentOptions::beta_index off) is the oracle: the same
// decisions, partial matches and instances, cycle by cycle.
TEST_CASE("an object hundreds of partial matches wait for joins as the plain scan joins it") {
  std::string text =
      "norm wide \"many classes\"\n"
      "enum mode { m0 m1 m2 m3 }\n"
      "input env { ^mode mode }\n"
      "input agent multiple { ^target bool unique ^d length ^e length }\n"
      "output { ^max-speed speed = 1.0 m/s }\n"
      "behavior slow { ^max-speed 0.4 m/s }\n";
  for (int i = 0; i < 240; ++i)
    text += fmt::format(
        "operator op{} \"generated\"\n  (state ^env <e>)\n  (state ^agent <a>)\n  (<a> ^target true)\n"
        "  (<a> ^d > {}.{} m)\n  (<e> ^mode << m{} m{} >>)\n  (<a> ^e < {}.{} m)\n  -(<e> ^mode m{})\n--> slow\n",
        i, i % 6, i % 10, i % 4, (i / 4) % 4, 1 + i % 7, (i / 7) % 10, (i + 1) % 4);
  test::Result r = test::compile(text);
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  auto net = std::make_shared<const rt::Network>(lower(*r.program, nullptr));
  rt::AgentOptions indexed, plain;
  plain.beta_index = false;
  rt::Agent a(net, indexed), b(net, plain);
  rt::ObjectId env = 0;
  std::vector<rt::ObjectId> people(6);
  for (rt::Agent* ag : {&a, &b}) {
    REQUIRE(ag->add_object("env", &env).ok());
    for (rt::ObjectId& p : people) REQUIRE(ag->add_object("agent", &p).ok());
  }
  const rt::AttrRef mode = a.attr("env", "mode"), target = a.attr("agent", "target");
  const rt::AttrRef d = a.attr("agent", "d"), e = a.attr("agent", "e");
  std::uint64_t rng = 4242;
  auto next = [&](std::uint64_t m) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (rng >> 33) % m;
  };
  auto both = [&](auto&& f) {
    CHECK(f(a).error == f(b).error);
  };
  std::size_t followed = 0;
  for (std::size_t k = 0; k < people.size(); ++k) {
    both([&](rt::Agent& ag) { return ag.set(people[k], target, rt::Val::boolean(k == followed)); });
    both([&](rt::Agent& ag) { return ag.set(people[k], d, rt::Val::real_(3)); });
    both([&](rt::Agent& ag) { return ag.set(people[k], e, rt::Val::real_(3)); });
  }
  both([&](rt::Agent& ag) { return ag.set(env, mode, ag.enum_value(mode, "m0")); });
  std::uint32_t most_tokens = 0;
  for (int step = 0; step < 600; ++step) {
    for (int c = 0; c < 3; ++c) {
      switch (next(5)) {
        case 0: {  // the environment flips many partial matches
          std::string m = "m" + std::to_string(next(4));
          both([&](rt::Agent& ag) { return ag.set(env, mode, ag.enum_value(mode, m)); });
          break;
        }
        case 1: {  // another person is followed: one count empties, another fills
          const std::size_t to = next(people.size());
          both([&](rt::Agent& ag) { return ag.set(people[followed], target, rt::Val::boolean(false)); });
          both([&](rt::Agent& ag) { return ag.set(people[to], target, rt::Val::boolean(true)); });
          followed = to;
          break;
        }
        default: {
          const rt::ObjectId p = people[next(people.size())];
          const rt::AttrRef at = next(2) ? d : e;
          const double v = static_cast<double>(next(90)) / 10.0;
          both([&](rt::Agent& ag) { return ag.set(p, at, rt::Val::real_(v)); });
        }
      }
    }
    const rt::Decision& da = a.step();
    const rt::Decision& db = b.step();
    CAPTURE(step);
    CHECK(rt::outcome_text(da.outcome) == std::string(rt::outcome_text(db.outcome)));
    CHECK(da.selected == db.selected);
    CHECK(da.candidates == db.candidates);
    CHECK(a.live_tokens() == b.live_tokens());
    most_tokens = std::max(most_tokens, a.live_tokens());
    if (step % 20 == 0)
      for (std::uint32_t prod = 0; prod < net->productions.size(); ++prod)
        CHECK(a.instance_count(prod) == b.instance_count(prod));
  }
  CHECK(most_tokens > 500);  // the followed person held hundreds of partial matches
}

TEST_CASE("an attribute with more memories than a word flips exactly those its tests name") {
  // modify() finds the memories a change flips in a table of classes (the
  // values between, and on, the attribute's constants), a bit per memory:
  // 70 memories of a number and 70 of an int take two words each, an enum
  // with disjunctions and <> one. Along a walk over every constant, a hair
  // either side of it and random jumps, the operators proposed must be
  // those the conditions name, worked out here in plain C++.
  const char* rels[] = {">", ">=", "<", "<=", "=", "<>"};
  auto holds = [](int rel, double x, double c) {
    switch (rel) {
      case 0: return x > c;
      case 1: return x >= c;
      case 2: return x < c;
      case 3: return x <= c;
      case 4: return x == c;
      default: return x != c;
    }
  };
  std::string src =
      "enum kind { a b c d e }\ninput agent { ^d length ^n int ^k kind }\noutput { ^gap length = 1 m }\n";
  for (int i = 0; i < 70; ++i) {
    src += fmt::format("operator r{} (state ^agent.d {} {} m) --> (^gap 1 m)\n", i, rels[i % 6], i * 0.125 - 2);
    src += fmt::format("operator i{} (state ^agent.n {} {}) --> (^gap 1 m)\n", i, rels[i % 6], i - 30);
  }
  src += "operator ka (state ^agent.k a) --> (^gap 1 m)\n"
         "operator knb (state ^agent.k <> b) --> (^gap 1 m)\n"
         "operator kac (state ^agent.k << a c >>) --> (^gap 1 m)\n"
         "operator kbde (state ^agent.k << b d e >>) --> (^gap 1 m)\n";
  test::Result r = test::compile(src);
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  auto expect = [&](double d, std::int64_t n, int k) {
    std::vector<std::string> out;
    for (int i = 0; i < 70; ++i) {
      if (holds(i % 6, d, i * 0.125 - 2)) out.push_back(fmt::format("r{}", i));
      if (holds(i % 6, static_cast<double>(n), i - 30)) out.push_back(fmt::format("i{}", i));
    }
    if (k == 0) out.emplace_back("ka");
    if (k != 1) out.emplace_back("knb");
    if (k == 0 || k == 2) out.emplace_back("kac");
    if (k == 1 || k == 3 || k == 4) out.emplace_back("kbde");
    std::sort(out.begin(), out.end());
    return out;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> reals = {-0.0, -100, 100};
  for (int i = 0; i < 70; ++i) {
    double c = i * 0.125 - 2;
    for (double x : {c, std::nextafter(c, -inf), std::nextafter(c, inf), c + 0.0625}) reals.push_back(x);
  }
  std::vector<std::int64_t> ints = {-1000, 1000};
  for (std::int64_t i = -32; i <= 41; ++i) ints.push_back(i);
  std::sort(reals.begin(), reals.end());
  // Up the sorted values, down again, then random jumps.
  std::vector<std::size_t> walk;
  for (std::size_t i = 0; i < reals.size(); ++i) walk.push_back(i);
  for (std::size_t i = reals.size(); i-- > 0;) walk.push_back(i);
  std::uint64_t s = 7;
  for (int i = 0; i < 1500; ++i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    walk.push_back(static_cast<std::size_t>(s >> 33) % reals.size());
  }
  for (int variant = 0; variant < 3; ++variant) {
    std::unique_ptr<rt::Agent> made = variant_agent(*r.program, variant);
    rt::Agent& ag = *made;
    rt::ObjectId a = 0;
    REQUIRE(ag.add_object("agent", &a).ok());
    rt::AttrRef d = ag.attr("agent", "d"), n = ag.attr("agent", "n"), k = ag.attr("agent", "k");
    std::size_t step = 0;
    for (std::size_t i : walk) {
      double dv = reals[i];
      std::int64_t nv = ints[(i * 7 + step) % ints.size()];
      int kv = static_cast<int>((i + step / 3) % 5);
      CAPTURE(variant);
      CAPTURE(step);
      CAPTURE(dv);
      CAPTURE(nv);
      CAPTURE(kv);
      REQUIRE(ag.set(a, d, rt::Val::real_(dv)).ok());
      REQUIRE(ag.set(a, n, rt::Val::int_(nv)).ok());
      REQUIRE(ag.set(a, k, ag.enum_value(k, std::string(1, static_cast<char>('a' + kv)))).ok());
      CHECK(names(ag, ag.step().candidates) == expect(dv, nv, kv));
      ++step;
    }
    CHECK(step == walk.size());
  }
}

TEST_CASE("flip tables class ints between constants more than the int range apart") {
  // The compiler refuses such literals, but a .normc written elsewhere may
  // hold them: the gap between -5e18 and 5e18 is wider than INT64_MAX, and
  // the table must still give its values the memories that pass them.
  test::Result r = test::compile(R"(
input agent { ^n int }
output { ^gap length = 1 m }
operator above (state ^agent.n > -5) --> (^gap 1 m)
operator below (state ^agent.n < 5) --> (^gap 1 m)
)");
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  rt::Network net = lower(*r.program, nullptr);
  std::size_t patched = 0;
  for (rt::Val& v : net.values)
    if (v.kind == rt::VKind::Int && (v.integer == 5 || v.integer == -5)) {
      v.integer = v.integer > 0 ? 5'000'000'000'000'000'000 : -5'000'000'000'000'000'000;
      ++patched;
    }
  REQUIRE(patched == 2);
  REQUIRE(net.validate() == "");
  auto shared = std::make_shared<const rt::Network>(std::move(net));
  for (bool tables : {true, false}) {
    CAPTURE(tables);
    rt::AgentOptions ao;
    ao.flip_tables = tables;
    rt::Agent ag(shared, ao);
    rt::ObjectId a = 0;
    REQUIRE(ag.add_object("agent", &a).ok());
    rt::AttrRef n = ag.attr("agent", "n");
    const std::int64_t big = 5'000'000'000'000'000'000;
    auto expect = [&](std::int64_t x) {
      std::vector<std::string> out;
      if (x > -big) out.emplace_back("above");
      if (x < big) out.emplace_back("below");
      std::sort(out.begin(), out.end());
      return out;
    };
    for (std::int64_t x : {std::int64_t{0}, -big, big, -big + 1, big - 1, std::int64_t{7}, -big - 1, big + 1}) {
      CAPTURE(x);
      REQUIRE(ag.set(a, n, rt::Val::int_(x)).ok());
      CHECK(names(ag, ag.step().candidates) == expect(x));
    }
  }
}

TEST_CASE("a memory that bounds a number decides at its bounds as its tests say") {
  // The alpha memories decide such memories by two comparisons (Rete's
  // RealBounds) instead of test by test, and modify() finds the memories a
  // change flips in a table of classes (variant 2: without the tables, by
  // those comparisons too): at the bounds, a hair
  // either side of them, at -0 and 0, and from every value to every other,
  // the operators proposed must be those the conditions name, worked out
  // here in plain C++.
  test::Result r = test::compile(R"(
input agent { ^d length }
output { ^gap length = 1 m }
operator gt2 (state ^agent.d > 2 m) --> (^gap 1 m)
operator ge2 (state ^agent.d >= 2 m) --> (^gap 1 m)
operator lt3 (state ^agent.d < 3 m) --> (^gap 1 m)
operator le3 (state ^agent.d <= 3 m) --> (^gap 1 m)
operator eq25 (state ^agent.d = 2.5 m) --> (^gap 1 m)
operator ne25 (state ^agent.d <> 2.5 m) --> (^gap 1 m)
operator band (state ^agent.d { > 2 m <= 3 m }) --> (^gap 1 m)
operator shut (state ^agent.d { >= 2 m < 2 m }) --> (^gap 1 m)
operator twice (state ^agent.d { >= 1 m > 1 m < 3 m <= 3 m }) --> (^gap 1 m)
operator twice2 (state ^agent.d { > 1 m >= 1 m <= 3 m < 3 m }) --> (^gap 1 m)
operator nonneg (state ^agent.d >= 0 m) --> (^gap 1 m)
operator neg (state ^agent.d < 0 m) --> (^gap 1 m)
)");
  REQUIRE_MESSAGE(r.program.has_value(), r.text);
  auto expect = [](double d) {
    std::vector<std::string> out;
    auto add = [&](bool c, const char* name) {
      if (c) out.emplace_back(name);
    };
    add(d > 2, "gt2");
    add(d >= 2, "ge2");
    add(d < 3, "lt3");
    add(d <= 3, "le3");
    add(d == 2.5, "eq25");
    add(d != 2.5, "ne25");
    add(d > 2 && d <= 3, "band");
    add(d > 1 && d < 3, "twice");
    add(d > 1 && d < 3, "twice2");
    add(d >= 0, "nonneg");
    add(d < 0, "neg");
    std::sort(out.begin(), out.end());
    return out;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values;
  for (double b : {0.0, 1.0, 2.0, 2.5, 3.0}) {
    values.push_back(b);
    values.push_back(std::nextafter(b, -inf));
    values.push_back(std::nextafter(b, inf));
  }
  values.push_back(-0.0);
  values.push_back(10.0);
  values.push_back(-10.0);
  for (int variant = 0; variant < 3; ++variant) {
    std::unique_ptr<rt::Agent> made = variant_agent(*r.program, variant);
    rt::Agent& ag = *made;
    rt::ObjectId a = 0;
    REQUIRE(ag.add_object("agent", &a).ok());
    rt::AttrRef d = ag.attr("agent", "d");
    std::size_t checked = 0;
    for (double from : values)
      for (double to : values) {
        CAPTURE(variant);
        CAPTURE(from);
        CAPTURE(to);
        REQUIRE(ag.set(a, d, rt::Val::real_(from)).ok());
        CHECK(names(ag, ag.step().candidates) == expect(from));
        REQUIRE(ag.set(a, d, rt::Val::real_(to)).ok());
        CHECK(names(ag, ag.step().candidates) == expect(to));
        ++checked;
      }
    CHECK(checked == values.size() * values.size());
  }
}
