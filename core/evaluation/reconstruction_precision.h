#pragma once
// Reconstruction precision, Prager 1998 eq. 10 and Table 5: a point target seen from many
// views, each view mapped to 3-D with one calibration and its own tracker pose; the spread
// of that cloud is |Delta T x| = |tracker_from_image_1 x_1 - tracker_from_image_2 x_2| over
// all pairs of views (49 views give 1176 values). The cloud is also described as Detmer 1994
// does (point_cloud_statistics.h).
#include <Eigen/Core>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/data/tracked_point.h"
#include "core/evaluation/point_cloud_statistics.h"
#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct ReconstructionPrecisionReport {
  // One per target label in the points (a single point target has the empty label).
  struct Target {
    std::string label;
    std::vector<Eigen::Vector3d> reconstructed;  // Tracker frame, or Phantom when tracked
    std::vector<double> distances_mm;            // all pairs of views
    SampleSummary summary;
    PointCloudReport cloud;
  };
  std::vector<Target> targets;
  std::vector<double> distances_mm;  // all targets' pairs pooled
  SampleSummary summary;             // Table 5: count, mean, max

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Views are grouped by label; pairs are taken within a label only. Throws InputError when no
// label has at least two views.
ReconstructionPrecisionReport EvaluateReconstructionPrecision(const TrackedPoints& views,
                                                              const ProbeFromImage& calibration);

// Rows grouped by label, in order of first appearance.
std::vector<std::pair<std::string, TrackedPoints>> GroupByLabel(const TrackedPoints& points);

}  // namespace uscal
