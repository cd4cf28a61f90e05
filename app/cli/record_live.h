#pragma once
// `uscal record --live-calibrate PHANTOM` (cli.md, docs/live-calibration.md): the live
// calibration component fed with every recorded frame, one status line per solve, the
// observations appended beside the recording (S.lines.csv for the plane phantoms, S.points.csv
// for the wire phantoms and the cross-wire), and at the end the calibration and its report.
// The cross-wire's suggestions are confirmed by a key on stdin (space or Enter), the foot
// pedal, or all of them with --confirm-all (for tests and demos).
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/roi_flags.h"
#include "core/session/live_calibration_component.h"
#include "core/session/thread_job_runner.h"
#include "devices/acquisition_component.h"
#include "devices/device_set.h"
#include "devices/simulated_ultrasound.h"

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
  // Wire phantoms: the definition with N patterns or a PLUS configuration (one of them), and
  // the pixel spacing for the wire segmentation (0: the configuration's, or the simulated
  // probe's).
  std::string phantom_def;
  std::string config;
  double spacing = 0;
  // Cross-wire: confirm every suggestion (tests and demos: no person at the keyboard).
  bool confirm_all = false;
};

// A simulated wire phantom (--simulated wire, three-wire) is the definition given with
// --phantom-def (or the config's).
void UseLiveDefinitionInSimulation(const LiveRecordArguments& args, DeviceSetOptions* source);

class LiveRecording {
 public:
  // Checks the arguments (InputError naming the flag). `stop` ends the acquisition (at
  // "good enough" with --stop-when-good). `person`: the simulated operator who follows the
  // advice (--protocol operator-follows-advice), told the motion each status names.
  LiveRecording(const LiveRecordArguments& args, const std::string& recording_path,
                const DeviceSetOptions& source, std::function<void()> stop,
                std::shared_ptr<SimulatedOperatorLink> person = nullptr);

  // Sends every recorded frame of `observer` to the live calibration, and its triggers (the
  // foot pedal) as confirmations of the cross-wire's suggestion.
  void Attach(AcquisitionObserver* observer);
  // True when the user confirms suggestions (a cross-wire without --confirm-all).
  bool WantsConfirmations() const;
  // A key press or the pedal: confirm the suggestion on screen (from any thread).
  void Confirm();
  // On the main thread, between waits: runs what the workers posted.
  void Pump();
  // After the recording ended: the last solve, the final report, the outputs. Returns the
  // exit code (3 when --calibration-out was asked and the data determine no calibration).
  int Finish(const DeviceSetOptions& source);

 private:
  LiveRecordArguments args_;
  std::string recording_path_;
  std::function<void()> stop_;
  std::shared_ptr<SimulatedOperatorLink> person_;
  bool stop_sent_ = false;
  bool started_ = false;
  std::string start_error_;  // why the component refused to start
  ThreadJobRunner runner_;
  std::unique_ptr<LiveCalibrationComponent> component_;
  long long suggested_frames_ = 0;  // cross-wire: frames segmented with a suggestion
};

}  // namespace uscal::cli
