#include "core/session/live_needs_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/geometry/fixed_angles.h"
#include "core/session/job_runner.h"
#include "core/session/live_calibration_component.h"
#include "core/simulation/advice_following_operator.h"
#include "core/simulation/scan_trajectory.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

// The protocol's range of `motion`: degrees peak to peak, or the depth range in percent.
double FullRange(ProbeMotion motion, const MotionRanges& ranges) {
  switch (motion) {
    case ProbeMotion::kTilt: return 2 * Degrees(ranges.max_out_of_plane);
    case ProbeMotion::kRock: return 2 * Degrees(ranges.max_in_plane);
    case ProbeMotion::kTwist: return 2 * Degrees(ranges.max_twist);
    case ProbeMotion::kDepth: return 100 * (ranges.depth_high - ranges.depth_low);
    case ProbeMotion::kLateral: break;
  }
  return 0;
}

// The sweep's scan of one seed: the paper protocol with the protocol's ranges.
SimulationOptions ScanOptions(const NeedsSweepOptions& o, uint64_t seed) {
  SimulationOptions s;
  s.phantom = o.phantom;
  s.seed = seed;
  s.frames = o.frames;
  s.frame_rate_hz = o.frame_rate_hz;
  s.width = o.width;
  s.height = o.height;
  return s;
}

LiveCalibrationOptions LiveOptions(const NeedsSweepOptions& o) {
  LiveCalibrationOptions live = LiveCalibrationOptions::For(o.phantom);
  live.solve_every_frames = o.solve_every_frames;
  live.target_mm = o.target_mm;
  live.max_condition = o.max_condition;
  return live;
}

// The scan with `motion` narrowed to `range` and the other rotations at the protocol's
// ranges, all given as ranges so every level turns the plane the same way (by one rotation
// vector, scan_trajectory.cpp).
SimulationOptions Narrowed(const NeedsSweepOptions& o, const MotionRanges& full, uint64_t seed,
                           ProbeMotion motion, double range) {
  SimulationOptions s = ScanOptions(o, seed);
  s.tilt_range_deg = motion == ProbeMotion::kTilt ? range : FullRange(ProbeMotion::kTilt, full);
  s.rock_range_deg = motion == ProbeMotion::kRock ? range : FullRange(ProbeMotion::kRock, full);
  s.twist_range_deg =
      motion == ProbeMotion::kTwist ? range : FullRange(ProbeMotion::kTwist, full);
  if (motion == ProbeMotion::kDepth) s.depth_range_fraction = range / 100;
  return s;
}

double Held(const LiveCalibrationStatus& status, ProbeMotion motion) {
  for (const MotionCoverageItem& item : status.coverage) {
    if (item.motion == motion) return item.measured;
  }
  return 0;
}

void SetNeed(CoverageNeeds* needs, ProbeMotion motion, double value) {
  switch (motion) {
    case ProbeMotion::kTilt: needs->tilt_deg = value; break;
    case ProbeMotion::kRock: needs->rock_deg = value; break;
    case ProbeMotion::kTwist: needs->twist_deg = value; break;
    case ProbeMotion::kDepth: needs->depth_fraction = value / 100; break;
    case ProbeMotion::kLateral: needs->lateral_fraction = value / 100; break;
  }
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

}  // namespace

bool NeedsSweepOptions::IsValid(std::string* why) const {
  if (phantom != Phantom::kSingleWall && phantom != Phantom::kCambridge) {
    return Fail(why, "the needs are swept for the plane phantoms: single-wall or cambridge");
  }
  if (seeds < 1 || quorum < 1 || quorum > seeds) {
    return Fail(why, "seeds must be >= 1 and the quorum 1 to seeds");
  }
  if (fractions.empty()) return Fail(why, "give at least one range fraction");
  for (size_t i = 0; i < fractions.size(); ++i) {
    if (!(fractions[i] >= 0 && fractions[i] <= 1) || (i > 0 && fractions[i] >= fractions[i - 1])) {
      return Fail(why, "the range fractions must fall from at most 1 to at least 0");
    }
  }
  if (motions.empty()) return Fail(why, "give at least one motion to narrow");
  for (const ProbeMotion motion : motions) {
    if (motion == ProbeMotion::kLateral) {
      return Fail(why, "the lateral range is the ROI's (a line spans it): not swept");
    }
  }
  return LiveOptions(*this).IsValid(why) && ScanOptions(*this, 1).IsValid(why);
}

