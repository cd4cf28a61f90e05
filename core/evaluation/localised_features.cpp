#include "core/evaluation/localised_features.h"

#include <cmath>

namespace uscal {

bool LocalisationNoise::IsValid(std::string* why) const {
  if (!(point_sigma_px >= 0) || !(line_sigma_px >= 0) || !(elevation_sigma_mm >= 0) ||
      !(wall_beam_half_width_mm >= 0)) {
    *why = "localisation errors must be >= 0";
    return false;
  }
  return true;
}

Eigen::Matrix4d ShiftAlongPlaneNormal(const Eigen::Matrix4d& tracker_from_probe,
                                      const ProbeFromImage& probe_from_image,
                                      double elevation_mm) {
  // The true point is tracker_from_probe (P(u, v) + e n); data that map P(u, v) there are
  // tracker_from_probe * Translate(-e n) (n: the image plane's normal in the Probe frame).
  Eigen::Matrix4d shifted = tracker_from_probe;
  shifted.topRightCorner<3, 1>() -= tracker_from_probe.topLeftCorner<3, 3>() *
                                    probe_from_image.rotation().col(2) * elevation_mm;
  return shifted;
}

TrackedPoints ClickedPoints(const SimulatedScan& scan, const LocalisationNoise& noise,
                            std::mt19937_64& rng) {
  std::normal_distribution<double> click(0, noise.point_sigma_px);
  std::normal_distribution<double> elevation(0, noise.elevation_sigma_mm);
  const bool point_target = scan.truth.phantom == Phantom::kCrossWire;
  TrackedPoints points;
  for (const FeatureTruth& feature : scan.truth.features) {
    const TrackedFrame& frame = scan.sequence.frames[static_cast<size_t>(feature.frame)];
    const std::optional<Eigen::Matrix4d> probe = frame.Pose(kTrackerFromProbe);
    if (!probe) continue;
    for (size_t k = 0; k < feature.points.size(); ++k) {
      TrackedPoint p;
      p.frame = feature.frame;
      p.label = k < feature.labels.size() ? feature.labels[k] : "";
      p.u = feature.points[k].x() + click(rng);
      p.v = feature.points[k].y() + click(rng);
      p.tracker_from_probe =
          point_target ? ShiftAlongPlaneNormal(*probe, scan.truth.probe_from_image, elevation(rng))
                       : *probe;
      p.tracker_from_phantom = frame.Pose(kTrackerFromPhantom);
      points.push_back(std::move(p));
    }
  }
  return points;
}

namespace {

// Fig. 5: how much nearer the probe a wall's first echo comes, in pixels of depth. With the
// wall's normal N in the image frame (lateral a, beam b, elevation n), the beam's edge at
// elevation +-w meets the wall w |N_n / N_b| mm before its centre line does.
double BeamThicknessBiasPx(const SimulationTruth& truth, int frame, double half_width_mm) {
  const Eigen::Matrix4d& tracker_from_probe = truth.true_tracker_from_probe[static_cast<size_t>(frame)];
  const Eigen::Matrix3d tracker_from_image_axes =
      tracker_from_probe.topLeftCorner<3, 3>() * truth.probe_from_image.rotation();
  const Eigen::Vector3d wall_normal =
      truth.true_tracker_from_phantom[static_cast<size_t>(frame)].topLeftCorner<3, 3>().col(2);
  const Eigen::Vector3d normal_in_image = tracker_from_image_axes.transpose() * wall_normal;
  if (std::abs(normal_in_image.y()) < 1e-9) return 0;
  return half_width_mm * std::abs(normal_in_image.z() / normal_in_image.y()) /
         truth.probe_from_image.sy();
}

}  // namespace

PlaneObservations DetectedLines(const SimulatedScan& scan, const LocalisationNoise& noise,
                                std::mt19937_64& rng) {
  std::normal_distribution<double> error(0, noise.line_sigma_px);
  const bool physical_wall = scan.truth.phantom == Phantom::kSingleWall;
  PlaneObservations observations;
  for (const FeatureTruth& feature : scan.truth.features) {
    if (feature.points.size() != 2) continue;
    const TrackedFrame& frame = scan.sequence.frames[static_cast<size_t>(feature.frame)];
    const std::optional<Eigen::Matrix4d> probe = frame.Pose(kTrackerFromProbe);
    if (!probe) continue;
    // v grows away from the probe: the early echo has a smaller v.
    const double bias = physical_wall ? -BeamThicknessBiasPx(scan.truth, feature.frame,
                                                             noise.wall_beam_half_width_mm)
                                      : 0.0;
    PlaneObservation o;
    o.frame = feature.frame;
    for (const Eigen::Vector2d& end : feature.points) {
      o.points.push_back(end + Eigen::Vector2d(0, bias + error(rng)));
    }
    o.tracker_from_probe = *probe;
    o.tracker_from_phantom = frame.Pose(kTrackerFromPhantom);
    observations.push_back(std::move(o));
  }
  return observations;
}

}  // namespace uscal
