// Joining shards: records made by hand, each check failing alone; and the
// digests behind them, on real norm bases and scenarios.
#include "experiment/merge.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "experiment/provenance.h"
#include "norm/compile.h"
#include "runtime/network.h"
#include "sim/scenario.h"

using namespace norm;
using namespace norm::exp;

namespace {

// Run `run` of a sweep of `runs` split `shards` ways, with one build, base,
// scenario and sweep digest.
RunRecord record(std::size_t run, std::size_t runs, std::size_t shards) {
  RunRecord r;
  r.scenario = run % 2 ? "office-1" : "office-0";
  r.system = "norms";
  r.seed = run / 2 + 1;
  r.from.build = "b1", r.from.norms = "n1", r.from.scenario = r.scenario + "-s1", r.from.sweep = "w1";
  r.from.run = run, r.from.runs = runs, r.from.shards = shards, r.from.shard = run % shards + 1;
  r.where = "shard-" + std::to_string(r.from.shard) + ".jsonl:" + std::to_string(run / shards + 1);
  return r;
}

// A whole sweep of 6 runs in 3 shards, shard by shard (the order merge reads them).
std::vector<RunRecord> sweep() {
  std::vector<RunRecord> rs;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = k; i < 6; i += 3) rs.push_back(record(i, 6, 3));
  return rs;
}

}  // namespace

TEST_CASE("merge: a whole sweep joins, in the sweep's order") {
  std::vector<RunRecord> rs = sweep();
  CHECK(rs[1].from.run == 3);
  CHECK(join_shards(rs) == "");
  for (std::size_t i = 0; i < rs.size(); ++i) CHECK(rs[i].from.run == i);
}

TEST_CASE("merge: every kind of mismatch is refused with the records that differ") {
  std::vector<RunRecord> rs = sweep();
  SUBCASE("another build") {
    rs[4].from.build = "b2";
    CHECK(join_shards(rs) ==
          "norm: error: the records come from 2 builds of norm: b1 (shard-1.jsonl:1 and 4 more), b2 "
          "(shard-3.jsonl:1); rerun every shard with one build\n");
  }
  SUBCASE("another norm base") {
    rs[0].from.norms = "n2";
    CHECK(join_shards(rs).find("2 norm bases: n2 (shard-1.jsonl:1), n1 (shard-1.jsonl:2 and 4 more)") !=
          std::string::npos);
  }
  SUBCASE("a scenario whose files changed") {
    rs[5].from.scenario = "office-1-s2";  // run 5 is office-1's
    CHECK(join_shards(rs) ==
          "norm: error: the records come from 2 versions of scenario `office-1`: office-1-s1 (shard-1.jsonl:2 "
          "and 1 more), office-1-s2 (shard-3.jsonl:2); its files changed between the shards\n");
  }
  SUBCASE("other settings") {
    rs[2].from.sweep = "w2";
    CHECK(join_shards(rs).find("2 sweeps: w1") != std::string::npos);
  }
  SUBCASE("another sharding") {
    rs[0].from.shards = 2;
    CHECK(join_shards(rs).find("2 ways of sharding: 2 shards (shard-1.jsonl:1), 3 shards") != std::string::npos);
  }
  SUBCASE("a record from before digests") {
    rs[3].from = {};
    CHECK(join_shards(rs).find("shard-2.jsonl:2: the record has no digests") != std::string::npos);
  }
}

TEST_CASE("merge: missing, incomplete and doubled shards are named") {
  std::vector<RunRecord> rs = sweep();
  SUBCASE("two shards missing") {
    rs.erase(rs.begin(), rs.begin() + 2);  // shard 1
    rs.pop_back(), rs.pop_back();          // shard 3
    CHECK(join_shards(rs) == "norm: error: shards 1, 3 of 3 are missing (results-1-of-3.jsonl, results-3-of-3.jsonl)\n");
  }
  SUBCASE("half a shard") {
    rs.erase(rs.begin() + 2);  // run 1 of shard 2
    CHECK(join_shards(rs) == "norm: error: shard 2 of 3 is incomplete: 1 of its 2 runs\n");
  }
  SUBCASE("a run twice") {
    rs.push_back(rs[3]);
    rs.back().where = "again.jsonl:1";
    CHECK(join_shards(rs) ==
          "norm: error: run office-0 norms seed 3 appears twice (shard-2.jsonl:2 and again.jsonl:1)\n");
  }
  SUBCASE("a run outside the sweep") {
    rs[0].from.run = 6;
    CHECK(join_shards(rs).find("shard-1.jsonl:1: run 6 of a sweep of 6") != std::string::npos);
  }
  SUBCASE("nothing") {
    rs.clear();
    CHECK(join_shards(rs) == "norm: error: no run records in the files\n");
  }
}

TEST_CASE("provenance: digests follow the content, not how a file is named") {
  std::string error;
  std::string dir = std::string(NORM_SOURCE_DIR);
  rt::NetworkPtr a = rt::compile_norm(dir + "/norms/social-speed.norm", error);
  std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  rt::NetworkPtr b = rt::compile_norm("norms/social-speed.norm", error);
  std::filesystem::current_path(cwd);
  rt::NetworkPtr c = rt::compile_norm(dir + "/norms/social-speed-complete.norm", error);
  REQUIRE((a && b && c));
  CHECK(norms_digest(*a) == norms_digest(*b));
  CHECK(norms_digest(*a) != norms_digest(*c));
  CHECK(norms_digest(*a).size() == 16);

  // A copy of scenario 3 and its map: the same digest; one wall moved in the map: another.
  std::filesystem::path tmp = std::filesystem::temp_directory_path() / "norm-provenance-test";
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  for (const char* f : {"scenario-3.yaml", "office-map.yaml"})
    std::filesystem::copy_file(dir + "/examples/office/" + f, tmp / f);
  std::vector<std::string> errors;
  auto original = sim::load_scenario(dir + "/examples/office/scenario-3.yaml", errors);
  auto copy = sim::load_scenario((tmp / "scenario-3.yaml").string(), errors);
  REQUIRE((original && copy));
  CHECK(copy->sources.size() == 2);
  std::string e1, e2, e3;
  std::string d = scenario_digest(*original, e1);
  CHECK(d == scenario_digest(*copy, e2));
  std::ofstream(tmp / "office-map.yaml", std::ios::app) << "# a comment added\n";
  CHECK(d != scenario_digest(*copy, e3));
  CHECK(e1 + e2 + e3 == "");
  std::filesystem::remove(tmp / "office-map.yaml");
  scenario_digest(*copy, e3);
  CHECK(e3.find("office-map.yaml` again") != std::string::npos);
  std::filesystem::remove_all(tmp);

  CHECK(Digest().add(std::string_view("ab")).add(std::string_view("c")).hex() !=
        Digest().add(std::string_view("a")).add(std::string_view("bc")).hex());
  CHECK(build_digest().size() == 16);
}
