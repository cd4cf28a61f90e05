#include "core/geometry/fixed_angles.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(FixedAnglesTest, MatchesPragerEquation2) {
  const FixedAngles a{0.3, -0.7, 1.1};
  const double ca = std::cos(a.alpha), sa = std::sin(a.alpha);
  const double cb = std::cos(a.beta), sb = std::sin(a.beta);
  const double cg = std::cos(a.gamma), sg = std::sin(a.gamma);
  Eigen::Matrix3d expected;
  expected << ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg,  //
      sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg,          //
      -sb, cb * sg, cb * cg;
  EXPECT_MATRIX_NEAR(RotationFromFixedAngles(a), expected, 1e-15);
}

TEST(FixedAnglesTest, RoundTripsOverRandomAngles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-kPi, kPi), half(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const FixedAngles a{any(rng), half(rng), any(rng)};
    const FixedAngles b = FixedAnglesFromRotation(RotationFromFixedAngles(a));
    EXPECT_NEAR(a.alpha, b.alpha, 1e-9);
    EXPECT_NEAR(a.beta, b.beta, 1e-9);
    EXPECT_NEAR(a.gamma, b.gamma, 1e-9);
  }
}

TEST(FixedAnglesTest, SingularBetaStillReproducesTheRotation) {
  for (double beta : {kPi / 2, -kPi / 2}) {
    const Eigen::Matrix3d r = RotationFromFixedAngles({0.4, beta, -0.9});
    EXPECT_MATRIX_NEAR(RotationFromFixedAngles(FixedAnglesFromRotation(r)), r, 1e-12);
  }
}

TEST(FixedAnglesTest, NearestRotationIsProperAndClosest) {
  const Eigen::Matrix3d r = RotationFromFixedAngles({0.2, 0.3, 0.4});
  Eigen::Matrix3d noisy = r;
  noisy(0, 1) += 1e-3;
  noisy(2, 2) -= 2e-3;
  const Eigen::Matrix3d q = NearestRotation(noisy);
  EXPECT_NEAR(q.determinant(), 1.0, 1e-12);
  EXPECT_MATRIX_NEAR(q * q.transpose(), Eigen::Matrix3d::Identity(), 1e-12);
  EXPECT_LT((q - r).norm(), 3e-3);
  // A reflection is mapped to a proper rotation.
  EXPECT_NEAR(NearestRotation(-Eigen::Matrix3d::Identity()).determinant(), 1.0, 1e-12);
}

TEST(FixedAnglesTest, WrapAngleIntoHalfOpenRange) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5 + 4 * kPi), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5 - 2 * kPi), -0.5, 1e-12);
}

}  // namespace
}  // namespace uscal
