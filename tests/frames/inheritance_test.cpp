#include "engine/frames/detail/inheritance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "engine/frames/knowledge_base.hpp"

namespace apo::frames {
namespace {

std::vector<std::string> names(const Frame& f) {
  std::vector<std::string> out;
  for (const Frame* a : f.linearisation()) out.push_back(a->name());
  return out;
}

//      top
//     /   \.
//  left   right
//     \   /
//     bottom
TEST(Inheritance, DiamondPutsSharedAncestorLast) {
  const auto kb = KnowledgeBase::from_text(R"(
frame: top
---
frame: left
is-a: top
---
frame: right
is-a: top
---
frame: bottom
is-a: [left, right]
)");
  EXPECT_EQ(names(kb.frame("bottom")), (std::vector<std::string>{"bottom", "left", "right", "top"}));
  EXPECT_TRUE(kb.frame("bottom").is_a(kb.frame("top")));
  EXPECT_FALSE(kb.frame("left").is_a(kb.frame("right")));
}

// The classic example of the C3 paper (Barrett et al. 1996), as Python documents it.
TEST(Inheritance, MatchesTheClassicC3Example) {
  const auto kb = KnowledgeBase::from_text(R"(
frame: O
---
{frame: A, is-a: O}
---
{frame: B, is-a: O}
---
{frame: C, is-a: O}
---
{frame: D, is-a: O}
---
{frame: E, is-a: O}
---
{frame: K1, is-a: [A, B, C]}
---
{frame: K2, is-a: [D, B, E]}
---
{frame: K3, is-a: [D, A]}
---
{frame: Z, is-a: [K1, K2, K3]}
)");
  EXPECT_EQ(names(kb.frame("Z")),
            (std::vector<std::string>{"Z", "K1", "K2", "K3", "D", "A", "B", "C", "E", "O"}));
}

TEST(Inheritance, InconsistentOrderHasNoLinearisation) {
  // X says a before b, Y says b before a: Z(X, Y) cannot keep both.
  EXPECT_FALSE(c3_linearise(5, {3, 4}, {{3, 1, 2}, {4, 2, 1}}).has_value());
  std::vector<Diagnostic> d;
  KnowledgeBase::from_texts({{"h.yaml", R"(frame: a
---
frame: b
---
{frame: x, is-a: [a, b]}
---
{frame: y, is-a: [b, a]}
---
{frame: z, is-a: [x, y]}
)"}},
                            d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].str(),
            "h.yaml:9:9: cannot linearise frame 'z': the orders of its parents (x, y) contradict each other");
}

// Seeded random hierarchies: the linearisation holds exactly the ancestors (found independently by a
// graph walk), every frame comes before its parents, and parents keep the order they are written in.
TEST(Inheritance, RandomHierarchiesKeepC3Invariants) {
  std::mt19937 rng(20261213);
  int linearised = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 12);
    std::string yaml;
    std::vector<std::vector<int>> parents(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      // Parents among earlier frames only: a DAG.
      std::vector<int> candidates;
      for (int j = 0; j < i; ++j) candidates.push_back(j);
      std::shuffle(candidates.begin(), candidates.end(), rng);
      const std::size_t k = std::min<std::size_t>(candidates.size(), rng() % 4);
      parents[static_cast<std::size_t>(i)].assign(candidates.begin(),
                                                  candidates.begin() + static_cast<long>(k));
      yaml += "frame: f" + std::to_string(i) + "\nis-a: [";
      for (std::size_t p = 0; p < k; ++p) yaml += (p ? ", f" : "f") + std::to_string(candidates[p]);
      yaml += "]\n---\n";
    }
    std::vector<Diagnostic> diagnostics;
    const auto kb = KnowledgeBase::from_texts({{"r.yaml", yaml}}, diagnostics);
    for (int i = 0; i < n; ++i) {
      const Frame& f = kb.frame("f" + std::to_string(i));
      // Independent ancestor set by depth-first walk.
      std::set<std::string> expected;
      std::vector<int> todo{i};
      while (!todo.empty()) {
        const int x = todo.back();
        todo.pop_back();
        if (!expected.insert("f" + std::to_string(x)).second) continue;
        for (int p : parents[static_cast<std::size_t>(x)]) todo.push_back(p);
      }
      // A frame whose linearisation (or an ancestor's) failed is checked for its ancestor set only.
      const bool failed = std::any_of(diagnostics.begin(), diagnostics.end(), [&](const Diagnostic& d) {
        return std::any_of(expected.begin(), expected.end(), [&](const std::string& a) {
          return d.message.find("frame '" + a + "'") != std::string::npos;
        });
      });
      const auto lin = names(f);
      EXPECT_EQ(std::set<std::string>(lin.begin(), lin.end()), expected);
      EXPECT_EQ(std::set<std::string>(lin.begin(), lin.end()).size(), lin.size()) << "no repeats";
      if (failed) continue;
      ++linearised;
      auto pos = [&](const std::string& name) {
        return std::find(lin.begin(), lin.end(), name) - lin.begin();
      };
      for (const Frame* a : f.linearisation()) {
        for (std::size_t p = 0; p < a->parents().size(); ++p) {
          EXPECT_LT(pos(a->name()), pos(a->parents()[p]->name()));
          if (p > 0) {
            EXPECT_LT(pos(a->parents()[p - 1]->name()), pos(a->parents()[p]->name()));
          }
        }
      }
    }
  }
  EXPECT_GT(linearised, 1000);
}

}  // namespace
}  // namespace apo::frames
