#pragma once

// "Did you mean": the nearest of a set of valid names to a misspelt one, by
// Levenshtein distance (the one helper that option, config and CNN-layer
// errors share).

#include <algorithm>
#include <string>
#include <vector>

namespace artis::util {

/// Levenshtein distance between `a` and `b`.
inline size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min(
          {row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The candidate nearest to `name` (the first of equally near ones); empty
/// when there are no candidates.
inline std::string NearestName(const std::string& name,
                               const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const auto& c : candidates) {
    const size_t d = EditDistance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

/// " (did you mean 'x'?)" for the nearest candidate, or "" when none.
inline std::string DidYouMean(const std::string& name,
                              const std::vector<std::string>& candidates) {
  const std::string best = NearestName(name, candidates);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace artis::util
