#pragma once
// Plane phantom: single wall or Cambridge phantom (seed 000, eq. 8; seed 001, App. A). Every
// point of the detected line lies on a fixed plane n . p + d = 0 in the reference frame.
// The closed form is seed 001's A.1: with the 31 redundant unknowns
//   x = (n_p sx r1 (p = 1..3), n_p sy r2, n_p t, n, d),
// each point gives one homogeneous linear equation
//   [u R_i(1,:) u R_i(2,:) u R_i(3,:) v R_i(1,:) ... R_i(3,:) t_i^T 1] x = 0,
// solved as the right singular vector of the smallest singular value, scaled so |n| = 1;
// then sx r1 = sum_p n_p x(block p) (the least-squares recovery, given |n| = 1), likewise
// sy r2 and t, and the nearest rotation. A frame gives two equations (its line's ends), so
// 15 frames determine the 30 ratios.
#include <Eigen/Core>
#include <vector>

#include "core/calibration/observations.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct PlaneModel {
  ProbeFromImage probe_from_image;
  Eigen::Vector3d normal_in_reference = Eigen::Vector3d::UnitZ();  // unit
  double distance = 0;  // n . p + distance = 0 for points p of the plane (reference frame)
};

class PlaneEstimator {
 public:
  using Datum = PlaneObservation;
  using Model = PlaneModel;
  static constexpr int kMinNumSamples = 15;

  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // The largest distance (mm) of a frame's points from the plane.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

}  // namespace uscal
