// Sorting and copying the short lists of a cycle (the candidate memories of
// a change, the operators proposed, the outputs): usually one to three
// entries, where an insertion sort or an element loop costs a few
// instructions and std::sort's set-up or a call to memcpy more than the work.
#pragma once

#include <algorithm>
#include <cstring>
#include <type_traits>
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

// dst = src, element by element; dst keeps its capacity (no allocation once
// it has held as many).
//
// A list of the same length as before (the usual case: the candidates or
// outputs of a cycle much like the last) is written in place. Growing goes
// through resize, whose out-of-line append costs more than the copy.
template <class T>
void assign_small(std::vector<T>& dst, const std::vector<T>& src) {
  const std::size_t n = src.size();
  if (dst.size() != n) dst.resize(n);
  T* out = dst.data();
  const T* in = src.data();
  if constexpr (std::is_trivially_copyable_v<T>) {
    // whole records (a Val in two words, not field by field)
    for (std::size_t i = 0; i < n; ++i) std::memcpy(static_cast<void*>(out + i), in + i, sizeof(T));
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = in[i];
  }
}

}  // namespace norm::rt
