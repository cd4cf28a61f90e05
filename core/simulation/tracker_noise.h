#pragma once
// Tracker error model (docs/simulation.md): what a position sensor reports for a true pose.
#include <Eigen/Core>
#include <random>

namespace uscal {

// Gaussian noise on a reported pose tracker_from_sensor: the sensor's origin moves by a
// vector whose RMS length is position_rms_mm (each axis position_rms_mm / sqrt(3)), and the
// sensor turns about its own origin by a rotation vector whose RMS angle is
// rotation_rms_deg (each component rotation_rms_deg / sqrt(3)):
//   reported = [R * exp(omega) | t + delta].
Eigen::Matrix4d AddTrackerNoise(const Eigen::Matrix4d& tracker_from_sensor, double position_rms_mm,
                                double rotation_rms_deg, std::mt19937_64& rng);

// A gross tracker error (a magnetic disturbance, a swapped sample): the origin moves by 10-30
// mm and the sensor turns by 2-8 degrees, in random directions.
Eigen::Matrix4d AddGrossError(const Eigen::Matrix4d& tracker_from_sensor, std::mt19937_64& rng);

// The error of a reported pose: |t_reported - t_true| in mm and the angle of
// R_true^T R_reported in degrees.
struct PoseError {
  double position_mm = 0;
  double rotation_deg = 0;
};
PoseError PoseErrorOf(const Eigen::Matrix4d& true_pose, const Eigen::Matrix4d& reported);

}  // namespace uscal
