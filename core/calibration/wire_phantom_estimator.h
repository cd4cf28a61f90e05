#pragma once
// Wire phantoms of known geometry (Prager 1998, eq. 7, generalised to any PhantomDefinition):
// a point labelled with a wire's name lies on that wire, which gives two equations per
// point (the components of its offset from the wire along the wire's two normals).
//
// WirePhantomEstimator: the phantom's pose is known for every point (it carries a sensor or
//   was registered: PhantomToTracker), so with the redundant unknowns x = (sx r1, sy r2, t)
//   each point gives two linear equations N_w [u R_i  v R_i  R_i] x = N_w (a_w - t_i), R_i,
//   t_i being phantom_from_probe; >= 5 points, then the nearest rotation (8 parameters).
// WireLineEstimator: points on ONE straight wire fixed in the reference frame, phantom pose
//   unknown. The wire is the line {y : y x d = m} (Pluecker coordinates); with y = R_i A
//   (u, v, 1) + t_i the products of d with A's columns are lifted to 27 unknowns, so that
//   each point gives three homogeneous linear equations in (vec(a_k d^T), d, m): 33 unknowns,
//   11 points. The smallest right singular vector, scaled to |d| = 1, gives a_k = (a_k d^T) d.
// EstimateWirePhantom: the 14-parameter start (Prager's three-wire: calibration and the full
//   phantom pose) from the WireLineEstimator on the wire with most points, the other wires'
//   lines fitted in the reference frame with that calibration, and the phantom's pose
//   registered to those lines.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"
#include "core/geometry/probe_from_image.h"
#include "core/robust/ransac.h"

namespace uscal {

// Two unit normals of a wire (rows), perpendicular to it and to each other.
Eigen::Matrix<double, 2, 3> WireNormals(const Wire& wire);

class WirePhantomEstimator {
 public:
  using Datum = TrackedPoint;  // label names a wire; tracker_from_phantom must be set
  using Model = ProbeFromImage;
  static constexpr int kMinNumSamples = 5;

  explicit WirePhantomEstimator(PhantomDefinition phantom) : phantom_(std::move(phantom)) {}
  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // Distance (mm) of each mapped point from its wire.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;

 private:
  PhantomDefinition phantom_;
};

struct Line3d {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
};

struct WireLineModel {
  ProbeFromImage probe_from_image;
  Line3d line_in_reference;
};

class WireLineEstimator {
 public:
  using Datum = TrackedPoint;  // all on one wire, stationary in the reference frame
  using Model = WireLineModel;
  static constexpr int kMinNumSamples = 11;

  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  // Distance (mm) of each mapped point from the line.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

// A straight line through 3-D points: exact through two, principal axis of more.
class LineEstimator3d {
 public:
  using Datum = Eigen::Vector3d;
  using Model = Line3d;
  static constexpr int kMinNumSamples = 2;
  std::vector<Model> Estimate(const std::vector<Datum>& sample) const;
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const;
};

struct WirePhantomStart {
  ProbeFromImage probe_from_image;
  Eigen::Matrix4d phantom_from_reference = Eigen::Matrix4d::Identity();
  std::vector<char> inlier_mask;  // all ones without RANSAC
};

// The closed-form start for a stationary wire phantom (pose unknown). With `ransac`, each
// stage is robust (RANSAC over the first wire's points, then over each other wire's mapped
// points) and the inliers are the points within ransac->max_error of their wire. Throws
// UnidentifiableError when no wire has 11 points or fewer than two non-parallel wires were
// seen (the phantom's pose would be undetermined).
WirePhantomStart EstimateWirePhantom(const std::vector<TrackedPoint>& points,
                                     const PhantomDefinition& phantom,
                                     const RansacOptions* ransac);

// Distance (mm) of each point, mapped by the calibration and the phantom's pose, from its wire.
std::vector<double> WireDistances(const std::vector<TrackedPoint>& points,
                                  const PhantomDefinition& phantom,
                                  const ProbeFromImage& probe_from_image,
                                  const Eigen::Matrix4d& phantom_from_reference);

}  // namespace uscal
