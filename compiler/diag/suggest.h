// "Did you mean": the nearest candidate by edit distance, as Ninja does.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace norm {

// Levenshtein distance, with an early exit once it exceeds `limit`.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

// The closest candidate within a distance that scales with the word's length
// (at most a third of it, at least 1, at most 3); "" when none is close.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean `x`?" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace norm
