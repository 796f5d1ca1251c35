// The chatter lint: two operators that set the outputs differently and are
// separated by nothing but one boundary of a perceived number (`^distance >
// 4 m` against `^distance < 4 m`, everything else able to hold for both),
// with neither keeping its mode by a hysteresis band or a dwell time (a
// test of ^previous, ^previous-since, ^time or a memory attribute). A
// reading that wavers around the boundary then switches the outputs on
// every crossing: the jerky speed changes of the thesis.
#pragma once

#include <vector>

#include "compiler/sema/program.h"

namespace norm {

struct Chatter {
  Index above = kNone, below = kNone;  // the operators on each side (production indices)
  Index type = kNone, attr = kNone;    // the perceived number: object type and attribute
  Value boundary;                      // SI
  Loc above_loc, below_loc;            // their tests of it
  Index output = kNone;                // an output they set differently
};

// Every such pair and boundary, in operator order. Each candidate is
// confirmed by the analysis' search (both operators proposed in one
// working memory once the two boundary tests are left out); `work` is its
// budget of search steps.
std::vector<Chatter> find_chatter(const Program& p, long& work);

}  // namespace norm
