// `--dump=rete`: the network as stable text (a tree from the root, alpha
// memories listed apart) or as Graphviz, with the sharing visible: each
// node says how many productions use it.
#pragma once

#include <string>

#include "runtime/network.h"

namespace norm::rt {

std::string dump_text(const Network& n);
std::string dump_dot(const Network& n);
// Summary figures: nodes, shared nodes, alpha memories, productions.
struct NetworkStats {
  std::size_t alpha = 0, nodes = 0, joins = 0, shared = 0, productions = 0;
};
NetworkStats stats(const Network& n);

}  // namespace norm::rt
