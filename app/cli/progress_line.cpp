#include "app/cli/progress_line.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <utility>

namespace uscal::cli {

namespace {

std::atomic<bool> g_quiet{false};

// Guards stderr between the progress line and the lines printed above it.
std::mutex& TerminalMutex() {
  static std::mutex mutex;
  return mutex;
}
bool g_line_on_screen = false;  // under TerminalMutex()

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

int TerminalColumns() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 10) return size.ws_col;
  return 80;
}

// "0:09", "12:34", "1:02:03".
std::string FormatDuration(double seconds) {
  const long long s = std::llround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%lld:%02lld", s / 60, s % 60);
  }
  return text;
}

std::string FormatRate(double per_second) {
  char text[32];
  std::snprintf(text, sizeof(text), per_second >= 100 ? "%.0f" : "%.1f", per_second);
  return text;
}

}  // namespace

void SetProgressLinesQuiet(bool quiet) { g_quiet.store(quiet); }

ProgressLine::ProgressLine(std::string unit)
    : unit_(std::move(unit)),
      enabled_(!g_quiet.load() && ::isatty(STDOUT_FILENO) == 1 && ::isatty(STDERR_FILENO) == 1) {}

ProgressLine::~ProgressLine() { Finish(); }

std::string ProgressLine::Format(const JobProgress& progress, const std::string& unit,
                                 int64_t done_in_stage, double seconds_in_stage) {
  const std::string counted = unit.empty() ? "" : " " + unit;
  std::string text = progress.stage + ": " + std::to_string(progress.done);
  if (progress.total > 0) text += "/" + std::to_string(progress.total);
  text += counted;
  // Below a fifth of a second the rate is mostly start-up noise.
  if (done_in_stage <= 0 || seconds_in_stage < 0.2) return text;
  const double rate = static_cast<double>(done_in_stage) / seconds_in_stage;
  text += ", " + FormatRate(rate) + (unit.empty() ? "" : counted) + "/s";
  if (progress.total > 0 && progress.done >= progress.total) {
    text += ", done in " + FormatDuration(seconds_in_stage);
  } else if (progress.total > 0) {
    const double left = static_cast<double>(progress.total - progress.done) / rate;
    text += ", " + FormatDuration(left) + " left";
  }
  return text;
}

void ProgressLine::Show(const JobProgress& progress) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  const bool new_stage = !shown_ || progress.stage != stage_;
  if (new_stage) {
    stage_ = progress.stage;
    stage_start_done_ = progress.done;
    stage_start_ = now;
  }
  last_ = progress;
  const bool last_count = progress.total > 0 && progress.done >= progress.total;
  if (!new_stage && !last_count && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  Draw(progress);
}

JobControl::ProgressCallback ProgressLine::Callback() {
  return [this](const JobProgress& progress) { Show(progress); };
}

void ProgressLine::Draw(const JobProgress& progress) {
  const double seconds = std::chrono::duration<double>(Clock::now() - stage_start_).count();
  std::string text = Format(progress, unit_, progress.done - stage_start_done_, seconds);
  const size_t columns = static_cast<size_t>(TerminalColumns() - 1);
  if (text.size() > columns) text.resize(columns);
  std::lock_guard<std::mutex> lock(TerminalMutex());
  // "\r" back to the line's start, ESC [ K erases what a longer earlier text left.
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  g_line_on_screen = true;
  shown_ = true;
}

void ProgressLine::Finish() {
  if (!shown_) return;
  Draw(last_);
  std::lock_guard<std::mutex> lock(TerminalMutex());
  std::fputc('\n', stderr);
  std::fflush(stderr);
  g_line_on_screen = false;
  shown_ = false;
}

void PrintLineAboveProgress(const std::string& line) {
  std::lock_guard<std::mutex> lock(TerminalMutex());
  if (g_line_on_screen) std::fputs("\r\033[K", stderr);
  g_line_on_screen = false;
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace uscal::cli
