// "Did you mean ...?": the known names nearest a misspelt one, by edit distance (insertions, deletions,
// substitutions and swaps of two neighbouring characters each count 1). Used by every message about an
// unknown name (demon, parent, slot, facet, frame), so that they all suggest alike.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace apo::frames {

/// The edit distance between `a` and `b` (optimal string alignment: a swap of neighbours counts 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The names of `candidates` nearest `name`: those at the smallest distance found, at most `max_count`,
/// in the order given. A candidate counts only when its distance is at most max(2, length of `name` / 3)
/// and smaller than the length of `name`; `name` itself is never suggested.
std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string>& candidates,
                                       std::size_t max_count = 3);

/// The suggestion to append to a message about unknown `name`: "; did you mean X?" or
/// "; did you mean X, Y or Z?", or "" when nothing is near.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

/// Like did_you_mean(), but when nothing is near lists every candidate after `what`:
/// " (known demons: a, b, c)". Nothing when there are no candidates.
std::string did_you_mean_or_list(std::string_view name, const std::vector<std::string>& candidates,
                                 std::string_view what);

}  // namespace apo::frames
