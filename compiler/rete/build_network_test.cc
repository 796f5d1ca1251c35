// compile_norm() from several threads at once gives the networks (or the
// errors) it gives alone: norm/compile.h promises it is thread-safe, with
// the lock inside the library.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "norm/compile.h"
#include "runtime/dump.h"
#include "runtime/network.h"

namespace {

std::string result_of(const std::string& path) {
  std::string error;
  norm::rt::NetworkPtr net = norm::rt::compile_norm(path, error);
  return net ? norm::rt::dump_text(*net) : "error: " + error;
}

// Every .norm file of the golden cases and the shipped norms: good and bad
// programs of every syntax the grammar has.
std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const char* dir : {NORM_SOURCE_DIR "/tests/golden", NORM_SOURCE_DIR "/norms"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
      if (e.path().extension() == ".norm") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("compile_norm from eight threads gives what a serial compile gives") {
  const std::vector<std::string> files = corpus();
  REQUIRE(files.size() > 50);
  // In parallel first, while the parser's caches are cold (they fill as
  // new syntax is met, which is where unsynchronized parsers would race);
  // each thread in its own order.
  constexpr std::size_t kThreads = 8;
  std::vector<std::vector<std::string>> got(kThreads, std::vector<std::string>(files.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      std::vector<std::size_t> order(files.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::shuffle(order.begin(), order.end(), std::mt19937(static_cast<unsigned>(t + 1)));
      for (std::size_t i : order) got[t][i] = result_of(files[i]);
    });
  for (std::thread& th : threads) th.join();
  std::size_t compiled = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string alone = result_of(files[i]);
    compiled += alone.rfind("error: ", 0) != 0;
    for (std::size_t t = 0; t < kThreads; ++t) {
      INFO(files[i] << " in thread " << t);
      CHECK(got[t][i] == alone);
    }
  }
  CHECK(compiled > 10);
}