std::optional<LiveCalibrationStatus> FirstGoodEnough(const TrackedSequence& scan,
                                                     const LiveCalibrationOptions& options) {
  InlineJobRunner runner;
  std::optional<LiveCalibrationStatus> first_good;
  LiveCalibrationEvents events;
  events.status_changed = [&first_good](const LiveCalibrationStatus& status) {
    if (status.good_enough && !first_good) first_good = status;
  };
  LiveCalibrationComponent live(&runner, events);
  if (!live.RequestSetOptions(options) || !live.RequestStart()) {
    throw InputError("the live calibration refused the sweep's options");
  }
  for (const TrackedFrame& frame : scan.frames) {
    if (first_good) break;
    live.RequestAddFrame(frame);
  }
  return first_good;
}

NeedsSweepReport SweepNeeds(const NeedsSweepOptions& options,
                            const std::function<void(const NeedsSweepRow&)>& on_row,
                            const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("needs sweep: " + why);
  const MotionRanges full = MotionRangesFor(options.phantom, ProbeModel(ScanOptions(options, 1)));
  const LiveCalibrationOptions live = LiveOptions(options);

  NeedsSweepReport report;
  report.options = options;
  report.needs = CoverageNeedsFor(options.phantom);  // the motions not swept keep theirs
  for (const ProbeMotion motion : options.motions) {
    std::optional<double> need;
    for (const double fraction : options.fractions) {
      NeedsSweepRow row;
      row.motion = motion;
      row.fraction = fraction;
      row.range = fraction * FullRange(motion, full);
      double frames = 0;
      for (int seed = 1; seed <= options.seeds && !Cancelled(control); ++seed) {
        const SimulatedScan scan = Simulate(
            Narrowed(options, full, static_cast<uint64_t>(seed), motion, row.range), control);
        ++row.seeds;
        const std::optional<LiveCalibrationStatus> good = FirstGoodEnough(scan.sequence, live);
        if (!good) continue;
        ++row.good;
        frames += static_cast<double>(good->history.back().frames);
        const double held = Held(*good, motion);
        row.least_held = row.least_held ? std::min(*row.least_held, held) : held;
      }
      if (row.good > 0) row.mean_frames = frames / row.good;
      if (Cancelled(control)) return report;
      report.rows.push_back(row);
      if (on_row) on_row(row);
      if (!row.passed(options.quorum)) break;
      // The least any good enough scan of a passing range held (the depth the line's ends
      // span is not monotonic in the depth range asked: rocking spreads them too).
      need = std::min(need.value_or(*row.least_held), std::floor(*row.least_held / 5) * 5);
    }
    SetNeed(&report.needs, motion, need.value_or(0));
  }
  return report;
}

std::string NeedsSweepReport::BriefReport() const {
  return "needs: tilt " + Format("%.0f", needs.tilt_deg) + ", rock " +
         Format("%.0f", needs.rock_deg) + ", twist " + Format("%.0f", needs.twist_deg) +
         " degrees, depth " + Format("%.0f", 100 * needs.depth_fraction) + " %, lateral " +
         Format("%.0f", 100 * needs.lateral_fraction) + " %";
}

std::string NeedsSweepReport::FullReport() const {
  std::string text =
      "| motion | range asked | of the protocol's | good enough (of " +
      std::to_string(options.seeds) + ") | mean frames | least held when good enough |\n"
      "|---|---|---|---|---|---|\n";
  for (const NeedsSweepRow& row : rows) {
    const char* unit = row.motion == ProbeMotion::kDepth ? " %" : " deg";
    text += std::string("| ") + ProbeMotionName(row.motion) + " | " + Format("%.0f", row.range) +
            unit + " | " + Format("%.0f %%", 100 * row.fraction) + " | " +
            std::to_string(row.good) + " | " +
            (row.good > 0 ? Format("%.0f", row.mean_frames) : std::string("-")) + " | " +
            (row.least_held ? Format("%.0f", *row.least_held) + unit : std::string("-")) + " |\n";
  }
  return text + BriefReport() + "\n";
}

}  // namespace uscal
