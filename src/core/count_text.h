// Counts in messages with the noun agreeing: "1 rib", "8 ribs", "1 vertex", "3 vertices".
#pragma once

#include <string>

namespace unfurl {

// The noun alone, singular for exactly one and `plural` (default: `singular` + "s") otherwise.
inline std::string Noun(long long count, const std::string& singular, const std::string& plural = "") {
  if (count == 1) return singular;
  return plural.empty() ? singular + "s" : plural;
}

// "<count> <noun>", the noun as Noun() chooses it.
inline std::string CountText(long long count, const std::string& singular, const std::string& plural = "") {
  return std::to_string(count) + " " + Noun(count, singular, plural);
}

}  // namespace unfurl
