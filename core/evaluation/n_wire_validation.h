#pragma once
// PLUS fCal's validation of an N-wire calibration on a recording it did not see (the
// "3-D reprojection error" and the "2-D reprojection error" of vtkPlusProbeCalibrationAlgo):
//  - 3-D: for every frame and pattern, the distance between the middle dot mapped by the
//    calibration and the middle wire's point given by the N geometry (n_wire_geometry.h),
//    both in the Probe frame; mean and population std over the best 95 % (round(0.95 n)
//    smallest), as PLUS reports them;
//  - 2-D, per wire: the segmented dot minus where the wire crosses the image plane, in
//    pixels, mean and std of each component over the frames.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/n_wire_geometry.h"
#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"
#include "core/evaluation/validation.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct NWireWireError {
  std::string wire;
  int count = 0;
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d std_px = Eigen::Vector2d::Zero();  // n - 1
};

struct NWireValidationReport {
  ValidationReport middle_wire;       // PLUS's 3-D measure: best_mean_mm, best_std_mm
  std::vector<NWireWireError> wires;  // in the phantom's order, wires with dots only
  int frames = 0;                     // frames with at least one complete pattern

  double mean_mm() const { return middle_wire.best_mean_mm; }
  double std_mm() const { return middle_wire.best_std_mm; }
  std::string BriefReport() const;  // one line: PLUS's measure
  std::string FullReport() const;   // and the table per wire
};

// `dots`: labelled rows with PhantomToTracker (Phantom = Tracker on rows without);
// `probe_from_image` any affine 4x4 (pixels -> mm: ProbeFromImage::Matrix4(), or PLUS's
// matrix as it is). Throws InputError when no frame has a complete pattern.
NWireValidationReport ValidateNWire(const TrackedPoints& dots, const PhantomDefinition& phantom,
                                    const Eigen::Matrix4d& probe_from_image);

}  // namespace uscal
