#pragma once

// Progress of one long render on stderr: nothing for renders that finish within the delay
// (a second by default), then a bar redrawn in place on a terminal, or plain lines at each
// tenth when stderr is a file or pipe (logs stay readable).

#include <chrono>
#include <cstdint>
#include <string>

namespace vellum::cli {

/// How progress is shown.
enum class ProgressStyle : std::uint8_t {
    kOff,    ///< Nothing (--quiet).
    kBar,    ///< "\r"-redrawn bar: stderr is a terminal and one document renders at a time.
    kLines,  ///< "vellum: FILE: 40%" lines, one per tenth reached.
};

/// The style for this process: kOff when `quiet`, kBar when stderr is a terminal (isatty) and
/// `exclusive` (no other render writes to stderr meanwhile), else kLines.
ProgressStyle progress_style(bool quiet, bool exclusive);

/// Reports one render's progress (RenderOptions::progress feeds update()). Not thread-safe:
/// one per render, on its thread.
class ProgressReporter {
  public:
    /// `label` names the document in the output (a bar shows its file name only); nothing is shown
    /// before `delay` has passed since construction. Default delay: 1 s.
    ProgressReporter(ProgressStyle style, std::string label,
                     std::chrono::milliseconds delay = std::chrono::seconds(1));
    /// Ends a bar left open (a failed render) with a newline.
    ~ProgressReporter();
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;

    /// The fraction done, in [0, 1] (clamped); 1 finishes the display.
    void update(double fraction);

  private:
    ProgressStyle style_;
    std::string label_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::milliseconds delay_;
    int shown_percent_ = -1;  // the last percentage drawn (bar) or tenth printed (lines) × 10
    bool bar_open_ = false;   // a bar is on the line, not yet ended with a newline
};

}  // namespace vellum::cli
