// Progress of a long loop (frames rendered, range images read, tasks observed), reported to the caller
// through a callback: the modules below the command never print, and the `apo` command shows the steps
// on standard error when it is a terminal (engine/cli/terminal_progress.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

namespace apo::core {

/// One step of a loop: `done` of `total` units of `what` ("frames read", "tasks observed"), and how
/// many tasks the work has found so far (-1 when this loop does not know).
struct ProgressStep {
  std::string_view what;
  std::size_t done = 0;
  std::size_t total = 0;
  int tasks_found = -1;
};

/// Called after each step, on the caller's thread; an empty function is no report.
using Progress = std::function<void(const ProgressStep&)>;

/// Calls `progress` with `step` when it is set.
inline void report(const Progress& progress, const ProgressStep& step) {
  if (progress) progress(step);
}

}  // namespace apo::core
