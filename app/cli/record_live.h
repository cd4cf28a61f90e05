#pragma once
// `uscal record --live-calibrate PHANTOM` (cli.md, docs/live-calibration.md): the live
// calibration component fed with every recorded frame, one status line per solve, the
// observations appended beside the recording (S.lines.csv), and at the end the calibration
// and its report.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/roi_flags.h"
#include "core/session/live_calibration_component.h"
#include "core/session/thread_job_runner.h"
#include "devices/acquisition_component.h"
#include "devices/device_set.h"

namespace uscal::cli {

struct LiveRecordArguments {
  std::string phantom;  // empty: no live calibration
  bool near_edge_echo = false;  // CalibrationOptions::near_edge_echo
  std::optional<double> near_edge_half_width_mm;  // ... ::near_edge_half_width_mm
  double target_mm = 0.5;
  double max_condition = LiveCalibrationOptions().max_condition;
  bool stop_when_good = false;
  int solve_every = LiveCalibrationOptions().solve_every_frames;
  double solve_every_s = LiveCalibrationOptions().solve_every_s;
  std::string calibration_out;
  std::string report;
  RoiFlags roi;  // none: the middle 80 % of the image
};

class LiveRecording {
 public:
  // Checks the arguments (InputError naming the flag). `stop` ends the acquisition (at
  // "good enough" with --stop-when-good).
  LiveRecording(const LiveRecordArguments& args, const std::string& recording_path,
                std::function<void()> stop);

  // Sends every recorded frame of `observer` to the live calibration.
  void Attach(AcquisitionObserver* observer);
  // On the main thread, between waits: runs what the workers posted.
  void Pump();
  // After the recording ended: the last solve, the final report, the outputs. Returns the
  // exit code (3 when --calibration-out was asked and the data determine no calibration).
  int Finish(const DeviceSetOptions& source);

 private:
  LiveRecordArguments args_;
  std::string recording_path_;
  std::function<void()> stop_;
  bool stop_sent_ = false;
  bool started_ = false;
  std::string start_error_;  // why the component refused to start
  ThreadJobRunner runner_;
  std::unique_ptr<LiveCalibrationComponent> component_;
};

}  // namespace uscal::cli
