#pragma once
// Suggestions for misspelt names ("did you mean ...?") by Levenshtein edit distance.
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace plume {

// Insertions, deletions and substitutions needed to turn a into b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is close enough to be the likely intent: at most a
// third of its letters wrong (at least one), and fewer edits than `word` has letters, so a
// one-letter key is never "corrected" into an unrelated one.
std::optional<std::string_view> closest_match(std::string_view word,
                                              std::span<const std::string_view> candidates);

}  // namespace plume
