#include "core/geometry/calibration_straightening.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

ProbeFromImage Truth() {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return ProbeFromImage(r, Eigen::Vector3d(11, 48, -0.3), 0.0803, 0.0745);
}

TEST(CalibrationStraighteningTest, AnExactCalibrationIsUnchanged) {
  const StraightenedCalibration s = StraightenCalibration(Truth().Affine(), 640, 480, "cal.xml");
  EXPECT_FALSE(s.straightening.changed());
  EXPECT_MATRIX_NEAR(s.probe_from_image.Affine(), Truth().Affine(), 1e-12);
}

TEST(CalibrationStraighteningTest, MeasuresSkewThirdColumnAndPixelDisplacement) {
  // PLUS's form: the third column scaled by (sx + sy) / 2, the y axis turned by `skew` towards
  // the x axis in the image plane.
  const double skew = Radians(0.33);
  const Eigen::Matrix3d r = Truth().rotation();
  Matrix34 plus = Truth().Affine();
  plus.col(1) = (std::cos(skew) * r.col(1) - std::sin(skew) * r.col(0)) * Truth().sy();
  plus.col(2) *= (Truth().sx() + Truth().sy()) / 2;
  const StraightenedCalibration s = StraightenCalibration(plus, 820, 616, "plus.xml");
  ASSERT_TRUE(s.straightening.changed());
  EXPECT_NEAR(s.straightening.skew_deg, 0.33, 1e-9);
  EXPECT_NEAR(s.straightening.third_column_norm, 0.07740, 1e-9);
  EXPECT_NEAR(s.straightening.normal_tilt_deg, 0, 1e-9);
  // The straightened axes split the skew: each turns by half of it, so the far corner
  // (819, 615) moves by about |(819 sx, 615 sy)| * skew / 2.
  const double expected = Eigen::Vector2d(819 * 0.0803, 615 * 0.0745).norm() * skew / 2;
  EXPECT_NEAR(s.straightening.max_displacement_mm, expected, 0.05 * expected);
  const Eigen::Matrix3d straight = s.probe_from_image.rotation();
  EXPECT_MATRIX_NEAR(straight.transpose() * straight, Eigen::Matrix3d::Identity(), 1e-12);
  EXPECT_NEAR(s.probe_from_image.sx(), 0.0803, 1e-12);
  EXPECT_NEAR(s.probe_from_image.sy(), 0.0745, 1e-12);
  const std::string line = s.straightening.WarningLine("plus.xml");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  for (const char* words :
       {"plus.xml: probe_from_image straightened to [R diag(sx, sy, 1) | t]",
        "image axes 0.33 deg off square", "third column of length 0.0774 (not 1)",
        "pixels of a 820 x 616 image move at most "}) {
    EXPECT_NE(line.find(words), std::string::npos) << words << "\n" << line;
  }
}

TEST(CalibrationStraighteningTest, RefusesWhatIsNotACalibration) {
  Matrix34 sheared = Truth().Affine();
  sheared.col(1) += 0.2 * sheared.col(0);  // about 11 degrees
  EXPECT_THROW(StraightenCalibration(sheared, 640, 480, "x"), InputError);
  Matrix34 flat = Truth().Affine();
  flat.col(0).setZero();
  EXPECT_THROW(StraightenCalibration(flat, 640, 480, "x"), InputError);
  Matrix34 tilted = Truth().Affine();
  tilted.col(2) = tilted.col(0).normalized();
  EXPECT_THROW(StraightenCalibration(tilted, 640, 480, "x"), InputError);
}

}  // namespace
}  // namespace uscal
