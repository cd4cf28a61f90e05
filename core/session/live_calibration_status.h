#pragma once
// What a live calibration shows after every solve (issue 20, "Coverage and guidance"): the
// frames taken and waiting, the solves done, coverage per motion (measured against needed),
// the scaled condition number, the predicted precision of the image corner with its history,
// the one line of advice and the "good enough" verdict. One struct for CLI and GUI alike.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_report.h"
#include "core/session/live_calibration_machine.h"
#include "core/session/live_coverage.h"

namespace uscal {

// One point of the precision chart: after the solve over the first `frames` frames.
struct PrecisionSample {
  long long frames = 0;        // frames received when the solve's data were taken
  long long frames_used = 0;   // of them, frames with features (lines) in the solve
  double time_s = 0;           // the newest frame's timestamp minus the first's
  double precision_mm = 0;     // predicted RMS error of the corner; 0 when not determined
  double condition = 0;        // scaled condition number; 0 when not determined
  bool determined = false;     // false: the data could not determine the calibration
  std::string advice;          // the status's advice after this solve
};

struct LiveCalibrationStatus {
  LiveState state = LiveState::kIdle;
  // Frames given to the component; segmented so far; with features (an accepted line);
  // received but not yet in a finished solve (queued behind the solver or the segmenter).
  long long frames_received = 0;
  long long frames_segmented = 0;
  long long frames_with_features = 0;
  long long frames_queued = 0;
  // What frames with features have: "lines" (plane phantoms), "dots" (every wire's dot
  // labelled) or "confirmed" (a cross-wire suggestion the user confirmed).
  std::string features_word = "lines";
  // The engine of the newest determined solve (CalibrationReport::method), "" before it.
  std::string engine;
  int solves_done = 0;    // solves finished, determined or not
  int solves_failed = 0;  // of them, the data could not determine the calibration
  // From the newest solve (empty before the first).
  std::vector<MotionCoverageItem> coverage;
  double scaled_condition = 0;           // 0 before the first determined solve
  std::optional<double> precision_mm;    // the corner's; none when not determined
  std::vector<PrecisionSample> history;  // one per solve, oldest first
  std::string advice;                    // one line, `uscal calibrate`'s words
  bool good_enough = false;
  double target_mm = 0.5;
  double max_condition = 100;
  // The newest solve's calibration when determined (with its condition numbers, precision,
  // warnings); the one to review and export after Stop.
  std::optional<CalibrationReport> calibration;
  // Seconds from a frame's arrival (RequestAddFrame) to the end of the first solve that used
  // it: of the newest solve's newest frame, and the largest so far.
  double latency_s = 0;
  double max_latency_s = 0;

  // One line per solve: "frames 240 (180 with lines, 0 queued), solve 8: precision 0.71 mm,
  // condition 42; tilt 18/20 deg, ... ; advice: ...".
  std::string BriefReport() const;
  // Every figure, then the calibration's full report when there is one.
  std::string FullReport() const;
  // The status as JSON (docs/formats.md 2.7), the calibration's report inside.
  std::string ToJson() const;
};

// The IGSTK XML of a live run's calibration, as `uscal record --calibration-out` and the
// studio (NAME.calibration.xml) write it, described as "US calibration - cambridge phantom
// (uscal, live)". `path` is where it goes (IGSTK XML names it).
std::string LiveCalibrationXml(const CalibrationReport& report, Phantom phantom,
                               const std::string& path);

}  // namespace uscal
