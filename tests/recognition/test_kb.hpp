// Knowledge bases written in the recognition tests themselves.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::recognition::testing {

/// A knowledge base of (file name, text) pairs that must load without error.
inline frames::KnowledgeBase from_texts(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<frames::Diagnostic> diagnostics;
  frames::KnowledgeBase kb = frames::KnowledgeBase::from_texts(files, diagnostics);
  EXPECT_FALSE(frames::has_errors(diagnostics)) << diagnostics.front().str();
  return kb;
}

}  // namespace apo::recognition::testing
