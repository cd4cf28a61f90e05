#include "core/geometry/pose_interpolation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/geometry/fixed_angles.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Analytic rigid motion: a constant angular velocity about a fixed axis plus a constant
// linear velocity. Slerp and linear interpolation reproduce it exactly between two samples
// whose rotation differs by less than half a turn.
struct SteadyMotion {
  Eigen::Matrix3d start_rotation;
  Eigen::Vector3d axis;
  double angular_speed;  // rad/s
  Eigen::Vector3d start_position;
  Eigen::Vector3d velocity;  // mm/s

  Eigen::Matrix4d PoseAt(double t) const {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(angular_speed * t, axis).toRotationMatrix() * start_rotation;
    pose.topRightCorner<3, 1>() = start_position + velocity * t;
    return pose;
  }
};

SteadyMotion RandomMotion(std::mt19937_64* rng, double max_angular_speed) {
  std::uniform_real_distribution<double> unit(-1, 1);
  SteadyMotion m;
  m.start_rotation = Eigen::Quaterniond(unit(*rng), unit(*rng), unit(*rng), unit(*rng))
                         .normalized()
                         .toRotationMatrix();
  m.axis = Eigen::Vector3d(unit(*rng), unit(*rng), unit(*rng)).normalized();
  m.angular_speed = max_angular_speed * unit(*rng);
  m.start_position = 200 * Eigen::Vector3d(unit(*rng), unit(*rng), unit(*rng));
  m.velocity = 100 * Eigen::Vector3d(unit(*rng), unit(*rng), unit(*rng));
  return m;
}

TEST(PoseInterpolationTest, ReproducesSteadyMotionBetweenSamplesOverManySeeds) {
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    // Up to 3 rad/s over a 1 s gap: steps up to 172 degrees, still the shorter arc.
    const SteadyMotion motion = RandomMotion(&rng, 3.0);
    const double t0 = 0.25, t1 = 1.25;
    std::uniform_real_distribution<double> in_gap(t0, t1);
    const double t = in_gap(rng);
    const Eigen::Matrix4d pose =
        InterpolatePoseAtTime(t0, motion.PoseAt(t0), t1, motion.PoseAt(t1), t);
    EXPECT_MATRIX_NEAR(pose, motion.PoseAt(t), 1e-9) << "seed " << seed << " t " << t;
  }
}

TEST(PoseInterpolationTest, EndpointsAreTheSamples) {
  std::mt19937_64 rng(7);
  const SteadyMotion motion = RandomMotion(&rng, 1.0);
  const Eigen::Matrix4d a = motion.PoseAt(0), b = motion.PoseAt(0.5);
  EXPECT_MATRIX_NEAR(InterpolatePose(a, b, 0), a, 1e-12);
  EXPECT_MATRIX_NEAR(InterpolatePose(a, b, 1), b, 1e-12);
  // Coincident samples: the sample itself, whatever t is.
  EXPECT_MATRIX_NEAR(InterpolatePoseAtTime(2.0, a, 2.0, a, 2.0), a, 1e-12);
}

TEST(PoseInterpolationTest, TakesTheShorterArcWhateverTheQuaternionSign) {
  // 0 and 160 degrees about z: halfway must be 80 degrees, not -100.
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = Eigen::Matrix4d::Identity();
  b.topLeftCorner<3, 3>() = Eigen::AngleAxisd(Radians(160), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d half = InterpolatePose(a, b, 0.5).topLeftCorner<3, 3>();
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(Radians(80), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_MATRIX_NEAR(half, expected, 1e-12);
  // The same across the +-180 degree seam: 170 and -170 are 20 degrees apart through 180.
  a.topLeftCorner<3, 3>() = Eigen::AngleAxisd(Radians(170), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.topLeftCorner<3, 3>() = Eigen::AngleAxisd(Radians(-170), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d seam = InterpolatePose(a, b, 0.5).topLeftCorner<3, 3>();
  const Eigen::Matrix3d half_turn =
      Eigen::AngleAxisd(Radians(180), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_MATRIX_NEAR(seam, half_turn, 1e-12);
}

TEST(PoseInterpolationTest, SlightlyNonOrthonormalInputGivesARotation) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0, 1e-4);
  const SteadyMotion motion = RandomMotion(&rng, 1.0);
  Eigen::Matrix4d a = motion.PoseAt(0), b = motion.PoseAt(0.1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      a(r, c) += noise(rng);
      b(r, c) += noise(rng);
    }
  }
  const Eigen::Matrix3d rotation = InterpolatePose(a, b, 0.3).topLeftCorner<3, 3>();
  EXPECT_MATRIX_NEAR(rotation.transpose() * rotation, Eigen::Matrix3d::Identity(), 1e-12);
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
  const Eigen::Matrix3d truth = motion.PoseAt(0.03).topLeftCorner<3, 3>();
  EXPECT_MATRIX_NEAR(rotation, truth, 1e-3);
}

TEST(PoseInterpolationTest, BottomRowStaysHomogeneous) {
  std::mt19937_64 rng(3);
  const SteadyMotion motion = RandomMotion(&rng, 2.0);
  const Eigen::Matrix4d pose = InterpolatePose(motion.PoseAt(0), motion.PoseAt(1), 0.7);
  const Eigen::RowVector4d homogeneous(0, 0, 0, 1);
  EXPECT_MATRIX_NEAR(pose.row(3), homogeneous, 0.0);
}

}  // namespace
}  // namespace uscal
