#include "engine/cli/terminal_progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace apo::cli {

TerminalProgress::TerminalProgress(std::string command)
    : TerminalProgress(std::move(command), ::isatty(STDERR_FILENO) == 1) {}

TerminalProgress::TerminalProgress(std::string command, bool terminal)
    : command_(std::move(command)), terminal_(terminal) {}

TerminalProgress::~TerminalProgress() { finish(); }

core::Progress TerminalProgress::progress() {
  if (!terminal_) return {};
  return [this](const core::ProgressStep& step) {
    // The line from its start, then erase what a longer previous line left (ANSI "erase to end").
    std::string line = "\r" + command_ + ": " + std::string(step.what) + " " + std::to_string(step.done);
    if (step.total > 0) line += "/" + std::to_string(step.total);
    if (step.tasks_found >= 0)
      line +=
          ", " + std::to_string(step.tasks_found) + (step.tasks_found == 1 ? " task" : " tasks") + " found";
    line += "\x1b[K";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
    written_ = true;
  };
}

void TerminalProgress::finish() {
  if (!written_) return;
  std::fputs("\r\x1b[K", stderr);
  std::fflush(stderr);
  written_ = false;
}

}  // namespace apo::cli
