#pragma once
// Calibrated pointer (Yaniv 2011, B.1): the tip's position in the tracker is known for every
// image, so each point gives three linear equations in the redundant unknowns
// x = (sx r1, sy r2, t) (B.1.1):  [u R_i  v R_i  R_i] x = tip_i - t_i  (>= 3 points),
// then the nearest rotation. 8 parameters; no phantom pose.
#include <vector>

#include "core/data/tracked_point.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

class PointerEstimator {
 public:
  using Datum = TrackedPoint;  // tip_in_tracker must be set
  using Model = ProbeFromImage;
  static constexpr int kMinNumSamples = 3;

  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // Distance (mm) between each mapped point and its tip.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

}  // namespace uscal
