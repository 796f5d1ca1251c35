#include "tools/norm/paths.h"

#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST_CASE("write_atomically: a file whole or not at all, a device written to as it is, the reason on failure") {
  fs::path dir = fs::temp_directory_path() / ("norm-paths-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::path f = dir / "out.txt";
  CHECK(norm::cli::write_atomically(f.string(), "one\n").empty());
  CHECK(norm::cli::write_atomically(f.string(), "two\n").empty());
  std::stringstream ss;
  ss << std::ifstream(f).rdbuf();
  CHECK(ss.str() == "two\n");
  CHECK_FALSE(fs::exists(dir / "out.txt.tmp"));
  // -o /dev/null: written to, and still the device afterwards
  CHECK(norm::cli::write_atomically("/dev/null", "x").empty());
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  CHECK(norm::cli::write_atomically((dir / "no/such/x").string(), "x") ==
        "cannot write `" + (dir / "no/such/x").string() + "`: No such file or directory");
  CHECK(norm::cli::write_atomically(dir.string(), "x") == "cannot write `" + dir.string() + "`: it is a directory");
  fs::remove_all(dir);
}
