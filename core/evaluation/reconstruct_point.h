#pragma once
// Mapping an image point to 3-D with a calibration: Prager 1998 eq. 1 with C_T_T left out (the
// measures of eq. 9-10 and Tables 5-6 are taken relative to the transmitter).
#include <Eigen/Core>

#include "core/data/tracked_point.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

// point_in_tracker = tracker_from_probe * probe_from_image * (u, v).
Eigen::Vector3d ReconstructInTracker(const TrackedPoint& point, const ProbeFromImage& calibration);

// The point in the frame that holds the target still: the Phantom frame when the row carries
// tracker_from_phantom (a moving phantom with its own sensor), else the Tracker frame.
Eigen::Vector3d ReconstructInReference(const TrackedPoint& point,
                                       const ProbeFromImage& calibration);

// reference_from_image as an affine 3x4 (pixels -> mm, scales included): the inverse
// direction of what validation needs to project known geometry into the image.
Matrix34 ReferenceFromImage(const TrackedPoint& point, const ProbeFromImage& calibration);
// The same for any affine probe_from_image (4x4, pixels -> mm), e.g. PLUS's, whose image axes
// need not be exactly perpendicular.
Matrix34 ReferenceFromImage(const TrackedPoint& point, const Eigen::Matrix4d& probe_from_image);

}  // namespace uscal
