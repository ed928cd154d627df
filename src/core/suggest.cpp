// Edit distance and nearest-name suggestions.
#include "core/suggest.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <utility>

namespace unfurl {

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      const int substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string NearestName(std::string_view word, const std::vector<std::string_view>& candidates) {
  // the word without its unit is the likeliest slip of all
  for (std::string_view candidate : candidates) {
    for (std::string_view unit : {"_mm", "_deg", "_s", "_deg_s"}) {
      if (candidate.size() == word.size() + unit.size() &&
          candidate.substr(0, word.size()) == word && candidate.substr(word.size()) == unit) {
        return std::string(candidate);
      }
    }
  }
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  std::string_view best;
  std::pair<int, long> best_score{std::numeric_limits<int>::max(), 0};
  for (std::string_view candidate : candidates) {
    long closeness = std::numeric_limits<long>::max();
    if (candidate.size() == word.size()) {
      closeness = 0;
      for (std::size_t i = 0; i < word.size(); ++i) closeness += std::abs(word[i] - candidate[i]);
    }
    const std::pair<int, long> score{EditDistance(word, candidate), closeness};
    if (score.first <= limit && score < best_score) {
      best = candidate;
      best_score = score;
    }
  }
  return std::string(best);
}

std::string DidYouMean(std::string_view word, const std::vector<std::string_view>& candidates) {
  const std::string nearest = NearestName(word, candidates);
  return nearest.empty() ? "" : "; did you mean '" + nearest + "'?";
}

}  // namespace unfurl
