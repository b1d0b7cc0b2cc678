// A problem found while loading or checking a knowledge base: where it is, what it is, and whether it
// stops the knowledge base from being used (an error) or only deserves a look (a warning).
#pragma once

#include <string>
#include <vector>

#include "engine/core/input_error.hpp"

namespace apo::frames {

/// One problem in a frame file.
struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string message;

  /// "file:line:column: message" for errors, "file:line:column: warning: message" for warnings.
  std::string str() const;
};

/// True when any diagnostic in `diagnostics` is an error.
bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace apo::frames
