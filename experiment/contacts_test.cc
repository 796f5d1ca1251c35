// No contacts, of either kind (the robot driving into a person, a person
// walking into the robot), in every office scenario over 10 seeds with
// every system: MPPI rolls people forward over its horizon, and people
// keep clear of the robot's body. One test case per scenario, so that
// ctest spreads them over the cores. Scenario 0 (the whole map) alone
// takes the longest.
#include "experiment/closed_loop.h"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include "norm/compile.h"

using namespace norm;
using namespace norm::exp;

namespace {
void no_contacts(int scenario) {
  std::vector<std::string> errors;
  auto sc = sim::load_scenario(
      fmt::format("{}/examples/office/scenario-{}.yaml", NORM_SOURCE_DIR, scenario), errors);
  REQUIRE(sc.has_value());
  std::string error;
  rt::NetworkPtr net = rt::compile_norm(std::string(NORM_SOURCE_DIR) + "/norms/social-speed.norm", error);
  REQUIRE_MESSAGE(net, error);
  double robot = 0, people = 0, walls = 0, nearest = 1e9;
  int runs = 0, settled = 0;
  for (System s : all_systems())
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      RunSpec spec;
      spec.scenario = &*sc;
      spec.system = s;
      spec.seed = seed;
      spec.norms = net;
      spec.norms_name = "social-speed.norm";
      RunResult r = run_closed_loop(spec);
      REQUIRE(r.error.empty());
      ++runs;
      settled += r.settled;
      robot += r.metrics.contacts_robot_moving;
      people += r.metrics.contacts_people_moving;
      walls += r.metrics.wall_contacts;
      nearest = std::min(nearest, r.metrics.min_distance);
      if (r.metrics.collisions > 0)
        MESSAGE(fmt::format("{} seed {}: {} contacts (robot moving {}, people moving {}, walls {})",
                            r.system, seed, r.metrics.collisions, r.metrics.contacts_robot_moving,
                            r.metrics.contacts_people_moving, r.metrics.wall_contacts));
    }
  MESSAGE(fmt::format("office-{}: {} runs, {} settled, nearest person {:.2f} m (centre to centre)", scenario,
                      runs, settled, nearest));
  CHECK(robot == 0);
  CHECK(people == 0);
  CHECK(walls == 0);
  CHECK(settled == runs);
}
}  // namespace

TEST_CASE("contacts: office-0 (the whole map), 4 systems x 10 seeds") { no_contacts(0); }
TEST_CASE("contacts: office-1 (the queue), 4 systems x 10 seeds") { no_contacts(1); }
TEST_CASE("contacts: office-2 (the corridor and its intersections), 4 systems x 10 seeds") { no_contacts(2); }
TEST_CASE("contacts: office-3 (standing people on the path), 4 systems x 10 seeds") { no_contacts(3); }
TEST_CASE("contacts: office-4 (five moving people), 4 systems x 10 seeds") { no_contacts(4); }
TEST_CASE("contacts: office-5 (two moving people), 4 systems x 10 seeds") { no_contacts(5); }
