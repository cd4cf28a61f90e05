#include "core/evaluation/point_views.h"

#include <Eigen/Geometry>

#include <cmath>

#include "core/geometry/fixed_angles.h"
#include "core/simulation/tracker_noise.h"

namespace uscal {

bool PointViewOptions::IsValid(std::string* why) const {
  if (views_per_point < 1) return *why = "views_per_point must be >= 1", false;
  if (!(max_inclination_deg >= 0 && max_inclination_deg < 90)) {
    return *why = "max_inclination_deg must be in [0, 90)", false;
  }
  if (!(max_twist_deg >= 0 && max_twist_deg <= 180)) {
    return *why = "max_twist_deg must be in [0, 180]", false;
  }
  if (width < 2 || height < 2) return *why = "the image must be at least 2 x 2 pixels", false;
  if (!(edge_margin >= 0 && edge_margin < 0.5)) return *why = "edge_margin must be in [0, 0.5)", false;
  if (!(noise_position_mm >= 0 && noise_rotation_deg >= 0)) {
    return *why = "tracker noise must be >= 0", false;
  }
  return localisation.IsValid(why);
}

std::vector<LabelledPoint> EightPinPhantom(const Eigen::Vector3d& centre) {
  std::vector<LabelledPoint> pins;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 4; ++column) {
      pins.push_back({"pin" + std::to_string(row * 4 + column + 1),
                      centre + Eigen::Vector3d(100.0 * column - 150, 100.0 * row - 50, 0)});
    }
  }
  return pins;
}

std::vector<LabelPair> EightPinDistances() {
  std::vector<LabelPair> pairs;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 3; ++column) {
      const int a = row * 4 + column + 1;
      pairs.push_back({"pin" + std::to_string(a), "pin" + std::to_string(a + 1)});
    }
  }
  for (int column = 0; column < 4; ++column) {
    pairs.push_back({"pin" + std::to_string(column + 1), "pin" + std::to_string(column + 5)});
  }
  return pairs;
}

TrackedPoints SimulatePointViews(const std::vector<LabelledPoint>& points,
                                 const ProbeFromImage& true_probe_from_image,
                                 const PointViewOptions& options, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> click(0, options.localisation.point_sigma_px);
  std::normal_distribution<double> elevation(0, options.localisation.elevation_sigma_mm);
  const double cos_max = std::cos(Radians(options.max_inclination_deg));
  // probe_from_plane is the rigid part of the calibration: PointInProbe(u, v) =
  // R (sx u, sy v, 0) + t.
  Eigen::Matrix4d plane_from_probe = Eigen::Matrix4d::Identity();
  plane_from_probe.topLeftCorner<3, 3>() = true_probe_from_image.rotation().transpose();
  plane_from_probe.topRightCorner<3, 1>() =
      -true_probe_from_image.rotation().transpose() * true_probe_from_image.translation();
  TrackedPoints views;
  for (const LabelledPoint& point : points) {
    for (int k = 0; k < options.views_per_point; ++k) {
      const double margin = options.edge_margin;
      const double u = (margin + (1 - 2 * margin) * unit(rng)) * (options.width - 1);
      const double v = (margin + (1 - 2 * margin) * unit(rng)) * (options.height - 1);
      // Beam direction uniform over the cone of insonation (uniform in cos), lateral axis
      // twisted about it.
      const double cos_inclination = 1 - unit(rng) * (1 - cos_max);
      const double inclination = std::acos(cos_inclination);
      const double azimuth = 2 * kPi * unit(rng);
      const double twist = Radians(options.max_twist_deg) * (2 * unit(rng) - 1);
      const Eigen::Vector3d tilt_axis(std::cos(azimuth), std::sin(azimuth), 0);
      const Eigen::Matrix3d tilt(Eigen::AngleAxisd(inclination, tilt_axis));
      const Eigen::Matrix3d spin(Eigen::AngleAxisd(twist, -Eigen::Vector3d::UnitZ()));
      // At rest: lateral along x, beam down (-z), elevation = lateral x beam = +y.
      Eigen::Matrix3d rest;
      rest.col(0) = Eigen::Vector3d::UnitX();
      rest.col(1) = -Eigen::Vector3d::UnitZ();
      rest.col(2) = rest.col(0).cross(rest.col(1));
      const Eigen::Matrix3d rotation = tilt * spin * rest;
      // The point sits at (sx u, sy v, e) of the plane: e off the beam's centre (the
      // operator's centring error, localised_features.h).
      Eigen::Matrix4d tracker_from_plane = Eigen::Matrix4d::Identity();
      tracker_from_plane.topLeftCorner<3, 3>() = rotation;
      tracker_from_plane.topRightCorner<3, 1>() =
          point.point_in_tracker -
          rotation * Eigen::Vector3d(true_probe_from_image.sx() * u,
                                     true_probe_from_image.sy() * v, elevation(rng));
      TrackedPoint view;
      view.frame = static_cast<int>(views.size());
      view.label = point.label;
      view.tracker_from_probe =
          AddTrackerNoise(tracker_from_plane * plane_from_probe, options.noise_position_mm,
                          options.noise_rotation_deg, rng);
      view.u = u + click(rng);
      view.v = v + click(rng);
      views.push_back(std::move(view));
    }
  }
  return views;
}

}  // namespace uscal
