// PivotCalibrationComponent: the studio's pivot calibration, on simulated stylus recordings.
#include "core/session/pivot_calibration_component.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/demo/studio_demo_files.h"
#include "core/io/tool_poses.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(PivotCalibrationComponentTest, RecoversTheTrueTipWithinItsPredictedSpreadOverSeeds) {
  const std::string dir = testing::TempDir("PivotComponentSeeds");
  InlineJobRunner runner;
  PivotCalibrationComponent component(&runner);
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const std::string path = dir + "/pivot_" + std::to_string(seed) + ".igs.mha";
    const SimulationTruth truth = WritePivotDemoSequence(path, seed);
    ASSERT_TRUE(component.RequestCalibrateFile({path, "Stylus"}, PivotOptions{}));
    ASSERT_EQ(component.job().state(), JobState::kSucceeded) << component.job().last_error();
    const PivotReport& report = *component.report();
    // The pivot is the mean of the n tip positions R_i tip + t_i, each scattered by the
    // per-axis standard deviations: its standard error is that over sqrt(n) (Detmer 1994).
    const double n = report.poses_used;
    const Eigen::Vector3d pivot_error = report.pivot_in_tracker - truth.pivot_in_tracker;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LT(std::abs(pivot_error(axis)), 4 * report.standard_deviation_mm(axis) / std::sqrt(n))
          << "seed " << seed << " axis " << axis;
    }
    // The tip, in the tool's frame, is within the spread of one tip position.
    EXPECT_LT((report.tip_in_tool - truth.tip_in_stylus).norm(), report.rms_uncertainty_mm)
        << "seed " << seed;
    EXPECT_GT(report.rms_uncertainty_mm, 0.1);  // the simulated tracker has noise
  }
}

TEST(PivotCalibrationComponentTest, GivesWhatCalibratePivotGivesOnTheSameFile) {
  const std::string dir = testing::TempDir("PivotComponentSame");
  const std::string path = dir + "/pivot.igs.mha";
  WritePivotDemoSequence(path, 3);
  InlineJobRunner runner;
  PivotCalibrationComponent component(&runner);
  PivotOptions options;
  options.solver = PivotSolver::kIterative;
  ASSERT_TRUE(component.RequestCalibrateFile({path, "Stylus"}, options));
  const PivotReport direct = CalibratePivot(ReadToolPoses(path, "Stylus"), options, path);
  ASSERT_TRUE(component.report());
  EXPECT_EQ(component.report()->tip_in_tool, direct.tip_in_tool);
  EXPECT_EQ(component.report()->ToJson(), direct.ToJson());
  // Poses already in memory (live acquisition) take the same path.
  ASSERT_TRUE(component.RequestCalibratePoses(ReadToolPoses(path, "Stylus"), "live", options));
  EXPECT_EQ(component.report()->tip_in_tool, direct.tip_in_tool);
}

TEST(PivotCalibrationComponentTest, ABadFileFailsWithOneLineAndKeepsNoReport) {
  const std::string dir = testing::TempDir("PivotComponentBad");
  InlineJobRunner runner;
  PivotCalibrationComponent component(&runner);
  std::vector<std::string> errors;
  ReportJob<PivotReport>::Observers observers;
  observers.error = [&](const std::string& message) { errors.push_back(message); };
  component.job().SetObservers(observers);
  WritePivotDemoSequence(dir + "/pivot.igs.mha", 1);
  ASSERT_TRUE(component.RequestCalibrateFile({dir + "/pivot.igs.mha", "Stylus"}, PivotOptions{}));
  ASSERT_TRUE(component.report());
  // A tool the recording does not have: failed, the old report gone, one line naming it.
  EXPECT_TRUE(component.RequestCalibrateFile({dir + "/pivot.igs.mha", "Needle"}, PivotOptions{}));
  EXPECT_EQ(component.job().state(), JobState::kFailed);
  EXPECT_FALSE(component.report());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("NeedleToTracker"), std::string::npos) << errors[0];
  EXPECT_EQ(errors[0].find('\n'), std::string::npos) << errors[0];
  EXPECT_EQ(component.job().last_error(), errors[0]);
}

TEST(PivotCalibrationComponentTest, OneJobAtATimeAndCancel) {
  const std::string dir = testing::TempDir("PivotComponentBusy");
  WritePivotDemoSequence(dir + "/pivot.igs.mha", 2);
  testing::SteppedJobRunner runner;
  PivotCalibrationComponent component(&runner);
  std::vector<std::string> rejections;
  ReportJob<PivotReport>::Observers observers;
  observers.rejected = [&](const std::string& message) { rejections.push_back(message); };
  component.job().SetObservers(observers);
  const PivotInput input{dir + "/pivot.igs.mha", "Stylus"};
  ASSERT_TRUE(component.RequestCalibrateFile(input, PivotOptions{}));
  EXPECT_TRUE(component.job().busy());
  EXPECT_FALSE(component.RequestCalibrateFile(input, PivotOptions{}));
  ASSERT_EQ(rejections.size(), 1u);
  EXPECT_NE(rejections[0].find("RequestStart is not possible in state Running"), std::string::npos)
      << rejections[0];
  EXPECT_TRUE(component.RequestCancel());
  runner.Finish();
  EXPECT_EQ(component.job().state(), JobState::kCancelled);
  EXPECT_FALSE(component.report());
  EXPECT_FALSE(component.RequestCancel());  // nothing runs
  ASSERT_TRUE(component.RequestCalibrateFile(input, PivotOptions{}));
  runner.Finish();
  EXPECT_EQ(component.job().state(), JobState::kSucceeded);
  EXPECT_TRUE(component.report());
}

}  // namespace
}  // namespace uscal
