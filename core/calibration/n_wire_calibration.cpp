#include "core/calibration/n_wire_calibration.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/calibration/calibrate.h"
#include "core/simulation/rigid_transform.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// The dots in the registered phantom's frame, as if that frame were the tracker's: the
// wire-phantom equations then estimate the phantom's pose in it.
TrackedPoints InRegisteredPhantomFrame(const TrackedPoints& dots) {
  TrackedPoints rows = dots;
  for (TrackedPoint& row : rows) {
    row.tracker_from_probe = RigidInverse(*row.tracker_from_phantom) * row.tracker_from_probe;
    row.tracker_from_phantom.reset();
  }
  return rows;
}

NWireCalibrationResult Fit(const TrackedPoints& dots, const PhantomDefinition& phantom,
                           const NWireCalibrationOptions& options, const JobControl* control) {
  NWireCalibrationResult result;
  if (options.cost == NWireCost::kMiddleWirePoint) {
    const TrackedPoints middle = MiddleWirePoints(dots, phantom);
    result.report = CalibratePointer(middle, options.calibration, control);
    result.report.method = "N-wire, middle-wire point";
    return result;
  }
  if (options.estimate_pose) {
    result.report =
        CalibrateWirePhantom(InRegisteredPhantomFrame(dots), phantom, options.calibration, control);
    result.phantom_from_registered_phantom = result.report.phantom_from_reference;
  } else {
    result.report = CalibrateWirePhantom(dots, phantom, options.calibration, control);
  }
  result.report.method = "N-wire, point-to-wire";
  return result;
}

}  // namespace

const char* NWireCostName(NWireCost cost) {
  return cost == NWireCost::kPointToWire ? "point-to-wire" : "middle-wire";
}

std::optional<NWireCost> ParseNWireCost(const std::string& text) {
  for (NWireCost cost : {NWireCost::kPointToWire, NWireCost::kMiddleWirePoint}) {
    if (text == NWireCostName(cost)) return cost;
  }
  return std::nullopt;
}

bool NWireCalibrationOptions::IsValid(std::string* why) const {
  if (estimate_pose && cost != NWireCost::kPointToWire) {
    return *why = "estimating the phantom's pose needs the point-to-wire cost", false;
  }
  if (!(frame_rejection_sigmas > 1)) return *why = "frame_rejection_sigmas must be > 1", false;
  return calibration.IsValid(why);
}

std::string NWireCalibrationOptions::Name() const {
  std::string name = NWireCostName(cost);
  if (estimate_pose) name += "+pose";
  if (calibration.use_ransac) name += "+ransac";
  if (reject_frames) name += "+frame-rejection";
  return name;
}

NWireCalibrationResult CalibrateNWirePhantom(const TrackedPoints& dots,
                                             const PhantomDefinition& phantom,
                                             const NWireCalibrationOptions& options,
                                             const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("N-wire calibration options: " + why);
  for (size_t i = 0; i < dots.size(); ++i) {
    if (!dots[i].tracker_from_phantom) {
      ThrowInputError(options.calibration.source, 0,
                      "row " + std::to_string(i + 1) +
                          ": an N-wire calibration needs PhantomToTracker on every row");
    }
  }
  NWireCalibrationResult result = Fit(dots, phantom, options, control);
  if (!options.reject_frames || result.report.cancelled) return result;

  double squares = 0;
  for (const ObservationResidual& r : result.report.residuals)
    squares += r.residual_mm * r.residual_mm;
  const double rms = std::sqrt(squares / std::max<size_t>(1, result.report.residuals.size()));
  std::set<int> rejected;
  for (const ObservationResidual& r : result.report.residuals) {
    if (r.residual_mm > options.frame_rejection_sigmas * rms) rejected.insert(r.frame);
  }
  if (rejected.empty()) return result;
  TrackedPoints kept;
  for (const TrackedPoint& dot : dots) {
    if (!rejected.count(dot.frame)) kept.push_back(dot);
  }
  result = Fit(kept, phantom, options, control);
  result.rejected_frames.assign(rejected.begin(), rejected.end());
  result.report.frames_rejected += static_cast<int>(rejected.size());
  return result;
}

}  // namespace uscal
