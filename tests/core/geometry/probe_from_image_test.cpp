#include "core/geometry/probe_from_image.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_support.h"

namespace uscal {
namespace {

// Every image point maps to the same place: columns 0, 1 (scaled axes) and 3 (translation)
// of the affine are unchanged. Column 2 (the plane normal) may flip when a scale is negative.
void ExpectSameImageMapping(const CalibrationParameters& a, const CalibrationParameters& b) {
  const Matrix34 ma = ProbeFromImage::FromParameters(a).Affine();
  const Matrix34 mb = ProbeFromImage::FromParameters(b).Affine();
  EXPECT_MATRIX_NEAR(ma.col(0), mb.col(0), 1e-12);
  EXPECT_MATRIX_NEAR(ma.col(1), mb.col(1), 1e-12);
  EXPECT_MATRIX_NEAR(ma.col(3), mb.col(3), 1e-12);
  EXPECT_NEAR(std::abs(ma.col(2).dot(mb.col(2))), 1.0, 1e-12);
}

void ExpectCanonical(const CalibrationParameters& p) {
  EXPECT_GT(p.sx, 0);
  EXPECT_GT(p.sy, 0);
  EXPECT_LE(std::abs(p.angles.beta), kPi / 2 + 1e-12);
  EXPECT_GT(p.angles.alpha, -kPi);
  EXPECT_LE(p.angles.alpha, kPi);
  EXPECT_GT(p.angles.gamma, -kPi);
  EXPECT_LE(p.angles.gamma, kPi);
}

CalibrationParameters Params(double sx, double sy, double alpha, double beta, double gamma) {
  CalibrationParameters p;
  p.sx = sx;
  p.sy = sy;
  p.x = 10;
  p.y = -20;
  p.z = 30;
  p.angles = {alpha, beta, gamma};
  return p;
}

TEST(CanonicalizeTest, AlreadyCanonicalIsUntouched) {
  const CalibrationParameters p = Params(0.08, 0.09, 0.3, -0.4, 2.0);
  const CalibrationParameters c = Canonicalize(p);
  EXPECT_DOUBLE_EQ(c.angles.alpha, p.angles.alpha);
  EXPECT_DOUBLE_EQ(c.angles.beta, p.angles.beta);
  EXPECT_DOUBLE_EQ(c.angles.gamma, p.angles.gamma);
  EXPECT_DOUBLE_EQ(c.sx, p.sx);
}

TEST(CanonicalizeTest, Step1WrapsMultiplesOfTwoPi) {
  const CalibrationParameters p = Params(0.08, 0.09, 0.3 + 4 * kPi, -0.4 - 2 * kPi, 2.0 + 2 * kPi);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_NEAR(c.angles.alpha, 0.3, 1e-12);
  EXPECT_NEAR(c.angles.beta, -0.4, 1e-12);
  EXPECT_NEAR(c.angles.gamma, 2.0, 1e-12);
  ExpectSameImageMapping(p, c);
  // With positive scales the matrix is unchanged exactly, normal included.
  EXPECT_MATRIX_NEAR(ProbeFromImage::FromParameters(p).Affine(),
                     ProbeFromImage::FromParameters(c).Affine(), 1e-12);
}

TEST(CanonicalizeTest, Step2BetaAboveHalfPi) {
  const CalibrationParameters p = Params(0.08, 0.09, 0.3, 2.0, -1.0);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_NEAR(c.angles.beta, kPi - 2.0, 1e-12);
  EXPECT_MATRIX_NEAR(ProbeFromImage::FromParameters(p).Affine(),
                     ProbeFromImage::FromParameters(c).Affine(), 1e-12);
}

TEST(CanonicalizeTest, Step2BetaBelowMinusHalfPi) {
  const CalibrationParameters p = Params(0.08, 0.09, -2.5, -2.2, 2.9);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_MATRIX_NEAR(ProbeFromImage::FromParameters(p).Affine(),
                     ProbeFromImage::FromParameters(c).Affine(), 1e-12);
}

TEST(CanonicalizeTest, Step3NegativeSy) {
  const CalibrationParameters p = Params(0.08, -0.09, 0.3, 0.4, 0.5);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_NEAR(c.angles.gamma, 0.5 + kPi - 2 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(c.sy, 0.09);
  ExpectSameImageMapping(p, c);
}

TEST(CanonicalizeTest, Step4NegativeSx) {
  const CalibrationParameters p = Params(-0.08, 0.09, 0.3, 0.4, 0.5);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_NEAR(c.angles.beta, -0.4, 1e-12);
  EXPECT_NEAR(c.angles.gamma, kPi - 0.5, 1e-12);
  ExpectSameImageMapping(p, c);
}

TEST(CanonicalizeTest, BothScalesNegativeComposesToMinusGamma) {
  const CalibrationParameters p = Params(-0.08, -0.09, 0.3, 0.4, 0.5);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  EXPECT_NEAR(c.angles.gamma, -0.5, 1e-12);
  EXPECT_NEAR(c.angles.beta, -0.4, 1e-12);
  ExpectSameImageMapping(p, c);
}

TEST(CanonicalizeTest, BothScalesNegativeAndBetaOutsideRange) {
  const CalibrationParameters p = Params(-0.08, -0.09, 2.8, 2.5, -3.0);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  ExpectSameImageMapping(p, c);
}

TEST(CanonicalizeTest, Step5RewrapsAfterCorrections) {
  // gamma near pi plus the step-3 pi leaves the range and must be wrapped again.
  const CalibrationParameters p = Params(0.08, -0.09, 3.0, 0.1, 3.1);
  const CalibrationParameters c = Canonicalize(p);
  ExpectCanonical(c);
  ExpectSameImageMapping(p, c);
}

TEST(CanonicalizeTest, RandomParametersAlwaysCanonicalAndEquivalent) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-10, 10), scale(0.05, 0.2), sign(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const CalibrationParameters p =
        Params(scale(rng) * (sign(rng) < 0 ? -1 : 1), scale(rng) * (sign(rng) < 0 ? -1 : 1),
               angle(rng), angle(rng), angle(rng));
    const CalibrationParameters c = Canonicalize(p);
    ExpectCanonical(c);
    ExpectSameImageMapping(p, c);
  }
}

TEST(ProbeFromImageTest, AffineLayoutAndPointMapping) {
  const CalibrationParameters p = Params(0.08, 0.09, 0.3, -0.4, 2.0);
  const ProbeFromImage cal = ProbeFromImage::FromParameters(p);
  const Matrix34 m = cal.Affine();
  EXPECT_NEAR(m.col(0).norm(), 0.08, 1e-15);
  EXPECT_NEAR(m.col(1).norm(), 0.09, 1e-15);
  EXPECT_NEAR(m.col(2).norm(), 1.0, 1e-15);
  const Eigen::Vector3d q = cal.PointInProbe(100, 200);
  EXPECT_MATRIX_NEAR(q, (m * Eigen::Vector4d(100, 200, 0, 1)).eval(), 1e-12);
}

TEST(ProbeFromImageTest, FromAffineRecoversParameters) {
  const CalibrationParameters p = Params(0.08, 0.09, 0.3, -0.4, 2.0);
  const ProbeFromImage back = ProbeFromImage::FromAffine(ProbeFromImage::FromParameters(p).Affine());
  const CalibrationParameters q = back.Parameters();
  EXPECT_NEAR(q.sx, p.sx, 1e-12);
  EXPECT_NEAR(q.sy, p.sy, 1e-12);
  EXPECT_NEAR(q.angles.alpha, p.angles.alpha, 1e-12);
  EXPECT_NEAR(q.angles.beta, p.angles.beta, 1e-12);
  EXPECT_NEAR(q.angles.gamma, p.angles.gamma, 1e-12);
  EXPECT_NEAR(q.z, 30, 1e-12);
}

TEST(ProbeFromImageTest, MatrixTextNamesTheFrames) {
  const std::string text = ProbeFromImage::FromParameters(Params(0.1, 0.1, 0, 0, 0)).MatrixText();
  EXPECT_NE(text.find("probe_from_image"), std::string::npos);
  EXPECT_NE(text.find("Probe mm"), std::string::npos);
}

}  // namespace
}  // namespace uscal
