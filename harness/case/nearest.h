// "Did you mean ...?" for unknown keys, enum values and backend names.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glc {

// Levenshtein distance (insertions, deletions, substitutions, each costing 1).
int edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word`, if it is close enough to be a plausible typo: at most a third
// of the longer word's letters differ (and at least 1 may).
std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates);

// " (did you mean 'X'?)" or, when nothing is close, " (expected one of: a, b, c)".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace glc
