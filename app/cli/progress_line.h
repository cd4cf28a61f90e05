#pragma once
// The progress line of long CLI jobs (docs/cli.md): "detecting lines: 1200/4000 frames,
// 310 frames/s, 0:09 left", redrawn in place on stderr at most ten times a second and driven
// by a JobControl's progress callback. Drawn only when both stdout and stderr are terminals
// and --quiet was not given: pipes, logs and scripts get none of it.
#include <chrono>
#include <cstdint>
#include <string>

#include "core/util/job_control.h"

namespace uscal::cli {

// --quiet turns the progress lines of this process off.
void SetProgressLinesQuiet(bool quiet);

class ProgressLine {
 public:
  // `unit` names what is counted ("frames"; "" for bare counts).
  explicit ProgressLine(std::string unit);
  ~ProgressLine();  // Finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // A new stage restarts the rate; redraws are at most every 100 ms but for the last count.
  void Show(const JobProgress& progress);
  // For JobControl (which serialises its calls).
  JobControl::ProgressCallback Callback();
  // The last figures stay on screen, followed by a newline; nothing when never drawn.
  void Finish();

  // One line's text: the stage, done[/total] unit, the rate once measurable, the time left
  // when the total is known (the time taken once it is reached).
  static std::string Format(const JobProgress& progress, const std::string& unit,
                            int64_t done_in_stage, double seconds_in_stage);

 private:
  using Clock = std::chrono::steady_clock;
  void Draw(const JobProgress& progress);

  std::string unit_;
  bool enabled_;
  JobProgress last_;
  std::string stage_;
  int64_t stage_start_done_ = 0;
  Clock::time_point stage_start_;
  Clock::time_point last_draw_;
  bool shown_ = false;
};

// One line on stderr (a log line, a device's message) that first clears a progress line
// being drawn; the progress line comes back at its next update.
void PrintLineAboveProgress(const std::string& line);

}  // namespace uscal::cli
