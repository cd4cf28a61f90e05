#pragma once
// Annotations as tracked points (docs/formats.md 2.1): each clicked point with its frame's poses,
// which is what the calibration engine takes and what the points CSV holds, so the GUI's
// calibration and `uscal calibrate --points` on its exported CSV are the same computation.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/data/tracked_frame.h"
#include "core/data/tracked_point.h"
#include "core/session/frame_annotation.h"

namespace uscal {

struct AnnotatedTrackedPoints {
  TrackedPoints points;  // by frame, then in the frame's order
  // Annotated frames left out because their ProbeToTracker is missing or INVALID.
  std::vector<int> frames_without_pose;
};

// ProbeToTracker of each frame; PhantomToTracker where the frame has it (a phantom with a
// sensor); with `tip_in_stylus` (the pointer method, from a pivot calibration) TipInTracker =
// tracker_from_stylus * tip_in_stylus, for frames whose StylusToTracker is OK (a frame
// without it is left out like one without a probe pose). With `reference_from_phantom` (a
// PLUS device set's Phantom->Reference), a frame without PhantomToTracker takes
// ReferenceToTracker x Phantom->Reference when it has the reference's pose.
AnnotatedTrackedPoints TrackedPointsFromAnnotations(
    const TrackedSequence& sequence, const FrameAnnotations& annotations,
    const std::optional<Eigen::Vector3d>& tip_in_stylus,
    const std::optional<Eigen::Matrix4d>& reference_from_phantom = std::nullopt);

// Reads points back as annotations of `sequence`: every row needs a frame the sequence has,
// with the ProbeToTracker that frame has (within 1e-6 mm: a CSV of other data is refused),
// and at most one row per frame and label. Throws InputError naming `path` and the row.
FrameAnnotations AnnotationsFromTrackedPoints(const TrackedPoints& points,
                                              const TrackedSequence& sequence,
                                              const std::string& path);

}  // namespace uscal
