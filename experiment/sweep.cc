#include "experiment/sweep.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

namespace norm::exp {

void run_sweep(const std::vector<RunSpec>& specs, int jobs,
               const std::function<void(std::size_t, RunResult&&)>& done, const std::atomic<bool>* stop) {
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < specs.size();) {
      if (stop && stop->load()) return;
      RunResult r = run_closed_loop(specs[i]);
      std::lock_guard<std::mutex> lock(mu);
      done(i, std::move(r));
    }
  };
  std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), specs.size());
  if (n <= 1) return worker();
  std::vector<std::thread> pool;
  for (std::size_t k = 0; k < n; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace norm::exp
