#include "core/calibration/pivot_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/util/errors.h"
#include "tests/core/calibration/simulated_observations.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

std::vector<Eigen::Matrix4d> PivotPoses(uint64_t seed, double outlier_fraction) {
  testing::SimulationSettings settings;
  settings.phantom = Phantom::kPivot;
  settings.seed = seed;
  settings.outlier_fraction = outlier_fraction;
  return testing::StylusPoses(testing::SimulateForCalibration(settings));
}

TEST(PivotTest, BothSolversFindTheTipOverManySeeds) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    testing::SimulationSettings settings;
    settings.phantom = Phantom::kPivot;
    settings.seed = seed;
    const SimulatedScan scan = testing::SimulateForCalibration(settings);
    const std::vector<Eigen::Matrix4d> poses = testing::StylusPoses(scan);
    PivotOptions options;
    const PivotReport algebraic = CalibratePivot(poses, options);
    options.solver = PivotSolver::kIterative;
    const PivotReport iterative = CalibratePivot(poses, options);
    // Tracker noise 0.8 mm RMS per pose over ~40 poses: the tip is found to about a millimetre.
    EXPECT_LT((algebraic.tip_in_tool - scan.truth.tip_in_stylus).norm(), 3.0) << seed;
    EXPECT_LT((algebraic.pivot_in_tracker - scan.truth.pivot_in_tracker).norm(), 3.0) << seed;
    // The same least-squares problem: Detmer's alternation converges to the one-step answer.
    EXPECT_MATRIX_NEAR(iterative.tip_in_tool, algebraic.tip_in_tool, 1e-5);
    EXPECT_GT(iterative.iterations, 1);
    EXPECT_NEAR(algebraic.rms_uncertainty_mm, algebraic.standard_deviation_mm.norm(), 1e-12);
    EXPECT_GT(algebraic.rms_mm, 0.1);
    EXPECT_LT(algebraic.rms_mm, 5.0);
  }
}

TEST(PivotTest, RansacKeepsTheTipWithThirtyPercentOutliers) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    testing::SimulationSettings settings;
    settings.phantom = Phantom::kPivot;
    settings.seed = seed;
    settings.outlier_fraction = 0.3;
    const SimulatedScan scan = testing::SimulateForCalibration(settings);
    PivotOptions options;
    options.use_ransac = true;
    options.ransac.seed = seed;
    const PivotReport report = CalibratePivot(testing::StylusPoses(scan), options);
    EXPECT_LT((report.tip_in_tool - scan.truth.tip_in_stylus).norm(), 3.0) << seed;
    EXPECT_GT(report.poses_rejected, 0);
  }
}

TEST(PivotTest, RotationAboutOneAxisIsUnidentifiable) {
  std::vector<Eigen::Matrix4d> poses;
  const Eigen::Vector3d tip(0, 0, -150), pivot(10, 20, 30);
  for (int i = 0; i < 20; ++i) {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.topRightCorner<3, 1>() = pivot - pose.topLeftCorner<3, 3>() * tip;
    poses.push_back(pose);
  }
  try {
    CalibratePivot(poses, PivotOptions());
    FAIL();
  } catch (const UnidentifiableError& e) {
    EXPECT_NE(std::string(e.what()).find("two different axes"), std::string::npos) << e.what();
  }
}

TEST(PivotTest, BadInput) {
  std::vector<Eigen::Matrix4d> poses = PivotPoses(1, 0);
  poses[2](1, 1) = 3;
  EXPECT_THROW(CalibratePivot(poses, PivotOptions(), "poses.csv"), InputError);
  EXPECT_THROW(CalibratePivot({Eigen::Matrix4d::Identity()}, PivotOptions()), UnidentifiableError);
  PivotOptions bad;
  bad.max_iterations = 0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(PivotTest, JsonHasTheContractKeys) {
  const PivotReport report = CalibratePivot(PivotPoses(2, 0), PivotOptions());
  const nlohmann::json j = nlohmann::json::parse(report.ToJson());
  EXPECT_EQ(j["tip_in_tool"].size(), 3u);
  EXPECT_EQ(j["pivot_in_tracker"].size(), 3u);
  EXPECT_TRUE(j["rms_mm"].is_number());
  EXPECT_NE(report.FullReport().find("tip_in_tool"), std::string::npos);
}

}  // namespace
}  // namespace uscal
