// Sorting the short lists of a cycle (the candidate memories of a change,
// the operators proposed): usually one to three entries, where an insertion
// sort costs a few instructions and std::sort's set-up more than the work.
#pragma once

#include <algorithm>
#include <vector>

namespace norm::rt {

template <class T>
void sort_small(std::vector<T>& v) {
  if (v.size() > 8) {
    std::sort(v.begin(), v.end());
    return;
  }
  for (std::size_t i = 1; i < v.size(); ++i)
    for (std::size_t j = i; j > 0 && v[j - 1] > v[j]; --j) std::swap(v[j - 1], v[j]);
}

}  // namespace norm::rt
