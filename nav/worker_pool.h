// A fixed set of threads that run one job in n parts per call, the caller
// running part 0 itself: started once, so a control cycle does not pay for
// starting threads (which cost more than the work they would share).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace norm::nav {

class WorkerPool {
 public:
  explicit WorkerPool(int parts);  // parts - 1 threads
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // job(i) for every i in [0, parts), part 0 on the calling thread; returns
  // when all are done.
  void run(const std::function<void(int)>& job);
  int parts() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work(int part);

  std::mutex mu_;
  std::condition_variable start_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace norm::nav
