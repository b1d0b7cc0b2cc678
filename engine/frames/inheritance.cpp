#include "engine/frames/inheritance.hpp"

#include <algorithm>

namespace apo::frames {

std::optional<std::vector<FrameId>> c3_linearise(
    FrameId self, const std::vector<FrameId>& parents,
    const std::vector<std::vector<FrameId>>& parent_linearisations) {
  // The sequences to merge: each parent's linearisation, then the parent list itself.
  std::vector<std::vector<FrameId>> seqs = parent_linearisations;
  seqs.push_back(parents);
  std::vector<std::size_t> head(seqs.size(), 0);
  std::vector<FrameId> out{self};

  auto in_tail = [&](FrameId candidate) {
    for (std::size_t s = 0; s < seqs.size(); ++s) {
      const auto& seq = seqs[s];
      if (std::find(seq.begin() + static_cast<std::ptrdiff_t>(head[s]) + 1, seq.end(), candidate) !=
          seq.end()) {
        return true;
      }
    }
    return false;
  };

  // Repeatedly take the first head that appears in no tail.
  while (true) {
    bool any_left = false;
    bool took = false;
    for (std::size_t s = 0; s < seqs.size() && !took; ++s) {
      if (head[s] >= seqs[s].size()) continue;
      any_left = true;
      const FrameId candidate = seqs[s][head[s]];
      if (in_tail(candidate)) continue;
      out.push_back(candidate);
      for (std::size_t t = 0; t < seqs.size(); ++t) {
        if (head[t] < seqs[t].size() && seqs[t][head[t]] == candidate) ++head[t];
      }
      took = true;
    }
    if (!any_left) return out;
    if (!took) return std::nullopt;
  }
}

}  // namespace apo::frames
