#pragma once

#include <string>
#include <vector>

namespace covnav::core {

/// The candidate nearest to `word` by edit distance (insertions, deletions, substitutions and
/// swaps of neighbours), or "" when none is within a third of the word's length (at least 2):
/// the "did you mean" of unknown names.
std::string closestName(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace covnav::core
