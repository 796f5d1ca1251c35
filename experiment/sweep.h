// Runs many closed-loop runs over a pool of threads (one run per thread at
// a time; each run is deterministic, so the results do not depend on the
// number of jobs or the order they finish in).
#pragma once

#include <functional>
#include <vector>

#include "experiment/closed_loop.h"

namespace norm::exp {

// `done(index, result)` is called once per spec, from the worker threads,
// one call at a time.
void run_sweep(const std::vector<RunSpec>& specs, int jobs,
               const std::function<void(std::size_t, RunResult&&)>& done);

}  // namespace norm::exp
