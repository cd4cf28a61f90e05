#pragma once
// The sweep behind the live calibration's needs (issue 20, docs/live-calibration.md,
// "Thresholds"): the least range of each motion with which most simulated scans still
// become good enough. One motion is narrowed at a time (scan_trajectory's tilt, rock and
// twist ranges, the depth range) while the others keep the protocol's range; each scan is
// fed to the live calibration frame by frame, as a live run would be. The need of a motion
// is then the least it held, at a first good enough solve, on the ranges that still left
// `quorum` of the seeds good enough (down to the narrowest such range).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"
#include "core/session/live_calibration_options.h"
#include "core/session/live_calibration_status.h"
#include "core/util/job_control.h"

namespace uscal {

struct NeedsSweepOptions {
  Phantom phantom = Phantom::kCambridge;  // single-wall or cambridge
  int seeds = 10;                         // seeds 1..seeds
  int quorum = 8;                         // of them, how many must become good enough
  int frames = 900;
  double frame_rate_hz = 30;
  int width = 640, height = 480;
  int solve_every_frames = 15;
  double target_mm = 0.5;      // the good enough rule (LiveCalibrationOptions')
  double max_condition = 100;
  // The ranges tried, as fractions of the protocol's, from the widest down; a motion's sweep
  // stops at the first that leaves fewer than `quorum` seeds good enough.
  std::vector<double> fractions = {1, 0.7, 0.5, 0.35, 0.25, 0.15, 0.1, 0.05, 0};
  // The motions narrowed (the lateral range is the ROI's: a line spans it in every frame).
  std::vector<ProbeMotion> motions = {ProbeMotion::kTilt, ProbeMotion::kRock, ProbeMotion::kTwist,
                                      ProbeMotion::kDepth};

  bool IsValid(std::string* why) const;
};

// One range of one motion, over the seeds.
struct NeedsSweepRow {
  ProbeMotion motion = ProbeMotion::kTilt;
  double fraction = 1;  // of the protocol's range
  double range = 0;     // the range asked: degrees peak to peak, or percent of the depth
  int seeds = 0;
  int good = 0;         // seeds that became good enough
  // Of those, at the first good enough solve: the least the motion held (its coverage
  // measure, degrees or percent), and the mean frames taken.
  std::optional<double> least_held;
  double mean_frames = 0;
  bool passed(int quorum) const { return good >= quorum; }
};

struct NeedsSweepReport {
  NeedsSweepOptions options;
  std::vector<NeedsSweepRow> rows;  // per motion, widest range first
  // The needs: per swept motion, the least least_held of its passing rows rounded down to 5
  // (0 when no row passed); the motions not swept (lateral: the ROI's rule,
  // LateralNeedWithin) keep CoverageNeedsFor's.
  CoverageNeeds needs;

  std::string BriefReport() const;  // the chosen needs, one line
  std::string FullReport() const;   // the table (markdown) and the needs
};

// The first good enough status of `scan` fed to a live calibration with `options` frame by
// frame on the calling thread (deterministic); none when it never became good enough.
std::optional<LiveCalibrationStatus> FirstGoodEnough(const TrackedSequence& scan,
                                                     const LiveCalibrationOptions& options);

// `on_row` is called as each row is done (the sweep takes minutes). Throws InputError for
// invalid options. A cancelled sweep returns the rows done.
NeedsSweepReport SweepNeeds(const NeedsSweepOptions& options,
                            const std::function<void(const NeedsSweepRow&)>& on_row = {},
                            const JobControl* control = nullptr);

}  // namespace uscal
