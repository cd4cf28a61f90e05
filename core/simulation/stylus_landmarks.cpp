#include "core/simulation/stylus_landmarks.h"

#include <Eigen/Geometry>

#include <cmath>

#include "core/simulation/random_streams.h"
#include "core/simulation/rigid_transform.h"
#include "core/simulation/scan_trajectory.h"
#include "core/simulation/tracker_noise.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d Rotation(double angle_deg, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle_deg * kPi / 180, axis.normalized()).toRotationMatrix();
}

}  // namespace

bool StylusLandmarkOptions::IsValid(std::string* why) const {
  if (!(noise_position_mm >= 0) || !(noise_rotation_deg >= 0))
    return *why = "noise must be >= 0", false;
  if (!(max_tilt_deg >= 0 && max_tilt_deg < 90))
    return *why = "max_tilt_deg must be in [0, 90)", false;
  return true;
}

StylusLandmarkOptions DefaultStylusLandmarkPlacement(uint64_t seed) {
  StylusLandmarkOptions options;
  options.seed = seed;
  options.reference_from_phantom = RigidTransform(
      Rotation(90, {0, 0, 1}) * Rotation(-15, {1, 0, 0}), Eigen::Vector3d(15, -25, -40));
  options.tracker_from_reference = RigidTransform(
      Rotation(30, {0, 1, 0}) * Rotation(170, {1, 0, 0}), Eigen::Vector3d(40, -60, -300));
  return options;
}

StylusLandmarkScan SimulateStylusOnLandmarks(const std::vector<PhantomLandmark>& landmarks,
                                             const StylusLandmarkOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("stylus-on-landmarks simulation: " + why);
  StylusLandmarkScan scan;
  scan.tip_in_stylus = kTipInStylus;
  scan.true_reference_from_phantom = options.reference_from_phantom;
  scan.sequence.orientation = "XX";
  std::mt19937_64 motion = MakeStream(options.seed, RandomStream::kMotion);
  std::mt19937_64 noise = MakeStream(options.seed, RandomStream::kTrackerNoise);
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Matrix4d tracker_from_phantom =
      options.tracker_from_reference * options.reference_from_phantom;
  const Eigen::Vector3d shaft_in_stylus = (-kTipInStylus).normalized();
  for (size_t i = 0; i < landmarks.size(); ++i) {
    // The shaft leaves the tip along the phantom's +z, tilted and rolled at random.
    const double tilt = options.max_tilt_deg * std::sqrt(unit(motion));
    const double azimuth = 360 * unit(motion), roll = 360 * unit(motion);
    const Eigen::Vector3d tilt_axis = Rotation(azimuth, {0, 0, 1}) * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d shaft_in_phantom = Rotation(tilt, tilt_axis) * Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d phantom_from_stylus_rotation =
        Rotation(roll, shaft_in_phantom) *
        Eigen::Quaterniond::FromTwoVectors(shaft_in_stylus, shaft_in_phantom).toRotationMatrix();
    const Eigen::Matrix4d phantom_from_stylus =
        RigidTransform(phantom_from_stylus_rotation,
                       landmarks[i].position - phantom_from_stylus_rotation * kTipInStylus);
    TrackedFrame frame;
    frame.timestamp = static_cast<double>(i);
    frame.frame_number = static_cast<long long>(i);
    frame.SetTransform(
        {"Stylus", "Tracker"},
        AddTrackerNoise(tracker_from_phantom * phantom_from_stylus, options.noise_position_mm,
                        options.noise_rotation_deg, noise));
    frame.SetTransform({"Reference", "Tracker"},
                       AddTrackerNoise(options.tracker_from_reference, options.noise_position_mm,
                                       options.noise_rotation_deg, noise));
    scan.sequence.frames.push_back(std::move(frame));
  }
  return scan;
}

}  // namespace uscal
