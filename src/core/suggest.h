// "Did you mean ...?" for unknown keys, options and names: the nearest candidate by edit distance.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace unfurl {

// Levenshtein distance between a and b (unit costs for insertion, deletion and substitution).
int EditDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, or "" when none is near enough to be a likely typo.
// A candidate that is `word` plus a unit suffix ('fov' -> 'fov_deg') wins; otherwise the nearest by
// edit distance, if that is at most max(2, length / 3). Ties go to the candidate whose characters
// are closest in code (so 'L3_mm' suggests 'L2_mm', not 'L0_mm'), then to the first listed.
std::string NearestName(std::string_view word, const std::vector<std::string_view>& candidates);

// "; did you mean 'x'?" or "" — for appending to a message.
std::string DidYouMean(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace unfurl
