// Progress of a long command on standard error, only when standard error is a terminal (isatty(2)):
// one line rewritten in place with a carriage return ("apo observe: frames read 120/450, 2 tasks
// found"), erased when the command's work is done, so that its report starts on a clean line. When
// standard error is a file or a pipe the callback is empty and nothing extra is written.
#pragma once

#include <string>

#include "engine/core/progress.hpp"

namespace apo::cli {

class TerminalProgress {
 public:
  /// `command` opens the line ("apo observe"). `terminal`: whether to show anything (default: whether
  /// standard error is a terminal).
  explicit TerminalProgress(std::string command);
  TerminalProgress(std::string command, bool terminal);
  /// Erases the line if one was written.
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  /// The callback to give the loops: empty when standard error is no terminal.
  core::Progress progress();
  /// Erases the line now (before the command prints its report).
  void finish();

 private:
  std::string command_;
  bool terminal_;
  bool written_ = false;
};

}  // namespace apo::cli
