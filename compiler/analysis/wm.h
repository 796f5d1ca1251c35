// A concrete working memory, as the schema allows it: the state's scalar
// attributes, and the input objects under it. Used for witnesses of the
// analysis, by its brute-force check, and by the reference matcher.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/program.h"

namespace norm {

struct WmObject {
  Index type = kNone;                       // an input's object type
  std::vector<std::optional<Value>> attrs;  // by the type's attribute index; nullopt: absent
};

struct WorkingMemory {
  // By state attribute index. Object-valued attributes are unused here (their
  // objects are in `objects`); derived attributes are computed, see below.
  std::vector<std::optional<Value>> state;
  std::vector<WmObject> objects;  // every object hangs under the state
  // Values of derived attributes (several rules may write several values),
  // by state attribute index; filled by elaborate().
  std::vector<std::vector<Value>> derived;

  static WorkingMemory empty(const Program& p);
};

// "topology=corridor density=sparse | agent: target=true distance=2 m"; with
// `relevant` (by type, then attribute) only the attributes marked true.
std::string format_wm(const Program& p, const WorkingMemory& wm);

}  // namespace norm
