#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace colibri_cli {

ProgressLine::ProgressLine(ProgressMode mode, bool terminal, std::FILE* stream)
    : enabled_(mode == ProgressMode::kAlways || (mode == ProgressMode::kAuto && terminal)),
      in_place_(terminal),
      stream_(stream) {}

ProgressLine::ProgressLine(ProgressMode mode) : ProgressLine(mode, isatty(2) == 1, stderr) {}

colibri::ProgressCallback ProgressLine::Callback() {
  if (!enabled_) return nullptr;
  return [this](const colibri::ProgressReport& r) { Show(r); };
}

std::string FormatProgress(const colibri::ProgressReport& r) {
  std::string s = r.task + ":";
  if (r.fraction >= 0.0) {
    char pct[16];
    std::snprintf(pct, sizeof pct, " %3.0f%%", 100.0 * std::min(1.0, r.fraction));
    s += pct;
  }
  if (!r.detail.empty()) s += " " + r.detail;
  return s;
}

void ProgressLine::Show(const colibri::ProgressReport& r) {
  const std::string line = FormatProgress(r);
  if (!in_place_) {
    std::fprintf(stream_, "%s\n", line.c_str());
  } else if (r.finished) {
    Clear();
    return;
  } else {
    // Rewrite the line, blanking what a longer previous line left.
    const size_t pad = shown_ > line.size() ? shown_ - line.size() : 0;
    std::fprintf(stream_, "\r%s%s", line.c_str(), std::string(pad, ' ').c_str());
    shown_ = line.size();
  }
  std::fflush(stream_);
}

void ProgressLine::Clear() {
  if (!in_place_ || shown_ == 0) return;
  std::fprintf(stream_, "\r%s\r", std::string(shown_, ' ').c_str());
  std::fflush(stream_);
  shown_ = 0;
}

}  // namespace colibri_cli
