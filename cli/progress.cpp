// Progress display (progress.h).
#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace vellum::cli {
namespace {

constexpr int kBarCells = 30;

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

ProgressStyle progress_style(bool quiet, bool exclusive) {
    if (quiet) return ProgressStyle::kOff;
    return exclusive && isatty(STDERR_FILENO) != 0 ? ProgressStyle::kBar : ProgressStyle::kLines;
}

ProgressReporter::ProgressReporter(ProgressStyle style, std::string label,
                                   std::chrono::milliseconds delay)
    : style_(style),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      delay_(delay) {
    // A bar must fit the terminal's line or "\r" redraws wrap into a scroll: the file name
    // alone there; lines keep the path as given, like error messages.
    if (style_ == ProgressStyle::kBar) label_ = std::filesystem::path(label_).filename().string();
}

ProgressReporter::~ProgressReporter() {
    if (bar_open_) std::fputc('\n', stderr);
}

void ProgressReporter::update(double fraction) {
    if (style_ == ProgressStyle::kOff) return;
    if (std::chrono::steady_clock::now() - start_ < delay_) return;
    fraction = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    const int percent = static_cast<int>(fraction * 100.0);
    const bool done = fraction >= 1.0;
    if (style_ == ProgressStyle::kLines) {
        // A line per tenth reached (and the last), so a log gets at most eleven.
        const int tenth = percent / 10 * 10;
        if (tenth <= shown_percent_ && !done) return;
        if (done && shown_percent_ == 100) return;
        shown_percent_ = done ? 100 : tenth;
        std::fprintf(stderr, "vellum: %s: %d%% (%.1f s)\n", label_.c_str(), shown_percent_,
                     seconds_since(start_));
        return;
    }
    if (percent == shown_percent_ && !done) return;
    shown_percent_ = percent;
    const int filled = static_cast<int>(fraction * kBarCells);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarCells, '.');
    // One write per redraw, so a bar never tears mid-line.
    std::fprintf(stderr, "\rvellum: %s [%s] %3d%% %.1f s%s", label_.c_str(), bar.c_str(), percent,
                 seconds_since(start_), done ? "\n" : "");
    std::fflush(stderr);
    bar_open_ = !done;
}

}  // namespace vellum::cli
