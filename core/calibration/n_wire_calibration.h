#pragma once
// Calibration from the labelled dots of an N-wire ("Multi-N") phantom, with either of two
// costs (docs/calibration.md, "N-wire phantoms"):
//  - point-to-wire: every dot lies on its wire, two equations per dot (Prager 1998, eq. 7,
//    generalised to any wire); all nine dots of a frame of three patterns count;
//  - middle-wire point (PLUS fCal's cost, Chen et al. 2009): the middle dot maps to the
//    middle wire's point the N geometry gives (n_wire_geometry.h), three equations per
//    pattern; the side dots only enter through the ratio.
// The phantom's pose comes from PhantomToTracker on every dot (a registered phantom:
// ReferenceToTracker x Phantom->Reference); with estimate_pose the dots are taken in that
// registered frame and a correction of the registration is estimated with the calibration
// (Prager's 14 unknowns).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_options.h"
#include "core/calibration/calibration_report.h"
#include "core/calibration/n_wire_geometry.h"
#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"
#include "core/util/job_control.h"

namespace uscal {

enum class NWireCost { kPointToWire, kMiddleWirePoint };
const char* NWireCostName(NWireCost cost);  // "point-to-wire", "middle-wire"
std::optional<NWireCost> ParseNWireCost(const std::string& text);

struct NWireCalibrationOptions {
  NWireCost cost = NWireCost::kPointToWire;
  bool estimate_pose = false;  // point-to-wire only
  // Drop a whole frame when one of its dots is an outlier (a frame whose segmentation went
  // wrong usually has several wrong dots) after a first fit: more than
  // frame_rejection_sigmas times the RMS residual of the first fit.
  bool reject_frames = false;
  double frame_rejection_sigmas = 3.0;
  CalibrationOptions calibration;  // solver, RANSAC, image size, source

  bool IsValid(std::string* why) const;
  std::string Name() const;  // "point-to-wire", "point-to-wire+ransac", ...
};

struct NWireCalibrationResult {
  CalibrationReport report;
  // With estimate_pose: the registered phantom's correction (true Phantom from the
  // registered one), identity otherwise.
  Eigen::Matrix4d phantom_from_registered_phantom = Eigen::Matrix4d::Identity();
  std::vector<int> rejected_frames;
};

// `dots`: labelled rows naming wires of `phantom`, every row with PhantomToTracker. Throws
// InputError for bad input and UnidentifiableError when the dots cannot determine the
// calibration.
NWireCalibrationResult CalibrateNWirePhantom(const TrackedPoints& dots,
                                             const PhantomDefinition& phantom,
                                             const NWireCalibrationOptions& options,
                                             const JobControl* control = nullptr);

}  // namespace uscal
