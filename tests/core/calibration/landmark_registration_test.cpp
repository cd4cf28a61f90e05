#include "core/calibration/landmark_registration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation/rigid_transform.h"
#include "core/simulation/stylus_landmarks.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// The eight landmarks of the fCal phantom 2.0 (PLUS's device set).
std::vector<PhantomLandmark> FcalLandmarks() {
  return {{"#1", {104.3, 5.0, 20.0}}, {"#2", {104.3, 45.0, 20.0}}, {"#3", {104.3, 45.0, 0.0}},
          {"#4", {104.3, -5.0, 0.0}}, {"#5", {-34.3, 45.0, 15.0}}, {"#6", {-34.3, -5.0, 20.0}},
          {"#7", {-34.3, -5.0, 0.0}}, {"#8", {-34.3, 45.0, 0.0}}};
}

std::vector<Eigen::Vector3d> Touched(const StylusLandmarkScan& scan) {
  std::vector<int> frames;
  return TipPositions(scan.sequence, "Stylus", "Reference", scan.tip_in_stylus, "simulated",
                      &frames);
}

TEST(LandmarkRegistrationTest, ExactWithoutNoise) {
  StylusLandmarkOptions options = DefaultStylusLandmarkPlacement(3);
  options.noise_position_mm = options.noise_rotation_deg = 0;
  const StylusLandmarkScan scan = SimulateStylusOnLandmarks(FcalLandmarks(), options);
  ASSERT_EQ(scan.sequence.frames.size(), 8u);
  const PhantomRegistrationReport report = RegisterPhantom(FcalLandmarks(), Touched(scan), {});
  EXPECT_LT(
      (report.reference_from_phantom - scan.true_reference_from_phantom).cwiseAbs().maxCoeff(),
      1e-9);
  EXPECT_LT(report.fre_mm, 1e-9);
  EXPECT_EQ(report.landmarks.size(), 8u);
}

// Over many seeds with tracker noise, the error of the registered phantom at its landmarks'
// centroid and at a far corner has the RMS Fitzpatrick's formula predicts from the FRE, and
// stays within twice the prediction on nearly every seed.
TEST(LandmarkRegistrationTest, RecoversThePoseWithinItsPredictedPrecision) {
  const std::vector<PhantomLandmark> landmarks = FcalLandmarks();
  const Eigen::Vector3d far_corner(140, 60, 35);
  constexpr int kSeeds = 300;
  double actual_squares = 0, predicted_squares = 0;
  int within_twice = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const StylusLandmarkScan scan =
        SimulateStylusOnLandmarks(landmarks, DefaultStylusLandmarkPlacement(seed));
    const PhantomRegistrationReport report = RegisterPhantom(landmarks, Touched(scan), {});
    for (const Eigen::Vector3d& target : {report.centroid_in_phantom, far_corner}) {
      const double actual = (TransformPoint(report.reference_from_phantom, target) -
                             TransformPoint(scan.true_reference_from_phantom, target))
                                .norm();
      const double predicted = report.PredictedTre(target);
      actual_squares += actual * actual;
      predicted_squares += predicted * predicted;
      within_twice += actual < 2 * predicted ? 1 : 0;
    }
  }
  const double ratio = std::sqrt(actual_squares / predicted_squares);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
  EXPECT_GE(within_twice, static_cast<int>(0.95 * 2 * kSeeds));
}

TEST(LandmarkRegistrationTest, RefusesDegenerateLandmarkSets) {
  const std::vector<PhantomLandmark> all = FcalLandmarks();
  const std::vector<PhantomLandmark> two(all.begin(), all.begin() + 2);
  EXPECT_THROW(RegisterPhantom(two, {all[0].position, all[1].position}, {}), UnidentifiableError);
  const std::vector<PhantomLandmark> collinear = {
      {"a", {0, 0, 0}}, {"b", {10, 0.1, 0}}, {"c", {30, 0, 0.2}}, {"d", {50, -0.1, 0}}};
  std::vector<Eigen::Vector3d> touched;
  for (const PhantomLandmark& l : collinear) touched.push_back(l.position);
  EXPECT_THROW(RegisterPhantom(collinear, touched, {}), UnidentifiableError);
  touched.pop_back();
  EXPECT_THROW(RegisterPhantom(collinear, touched, {}), InputError);
}

}  // namespace
}  // namespace uscal
