#include "devices/temporal_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/geometry/frames.h"
#include "core/segmentation/line_detector.h"
#include "core/util/errors.h"

namespace uscal {

bool TemporalCalibrationOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!(max_lag_s > 0)) return fail("max_lag_s must be > 0");
  if (!(lag_step_s > 0) || lag_step_s * 4 > max_lag_s) {
    return fail("lag_step_s must be > 0 and at most a quarter of max_lag_s");
  }
  TransformName name;
  if (!ParsePlusTransformName(probe_transform, &name)) {
    return fail("'" + probe_transform + "' is not a transform name like ProbeToTracker");
  }
  if (min_frames < 20) return fail("min_frames must be >= 20 (the fit has 13 coefficients)");
  if (!(min_line_motion_px >= 0)) return fail("min_line_motion_px must be >= 0");
  if (!(min_fit >= 0 && min_fit < 1)) return fail("min_fit must be in [0, 1)");
  if (!(min_lag_contrast >= 1)) return fail("min_lag_contrast must be >= 1");
  return true;
}

namespace {

struct Sample {
  double t;
  double height;           // video: the line's v at the centre column
  Eigen::Matrix4d pose;    // tracker: tracker_from_probe
};

// Regressors of the line's height: the pose's position and rotation entries. Why they
// suffice: the image column's points are X0 + v e in the probe frame (unknown calibration),
// the plane is n . x = d in the tracker frame, so n . (R (X0 + v e) + p) = d gives
// v = (d - n . p - n . R X0) / (n . R e): affine in p and in the entries of R, up to the
// denominator, which changes only with the tilt of the beam to the plane (second order for
// the modest tilts of a calibration scan).
constexpr int kRegressors = 13;
using Regressors = Eigen::Matrix<double, kRegressors, 1>;

Regressors RegressorsOf(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& centre) {
  Regressors x;
  x(0) = 1;
  const Eigen::Matrix<double, 3, 4> d = (pose - centre).topRows<3>();
  x.segment<3>(1) = d.col(3);
  for (int c = 0; c < 3; ++c) x.segment<3>(4 + 3 * c) = d.col(c);
  return x;
}

// R^2 of height ~ a + b . pose(t + lag) over the video samples whose shifted time falls
// inside the tracker's span (poses interpolated entrywise between samples); NaN when fewer
// than `min_frames` do.
double FitAtLag(const std::vector<Sample>& video, const std::vector<Sample>& tracker, double lag,
                int min_frames) {
  Eigen::Matrix<double, kRegressors, kRegressors> normal;
  normal.setZero();
  Regressors right = Regressors::Zero();
  double sum_h = 0, sum_hh = 0;
  int n = 0;
  const Eigen::Matrix4d centre = tracker[tracker.size() / 2].pose;  // conditioning only
  for (const Sample& v : video) {
    const double t = v.t + lag;
    const auto after = std::lower_bound(tracker.begin(), tracker.end(), t,
                                        [](const Sample& s, double time) { return s.t < time; });
    if (after == tracker.begin() || after == tracker.end()) continue;
    const Sample& before = *(after - 1);
    const double w = (t - before.t) / (after->t - before.t);
    const Regressors x = RegressorsOf((1 - w) * before.pose + w * after->pose, centre);
    normal += x * x.transpose();
    right += x * v.height;
    sum_h += v.height;
    sum_hh += v.height * v.height;
    ++n;
  }
  if (n < min_frames) return std::numeric_limits<double>::quiet_NaN();
  const Regressors b = normal.ldlt().solve(right);
  const double total = sum_hh - sum_h * sum_h / n;
  const double residual = std::max(0.0, sum_hh - b.dot(right));
  return total > 0 ? 1 - residual / total : 0;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

// Throws UnidentifiableError when the fits a little either side of the best lag are nearly as
// good (TemporalCalibrationOptions::min_lag_contrast).
void CheckTheLagStandsOut(const TemporalCalibrationReport& report, int best,
                          const TemporalCalibrationOptions& options) {
  const auto& fits = report.fit_by_lag;
  const double best_lag = fits[best].first;
  const double offset = std::max(2 * report.frame_period_s, 0.1);
  double nearest_rival = std::numeric_limits<double>::infinity();  // 1 - R^2, the lower side
  for (double lag : {best_lag - offset, best_lag + offset}) {
    const auto at = std::lower_bound(fits.begin(), fits.end(), lag,
                                     [](const auto& fit, double l) { return fit.first < l; });
    if (at == fits.end() || std::abs(at->first - lag) > options.lag_step_s) continue;
    nearest_rival = std::min(nearest_rival, 1 - at->second);
  }
  if (!std::isfinite(nearest_rival)) return;  // neither side searched: nothing to compare
  const double contrast = nearest_rival / std::max(1 - fits[best].second, 1e-12);
  if (contrast < options.min_lag_contrast) {
    throw UnidentifiableError(
        "temporal calibration: the fit barely depends on the lag (R^2 " +
        Fixed(fits[best].second, 4) + " at " + Fixed(best_lag, 3) + " s, unexplained variance " +
        Fixed(contrast, 2) + " times as large " + Fixed(offset, 2) + " s either side, " +
        Fixed(options.min_lag_contrast, 1) +
        " needed): the motion does not determine the latency; record the plane while moving "
        "the probe mostly up and down, with little tilt, twist or sideways motion");
  }
}

}  // namespace

std::string TemporalCalibrationReport::BriefReport() const {
  return "tracker lag " + Fixed(tracker_lag_s, 3) + " s (set video_time_offset_s = " +
         Fixed(tracker_lag_s, 3) + "), R^2 " + Fixed(fit, 3) + ", " + std::to_string(frames_used) +
         " of " + std::to_string(frames) + " frames";
}

std::string TemporalCalibrationReport::FullReport() const {
  std::string text = BriefReport() + "\n";
  text += "the tracker reading stamped t describes the probe at t - " + Fixed(tracker_lag_s, 4) +
          " s\n";
  text += "frame period " + Fixed(frame_period_s, 4) + " s; line height moves " +
          Fixed(line_motion_px, 1) + " px (std)\n";
  text += "frames without a line " + std::to_string(frames_without_line) + ", without a pose " +
          std::to_string(frames_without_pose) + "\n";
  for (const std::string& w : warnings) text += "warning: " + w + "\n";
  return text;
}

TemporalCalibrationReport CalibrateVideoLatency(const TrackedSequence& sequence,
                                                const TemporalCalibrationOptions& options,
                                                const JobControl* control) {
  size_t next = 0;
  return CalibrateVideoLatency(
      sequence.width, sequence.height, static_cast<int>(sequence.frames.size()),
      [&](TrackedFrame* frame) {
        if (next == sequence.frames.size()) return false;
        *frame = sequence.frames[next++];  // a copy of the metadata; the pixels are shared
        return true;
      },
      options, control);
}

TemporalCalibrationReport CalibrateVideoLatency(int width, int height, int frames, const NextFrame& next,
                                                const TemporalCalibrationOptions& options,
                                                const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("temporal calibration: " + why);
  if (width <= 0 || height <= 0) {
    throw InputError("temporal calibration: the sequence has no images (tracker-only recording)");
  }
  LineDetectorOptions detector_options = options.line_detector;
  if (detector_options.roi.boundary().empty()) {
    detector_options.roi = RegionOfInterest::Rectangle(0, 0, width, height);
  }
  if (!detector_options.IsValid(&why)) throw InputError("temporal calibration: line detector: " + why);
  if (!detector_options.roi.FitsInImage(width, height)) {
    throw InputError("temporal calibration: the ROI " + detector_options.roi.description() +
                     " does not fit the " + std::to_string(width) + " x " +
                     std::to_string(height) + " images");
  }
  const LineDetector detector(detector_options, width, height);
  const double centre_u =
      (detector_options.roi.min_corner().x() + detector_options.roi.max_corner().x()) / 2;
  TransformName probe;
  ParsePlusTransformName(options.probe_transform, &probe);

  TemporalCalibrationReport report;
  report.frames = frames;
  std::vector<Sample> video, tracker;
  TrackedFrame frame;
  for (int i = 0; next(&frame); ++i) {
    if (Cancelled(control)) return report;
    ReportProgress(control, "detecting lines", i, frames);
    if (const auto pose = frame.Pose(probe)) {
      tracker.push_back({frame.timestamp, 0, *pose});
    } else {
      ++report.frames_without_pose;
    }
    const LineDetection line = frame.image_ok ? detector.Detect(frame.image) : LineDetection{};
    if (line.accepted) {
      video.push_back({frame.timestamp, line.line.VAt(centre_u), Eigen::Matrix4d::Identity()});
    } else {
      ++report.frames_without_line;
    }
  }
  const auto by_time = [](const Sample& a, const Sample& b) { return a.t < b.t; };
  std::sort(video.begin(), video.end(), by_time);
  std::sort(tracker.begin(), tracker.end(), by_time);
  // Two samples at one time would make an interpolation divide by zero: keep the first.
  tracker.erase(std::unique(tracker.begin(), tracker.end(),
                            [](const Sample& a, const Sample& b) { return a.t == b.t; }),
                tracker.end());
  report.frames_used = static_cast<int>(video.size());
  if (static_cast<int>(video.size()) < options.min_frames ||
      static_cast<int>(tracker.size()) < options.min_frames) {
    throw UnidentifiableError(
        "temporal calibration: only " + std::to_string(video.size()) + " frames with a line and " +
        std::to_string(tracker.size()) + " with a probe pose (" + std::to_string(options.min_frames) +
        " needed): record a plane (water-tank floor) filling the ROI, and check the ROI");
  }
  std::vector<double> spacing, heights;
  double mean = 0;
  for (size_t i = 0; i < video.size(); ++i) {
    if (i > 0) spacing.push_back(video[i].t - video[i - 1].t);
    mean += video[i].height / video.size();
  }
  double variance = 0;
  for (const Sample& v : video) variance += (v.height - mean) * (v.height - mean) / video.size();
  report.frame_period_s = Median(spacing);
  report.line_motion_px = std::sqrt(variance);
  if (report.line_motion_px < options.min_line_motion_px) {
    throw UnidentifiableError(
        "temporal calibration: the line moves only " + Fixed(report.line_motion_px, 2) +
        " px: move the probe up and down (towards and away from the plane) by a centimetre or "
        "two, a few times, while recording");
  }

  const int steps = static_cast<int>(std::floor(options.max_lag_s / options.lag_step_s));
  int best = -1;
  for (int k = -steps; k <= steps; ++k) {
    if (Cancelled(control)) return report;
    const double lag = k * options.lag_step_s;
    const double fit = FitAtLag(video, tracker, lag, options.min_frames);
    if (std::isnan(fit)) continue;
    report.fit_by_lag.emplace_back(lag, fit);
    if (best < 0 || fit > report.fit_by_lag[best].second) {
      best = static_cast<int>(report.fit_by_lag.size()) - 1;
    }
  }
  if (best <= 0 || best + 1 >= static_cast<int>(report.fit_by_lag.size())) {
    throw UnidentifiableError(
        "temporal calibration: the best alignment lies at the edge of the lags searched (+-" +
        Fixed(options.max_lag_s, 3) + " s): search wider (--max-lag) or record longer");
  }
  // Parabola through the best grid point and its neighbours.
  const double y0 = report.fit_by_lag[best - 1].second, y1 = report.fit_by_lag[best].second,
               y2 = report.fit_by_lag[best + 1].second;
  const double curvature = y0 - 2 * y1 + y2;
  const double shift = curvature < 0 ? 0.5 * (y0 - y2) / curvature : 0;
  report.tracker_lag_s = report.fit_by_lag[best].first + shift * options.lag_step_s;
  report.fit = y1;
  if (report.fit < options.min_fit) {
    throw UnidentifiableError("temporal calibration: no lag explains the line's motion (best R^2 " +
                              Fixed(report.fit, 2) +
                              "): record the plane with mostly up-and-down motion, little tilt");
  }
  CheckTheLagStandsOut(report, best, options);
  if (report.frames_without_line > report.frames / 4) {
    report.warnings.push_back(std::to_string(report.frames_without_line) + " of " +
                              std::to_string(report.frames) + " frames had no line");
  }
  return report;
}

}  // namespace uscal
