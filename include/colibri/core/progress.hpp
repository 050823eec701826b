#pragma once
/// @file
/// Progress of long runs (periodic trims, time marching of blade models,
/// sweeps). Solvers call a `ProgressCallback` now and then; what is shown, and
/// where, is the caller's choice (the command-line tool prints one line on
/// stderr, `--progress auto|always|never`). A null callback costs nothing.

#include <functional>
#include <string>

namespace colibri {

struct ProgressReport {
  std::string task;     ///< what is running, e.g. "trim", "simulate"
  double fraction = -1; ///< done so far in [0, 1]; negative when not known (iterations)
  std::string detail;   ///< one short line, e.g. "iteration 7, |eps| 3.1e-05"
  bool finished = false;///< the last report of this task
};

using ProgressCallback = std::function<void(const ProgressReport&)>;

}  // namespace colibri
