// Runs many closed-loop runs over a pool of threads (one run per thread at
// a time; each run is deterministic, so the results do not depend on the
// number of jobs or the order they finish in).
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "experiment/closed_loop.h"

namespace norm::exp {

// `done(index, result)` is called once per spec that was started, from the
// worker threads, one call at a time. Once `stop` (if given) is true no
// spec is started; those running stop through their own RunSpec::cancel.
void run_sweep(const std::vector<RunSpec>& specs, int jobs,
               const std::function<void(std::size_t, RunResult&&)>& done,
               const std::atomic<bool>* stop = nullptr);

}  // namespace norm::exp
