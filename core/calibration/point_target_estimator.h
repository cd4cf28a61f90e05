#pragma once
// Point target (cross-wire, bead, pinhead): every point maps to the same fixed target
// (Prager 1998, eq. 3; Yaniv 2011, B.3). The closed form is Yaniv 2011's B.3.1: with the redundant
// unknowns x = (sx r1, sy r2, t, target), each point gives three linear equations
//   [u R_i  v R_i  R_i  -I] x = -t_i
// solved by least squares (>= 4 points), then the rotation is projected to the nearest one.
// R_i, t_i is reference_from_probe: tracker_from_probe, or phantom_from_probe when the
// phantom carries its own sensor (Yaniv 2011, B.3: T2 = P-DRF_from_T * T_from_US-DRF).
#include <Eigen/Core>
#include <vector>

#include "core/data/tracked_point.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct PointTargetModel {
  ProbeFromImage probe_from_image;
  Eigen::Vector3d target_in_reference = Eigen::Vector3d::Zero();
};

class PointTargetEstimator {
 public:
  using Datum = TrackedPoint;
  using Model = PointTargetModel;
  static constexpr int kMinNumSamples = 4;

  // Empty when the sample does not determine the 12 unknowns.
  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // Distance (mm) between each point, mapped into the reference frame, and the target.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

}  // namespace uscal
