#include "engine/frames/detail/inheritance.hpp"

#include <set>
#include <unordered_map>

namespace apo::frames {

std::optional<std::vector<FrameId>> c3_linearise(
    FrameId self, const std::vector<FrameId>& parents,
    const std::vector<std::vector<FrameId>>& parent_linearisations) {
  // The sequences to merge: each parent's linearisation, then the parent list itself.
  std::vector<const std::vector<FrameId>*> seqs;
  seqs.reserve(parent_linearisations.size() + 1);
  std::size_t total = 1;
  for (const auto& lin : parent_linearisations) {
    seqs.push_back(&lin);
    total += lin.size();
  }
  seqs.push_back(&parents);
  const std::size_t k = seqs.size();

  // The merge repeatedly takes the head of the first sequence whose head is in no sequence's tail, and
  // drops it from every head. Done literally, each take scans every tail: cubic in the length of an is-a
  // chain. Kept instead: how often each frame is in a tail, which sequences each frame heads, and the
  // sequences whose head is in no tail (ordered, so the first is the one the rule takes).
  std::vector<std::size_t> head(k, 0);
  std::unordered_map<FrameId, std::size_t> in_tails;
  std::unordered_map<FrameId, std::vector<std::size_t>> heading;
  in_tails.reserve(total);
  for (std::size_t s = 0; s < k; ++s) {
    const auto& seq = *seqs[s];
    for (std::size_t j = 1; j < seq.size(); ++j) ++in_tails[seq[j]];
    if (!seq.empty()) heading[seq[0]].push_back(s);
  }
  std::set<std::size_t> free;
  for (std::size_t s = 0; s < k; ++s) {
    if (!seqs[s]->empty() && !in_tails.contains((*seqs[s])[0])) free.insert(s);
  }

  std::vector<FrameId> out{self};
  out.reserve(total);
  while (!free.empty()) {
    const FrameId candidate = (*seqs[*free.begin()])[head[*free.begin()]];
    out.push_back(candidate);
    auto node = heading.extract(candidate);
    for (const std::size_t s : node.mapped()) {
      free.erase(s);
      const auto& seq = *seqs[s];
      if (++head[s] == seq.size()) continue;
      // The new head leaves the tail of s; once in no tail, every sequence it heads may be taken.
      const FrameId next = seq[head[s]];
      std::vector<std::size_t>& heads = heading[next];
      heads.push_back(s);
      if (--in_tails[next] == 0) free.insert(heads.begin(), heads.end());
    }
  }
  for (std::size_t s = 0; s < k; ++s) {
    if (head[s] < seqs[s]->size()) return std::nullopt;  // Every head left is in some tail.
  }
  return out;
}

}  // namespace apo::frames
