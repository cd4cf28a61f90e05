#include "tests/core/calibration/simulated_observations.h"

#include <random>

namespace uscal::testing {

SimulatedScan SimulateForCalibration(const SimulationSettings& settings) {
  SimulationOptions options;
  options.phantom = settings.phantom;
  options.seed = settings.seed;
  options.protocol = settings.protocol;
  options.outlier_fraction = settings.outlier_fraction;
  options.moving_phantom = settings.moving_phantom;
  options.frames = settings.frames;
  options.render_images = false;
  if (settings.noise_free) options.noise_position_mm = options.noise_rotation_deg = 0;
  return Simulate(options);
}

TrackedPoints PointsFromScan(const SimulatedScan& scan, double pixel_noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, pixel_noise);
  TrackedPoints points;
  for (const FeatureTruth& feature : scan.truth.features) {
    const TrackedFrame& frame = scan.sequence.frames[feature.frame];
    const std::optional<Eigen::Matrix4d> probe = frame.Pose(kTrackerFromProbe);
    if (!probe) continue;
    for (size_t k = 0; k < feature.points.size(); ++k) {
      TrackedPoint p;
      p.frame = feature.frame;
      p.label = feature.labels[k];
      p.u = feature.points[k].x() + noise(rng);
      p.v = feature.points[k].y() + noise(rng);
      p.tracker_from_probe = *probe;
      if (frame.FindTransform(kTrackerFromPhantom) != nullptr) p.tracker_from_phantom = frame.Pose(kTrackerFromPhantom);
      if (const std::optional<Eigen::Matrix4d> stylus = frame.Pose(kTrackerFromStylus)) {
        p.tip_in_tracker = stylus->topLeftCorner<3, 3>() * scan.truth.tip_in_stylus + stylus->topRightCorner<3, 1>();
      }
      points.push_back(p);
    }
  }
  return points;
}

std::vector<Eigen::Matrix4d> StylusPoses(const SimulatedScan& scan) {
  std::vector<Eigen::Matrix4d> poses;
  for (const TrackedFrame& frame : scan.sequence.frames) {
    if (const std::optional<Eigen::Matrix4d> stylus = frame.Pose(kTrackerFromStylus)) poses.push_back(*stylus);
  }
  return poses;
}

double CornerError(const ProbeFromImage& estimate, const SimulatedScan& scan) {
  const double u = scan.truth.width - 1, v = scan.truth.height - 1;
  return (estimate.PointInProbe(u, v) - scan.truth.probe_from_image.PointInProbe(u, v)).norm();
}

}  // namespace uscal::testing
