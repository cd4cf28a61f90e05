#pragma once
// Plane phantom: single wall or Cambridge phantom (Prager 1998, eq. 8; Yaniv 2011, App. A). Every
// point of the detected line lies on a fixed plane n . p + d = 0 in the reference frame.
//
// Yaniv 2011's A.1 lifts the products of n with the calibration to 31 redundant unknowns
//   x = (n_p sx r1 (p = 1..3), n_p sy r2, n_p t, n, d),
// each point giving one homogeneous linear equation
//   [u R_i(1,:) u R_i(2,:) u R_i(3,:) v R_i(1,:) ... R_i(3,:) t_i^T 1] x = 0,
// solved as the right singular vector of the smallest singular value. On a narrow motion (the
// single wall: 19 degrees of tilt, Prager 1998 Table 2) that vector has near-null rivals and its
// answer can be hundreds of millimetres off. So the estimate uses the same 31 x 31 normal
// equations differently: for a fixed unit normal n, eq. 8 is linear in the affine
// calibration (sx r1, sy r2, t) and d, whose least-squares solve gives the smallest sum of
// squared distances from the plane for that normal. That sum is minimised over the normal
// alone (two angles: a hemisphere grid and the lift's normal, then a pattern search from the
// best of a few distinct valleys), which relaxes only the right angle between r1 and r2 (12
// unknowns for 11); Yaniv 2011's projection to the nearest rotation ends it. Seven frames (two
// points each) determine the 12 unknowns (six fit exactly, with several solutions); with 30
// or more points the lift's normal is one of the candidates, exact on noise-free data. A
// motion without rotation determines no normal: the lift's answer is returned, for the rank
// check at the solution to name the missing motion.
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
  static constexpr int kMinNumSamples = 7;

  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // The largest distance (mm) of a frame's points from the plane.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

}  // namespace uscal
