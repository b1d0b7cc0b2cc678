#include "engine/frames/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace apo::frames {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: two back (for swaps), one back, and the current one.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[n];
}

namespace {

// The edit distance of `a` and `b` when it is at most `limit`, else limit + 1: the lengths must differ
// by at most `limit`, and the programme stops at the first row whose every entry is past the limit (a
// row's least entry never decreases two rows on). So a search over many candidates costs little more
// than reading them.
std::size_t edit_distance_within(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t gap = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (gap > limit) return limit + 1;
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  std::size_t least_before = 0;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    std::size_t least = current[0];
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
      least = std::min(least, current[j]);
    }
    // A swap reaches back two rows, so both this row and the one before must be past the limit.
    if (least > limit && least_before > limit) return limit + 1;
    least_before = least;
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return std::min(previous[n], limit + 1);
}

}  // namespace

std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string>& candidates,
                                       std::size_t max_count) {
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  std::vector<std::pair<std::size_t, const std::string*>> near;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    const std::size_t d = edit_distance_within(name, c, limit);
    if (d <= limit && d < name.size()) near.emplace_back(d, &c);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Only the nearest: a name one edit away hides those two away.
  std::vector<std::string> out;
  for (const auto& [d, c] : near) {
    if (out.size() == max_count || d > near.front().first) break;
    if (std::find(out.begin(), out.end(), *c) == out.end()) out.push_back(*c);
  }
  return out;
}

namespace {

std::string join_or(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const auto near = nearest_names(name, candidates);
  return near.empty() ? std::string() : "; did you mean " + join_or(near) + "?";
}

std::string did_you_mean_or_list(std::string_view name, const std::vector<std::string>& candidates,
                                 std::string_view what) {
  std::string near = did_you_mean(name, candidates);
  if (!near.empty() || candidates.empty()) return near;
  std::string out = " (" + std::string(what) + ": ";
  for (std::size_t i = 0; i < candidates.size(); ++i) out += (i > 0 ? ", " : "") + candidates[i];
  return out + ")";
}

}  // namespace apo::frames
