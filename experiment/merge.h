// Joining the records of a sharded sweep (`norm experiment merge`).
#pragma once

#include <string>
#include <vector>

#include "experiment/table.h"

namespace norm::exp {

// Checks that `records` are one sweep's: the same build of norm, norm base,
// scenario files and settings in every record (their digests, see
// provenance.h), every shard present and whole, no run twice. On success
// orders them by their place in the sweep and returns ""; otherwise returns
// the problems, one "norm: error: ..." line each, and leaves them as they are.
std::string join_shards(std::vector<RunRecord>& records);

}  // namespace norm::exp
