#pragma once
// colibri command line: progress of long runs on stderr (--progress).
//
//   auto    (default) as `always` when stderr is a terminal, else nothing
//   always  on a terminal one line rewritten in place ('\r') and cleared at
//           the end; on a pipe or file one line per report
//   never   nothing

#include <cstdio>
#include <string>

#include "args.hpp"
#include "colibri/colibri.hpp"

namespace colibri_cli {

class ProgressLine {
 public:
  /// `terminal`: whether `stream` is a terminal (isatty).
  ProgressLine(ProgressMode mode, bool terminal, std::FILE* stream = stderr);
  /// For stderr, asking isatty(2).
  explicit ProgressLine(ProgressMode mode);

  /// The callback for TrimSpec::progress and SimulationOptions::progress;
  /// null when nothing is to be shown (`never`, or `auto` on a pipe), so that
  /// solvers skip the reports. The callback refers to this object.
  colibri::ProgressCallback Callback();

  /// Clears a line left by a task that ended without a `finished` report
  /// (a failed trim, an exception).
  void Clear();
  ~ProgressLine() { Clear(); }

  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  void Show(const colibri::ProgressReport& r);
  bool enabled_, in_place_;
  std::FILE* stream_;
  size_t shown_ = 0;  // characters of the line on screen (in place only)
};

/// "trim: 45% iteration 7, |eps| 3.1e-05" (no percentage when not known).
std::string FormatProgress(const colibri::ProgressReport& r);

}  // namespace colibri_cli
