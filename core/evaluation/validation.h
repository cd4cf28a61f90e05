#pragma once
// Validation on an independent set (Detmer 1994: one set calibrates, a second set is used only
// to measure; PLUS's "3D reprojection error"): given a calibration and validation points of
// a phantom whose geometry is known, the 3-D error of each point, its mean and standard
// deviation over all points and over the best 95% (PLUS's ErrorConfidenceLevel), and the
// in-plane error in pixels (observed pixel minus where the known geometry crosses the image).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"
#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

// Known geometry, in the Phantom frame. A row's tracker_from_phantom places it in the
// Tracker frame; rows without one have Phantom = Tracker.
struct ValidationTarget {
  enum class Kind { kPoint, kWire, kPlane };
  Kind kind = Kind::kPoint;
  // kPoint: the target (a bead, a cross, a pin). Rows that carry TipInTracker (a tracked
  // pointer touching the spot) use that instead.
  std::optional<Eigen::Vector3d> point_in_phantom;
  // kWire: each row's label names its wire.
  PhantomDefinition wires;
  // kPlane: the points x with normal . x = offset (normal normalised on use).
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
  double plane_offset = 0;
};

struct ValidationOptions {
  // Fraction of the points, smallest 3-D errors first, for the "best" figures. PLUS uses
  // 0.95 and keeps round(n * fraction) points; so do we.
  double best_fraction = 0.95;

  bool IsValid(std::string* why) const;
};

struct ValidationReport {
  struct PointError {
    int frame = -1;
    std::string label;
    double u = 0, v = 0;
    Eigen::Vector3d reconstructed = Eigen::Vector3d::Zero();  // Phantom frame
    double error_3d_mm = 0;
    // Observed pixel minus the known geometry's image (pixels); for a plane, the distance
    // from the observed pixel to the line where the plane cuts the image. Absent when the
    // geometry does not cross the image plane (a wire parallel to it).
    std::optional<Eigen::Vector2d> in_plane_error_px;
  };
  ValidationTarget::Kind kind = ValidationTarget::Kind::kPoint;
  std::vector<PointError> points;
  SampleSummary error_3d;        // all points, std (n-1)
  int best_count = 0;            // round(n * best_fraction)
  double best_fraction = 0.95;
  double best_mean_mm = 0;       // over the best_count smallest errors
  double best_std_mm = 0;        // population std over them, as PLUS computes it
  SampleSummary in_plane_px;     // lengths of the in-plane errors
  std::vector<std::string> warnings;

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Throws InputError when a wire label is unknown, a point target has no position, or there
// are no points.
ValidationReport ValidateCalibration(const TrackedPoints& points,
                                     const ProbeFromImage& calibration,
                                     const ValidationTarget& target,
                                     const ValidationOptions& options);

// The same for any affine probe_from_image (4x4, pixels -> mm), e.g. a PLUS matrix.
ValidationReport ValidateCalibration(const TrackedPoints& points,
                                     const Eigen::Matrix4d& probe_from_image,
                                     const ValidationTarget& target,
                                     const ValidationOptions& options);

const char* ValidationKindName(ValidationTarget::Kind kind);

}  // namespace uscal
