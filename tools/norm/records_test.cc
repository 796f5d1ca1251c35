#include "tools/norm/records.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "experiment/table.h"

using namespace norm;

namespace {

// A record as `norm experiment` writes it.
std::string record_line(std::uint64_t seed) {
  exp::RunRecord r;
  r.scenario = "office-3", r.system = "norms", r.norms = "n.norm", r.seed = seed;
  r.from.build = "b", r.from.norms = "n", r.from.scenario = "s", r.from.sweep = "w";
  r.from.run = seed - 1, r.from.runs = 3;
  return exp::run_json(r);
}

std::string read_error(const std::string& line) {
  cli::Json j;
  std::string e;
  REQUIRE(cli::parse_json(line, j, e));
  exp::RunRecord r;
  return cli::record_from_json(j, r);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  std::size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("records: what norm writes reads back; NaN, infinite or missing metrics and bad seeds are refused") {
  std::string line = record_line(2);
  CHECK(read_error(line).empty());
  CHECK(read_error(replace(line, "\"distance\":0.000000000", "\"distance\":NaN")) ==
        "metric `distance` is nan, not a finite number");
  CHECK(read_error(replace(line, "\"distance\":0.000000000", "\"distance\":Infinity")) ==
        "metric `distance` is inf, not a finite number");
  CHECK(read_error(replace(line, "\"distance\":0.000000000,", "")) == "metric `distance` is missing or not a number");
  CHECK(read_error(replace(line, "\"seed\":2", "\"seed\":-1")) == "`seed` must be a whole number from 0 to 2^53, not -1");
  CHECK(read_error(replace(line, "\"seed\":2", "\"seed\":1e30")) ==
        "`seed` must be a whole number from 0 to 2^53, not 1e+30");
}

TEST_CASE("records: a file's last record cut short is dropped only when asked, and counted") {
  std::string p = (std::filesystem::temp_directory_path() / ("norm-records-" + std::to_string(::getpid()))).string();
  std::string whole = record_line(1) + "\n" + record_line(2) + "\n";
  std::ofstream(p) << whole << record_line(3).substr(0, 40);
  std::vector<exp::RunRecord> out;
  CHECK(cli::read_records(p, out).find(":3: error:") != std::string::npos);
  out.clear();
  std::size_t torn = 0;
  CHECK(cli::read_records(p, out, {}, &torn).empty());
  CHECK(out.size() == 2);
  CHECK(torn == 1);
  CHECK(out[1].where == p + ":2");
  // a bad line that is not the last is an error even so
  std::ofstream(p) << record_line(1).substr(0, 40) << "\n" << whole;
  out.clear();
  CHECK(cli::read_records(p, out, {}, &torn).find(":1: error:") != std::string::npos);
  std::filesystem::remove(p);
}
