#pragma once
// Reconstruction precision, Prager 1998 eq. 10 and Table 5: a point target seen from many
// views, each view mapped to 3-D with one calibration and its own tracker pose; the spread
// of that cloud is |Delta T x| = |tracker_from_image_1 x_1 - tracker_from_image_2 x_2| over
// all pairs of views (49 views give 1176 values). The cloud is also described as Detmer 1994
// does (point_cloud_statistics.h).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/data/tracked_point.h"
#include "core/evaluation/point_cloud_statistics.h"
#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

// The pair distances are streamed, never stored (a 5,000-view recording has 12.5 million
// pairs): count, mean, std, min, max and RMS are exact, the median as streaming_summary.h
// says (exact unless the middle values share one of 65,536 bins with other values).
struct ReconstructionPrecisionReport {
  // One per target label in the points (a single point target has the empty label).
  struct Target {
    std::string label;
    std::vector<Eigen::Vector3d> reconstructed;  // Tracker frame, or Phantom when tracked
    SampleSummary summary;                       // over all pairs of views
    PointCloudReport cloud;
  };
  std::vector<Target> targets;
  SampleSummary summary;  // Table 5 (count, mean, max) over all targets' pairs
  Histogram histogram;    // of all targets' pairs, 24 bins from 0 to the largest

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Views are grouped by label; pairs are taken within a label only. Throws InputError when no
// label has at least two views.
ReconstructionPrecisionReport EvaluateReconstructionPrecision(const TrackedPoints& views,
                                                              const ProbeFromImage& calibration);
// The same from views handed over one at a time by `for_each_view` (a points CSV streamed
// by ForEachPointInCsv): only the reconstructed points are held.
using ViewStream = std::function<void(const std::function<void(const TrackedPoint&)>& visit)>;
ReconstructionPrecisionReport EvaluateReconstructionPrecision(const ViewStream& for_each_view,
                                                              const ProbeFromImage& calibration);

// |a - b| over all pairs of `points` (a small cloud, held: the simulated reproduction pools
// these over its trials).
std::vector<double> PairDistances(const std::vector<Eigen::Vector3d>& points);

}  // namespace uscal
