// apo::InputError: the one exception type for bad input from a user (a frame file, a world model, a
// mesh, an image, a command-line value). It carries where the fault is (file, line, column; line and
// column are 1-based, 0 when unknown) and the chain of work that led there, so that every module reports
// `file:line:column: message` the same way. The `apo` command prints what() and exits 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace apo {

/// A place in a user's file. Line and column are 1-based; 0 means unknown (then they are not printed).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:column", "file:line", "file", or "" when nothing is known.
  std::string str() const;
};

/// Bad input from a user. what() is "file:line:column: message" followed by one line per context
/// ("  while filling slot grasp of S-to-A#1"), innermost first.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string message, std::vector<std::string> context = {});

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::vector<std::string>& context() const { return context_; }

  /// A copy with one more line of context appended (the caller's view of the failure).
  InputError with_context(std::string line) const;

 private:
  static std::string format(const SourceLocation& where, const std::string& message,
                            const std::vector<std::string>& context);
  SourceLocation where_;
  std::string message_;
  std::vector<std::string> context_;
};

}  // namespace apo
