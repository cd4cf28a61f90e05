#include "core/simulation/tracker_noise.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/fixed_angles.h"

namespace uscal {
namespace {

Eigen::Vector3d GaussianVector(double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0, 1);
  const double x = normal(rng), y = normal(rng), z = normal(rng);
  return sigma * Eigen::Vector3d(x, y, z);
}

Eigen::Vector3d RandomDirection(std::mt19937_64& rng) {
  Eigen::Vector3d v;
  do {
    v = GaussianVector(1, rng);
  } while (v.norm() < 1e-6);
  return v.normalized();
}

Eigen::Matrix4d Perturb(const Eigen::Matrix4d& pose, const Eigen::Vector3d& shift,
                        const Eigen::Vector3d& rotation_vector) {
  Eigen::Matrix4d out = pose;
  const double angle = rotation_vector.norm();
  if (angle > 0) {
    out.topLeftCorner<3, 3>() =
        pose.topLeftCorner<3, 3>() *
        Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  }
  out.topRightCorner<3, 1>() += shift;
  return out;
}

}  // namespace

Eigen::Matrix4d AddTrackerNoise(const Eigen::Matrix4d& tracker_from_sensor, double position_rms_mm,
                                double rotation_rms_deg, std::mt19937_64& rng) {
  const Eigen::Vector3d shift = GaussianVector(position_rms_mm / std::sqrt(3.0), rng);
  const Eigen::Vector3d rotation = GaussianVector(Radians(rotation_rms_deg) / std::sqrt(3.0), rng);
  return Perturb(tracker_from_sensor, shift, rotation);
}

Eigen::Matrix4d AddGrossError(const Eigen::Matrix4d& tracker_from_sensor, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> distance(10, 30), angle(Radians(2), Radians(8));
  const Eigen::Vector3d shift = RandomDirection(rng) * distance(rng);
  const Eigen::Vector3d rotation = RandomDirection(rng) * angle(rng);
  return Perturb(tracker_from_sensor, shift, rotation);
}

PoseError PoseErrorOf(const Eigen::Matrix4d& true_pose, const Eigen::Matrix4d& reported) {
  PoseError error;
  error.position_mm = (reported.topRightCorner<3, 1>() - true_pose.topRightCorner<3, 1>()).norm();
  const Eigen::Matrix3d delta =
      true_pose.topLeftCorner<3, 3>().transpose() * reported.topLeftCorner<3, 3>();
  error.rotation_deg = Degrees(Eigen::AngleAxisd(delta).angle());
  return error;
}

}  // namespace uscal
