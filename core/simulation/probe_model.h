#pragma once
// The simulated probe: image size and pixel scale, the scan region (a rectangle for a linear
// array, an annular sector for a curvilinear one), the direction the pulse travels at each
// image point, and the true calibration probe_from_image.
//
// "Plane" coordinates are the image's own millimetres: (sx * u, sy * v, e), e along the
// elevational direction (out of the B-scan). The probe face's centre is at (xc, 0, 0).
#include <Eigen/Core>

#include "core/geometry/probe_from_image.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

class ProbeModel {
 public:
  explicit ProbeModel(const SimulationOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double sx() const { return scale_; }
  double sy() const { return scale_; }
  ProbeGeometry geometry() const { return geometry_; }

  // Pixel <-> plane millimetres (e = 0 on the image).
  Eigen::Vector2d PlaneFromPixel(const Eigen::Vector2d& uv) const { return uv * scale_; }
  Eigen::Vector2d PixelFromPlane(const Eigen::Vector2d& xy) const { return xy / scale_; }
  // Centre of the probe face, in plane millimetres.
  Eigen::Vector2d FaceCentre() const { return {face_centre_x_, 0}; }

  // Whether a pixel holds echo data (inside the rectangle or the sector).
  bool InScanRegion(double u, double v) const;
  // Unit direction (in plane millimetres) in which the pulse travels at a plane point: +y
  // for a linear array, radially from the virtual apex for a curvilinear one.
  Eigen::Vector2d BeamDirection(const Eigen::Vector2d& xy) const;
  // Distance travelled by the pulse from the face to a plane point, in mm.
  double DepthOf(const Eigen::Vector2d& xy) const;
  // A point of the scan region from "beam coordinates": lateral in [-1, 1] across the
  // region (scaled by `margin` < 1 to stay inside), depth_fraction in [0, 1] of the depth.
  Eigen::Vector2d PlanePointAt(double lateral, double depth_fraction, double margin) const;

  // The true calibration: the sensor 90 mm up the handle from the face, 10 mm to the
  // side and 15 mm off the plane, at a skew angle (fixed angles 20, -35, 110 degrees for
  // the rotation of the face frame) so beta stays far from +-90 degrees (Prager 1998,
  // "Numerical issues").
  const ProbeFromImage& probe_from_image() const { return probe_from_image_; }
  // Rigid probe_from_plane: point_in_probe = R * plane_point + t (no scales).
  Eigen::Matrix4d ProbeFromPlane() const;

  // Curvilinear geometry (0 for a linear probe).
  double radius_mm() const { return radius_mm_; }
  double half_angle() const { return half_angle_; }  // radians
  Eigen::Vector2d apex() const { return {face_centre_x_, -radius_mm_}; }
  double depth_mm() const { return depth_mm_; }

 private:
  int width_, height_;
  double scale_;  // mm/pixel, sx = sy
  double depth_mm_;
  ProbeGeometry geometry_;
  double face_centre_x_;
  double radius_mm_ = 0;
  double half_angle_ = 0;
  ProbeFromImage probe_from_image_;
};

}  // namespace uscal
