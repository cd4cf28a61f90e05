#include "devices/pose_history.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tests/test_support.h"

namespace uscal {
namespace {

ToolPose Sample(const std::string& tool, double t, double x, TransformStatus status = TransformStatus::kOk) {
  ToolPose pose;
  pose.transform = tool;
  pose.matrix(0, 3) = x;
  pose.timestamp = t;
  pose.status = status;
  return pose;
}

TEST(PoseHistoryTest, InterpolatesBetweenTheSamplesAroundTheTime) {
  PoseHistory history(0.1, {"ProbeToTracker"});
  history.Add(Sample("ProbeToTracker", 1.00, 10));
  history.Add(Sample("ProbeToTracker", 1.05, 20));
  const FrameTransform pose = history.PosesAt(1.02).at("ProbeToTracker");
  ASSERT_TRUE(pose.ok());
  EXPECT_NEAR(pose.matrix(0, 3), 14.0, 1e-12);
  // An exact hit on the last sample needs no later one.
  EXPECT_TRUE(history.PosesAt(1.05).at("ProbeToTracker").ok());
  EXPECT_NEAR(history.PosesAt(1.05).at("ProbeToTracker").matrix(0, 3), 20.0, 1e-12);
}

TEST(PoseHistoryTest, InvalidWhenMissingTooFarOrNotSeen) {
  PoseHistory history(0.1, {"ProbeToTracker"});
  EXPECT_FALSE(history.PosesAt(1.0).at("ProbeToTracker").ok()) << "no sample at all";
  history.Add(Sample("ProbeToTracker", 1.0, 0));
  EXPECT_FALSE(history.PosesAt(0.99).at("ProbeToTracker").ok()) << "before the first sample";
  EXPECT_FALSE(history.PosesAt(1.01).at("ProbeToTracker").ok()) << "after the last sample";
  history.Add(Sample("ProbeToTracker", 1.3, 0));
  EXPECT_FALSE(history.PosesAt(1.15).at("ProbeToTracker").ok()) << "0.15 s from both samples";
  EXPECT_FALSE(history.PosesAt(1.25).at("ProbeToTracker").ok()) << "0.25 s from the earlier";
  history.Add(Sample("ProbeToTracker", 1.35, 0, TransformStatus::kInvalid));
  EXPECT_FALSE(history.PosesAt(1.32).at("ProbeToTracker").ok()) << "bracket holds a not-seen sample";
}

TEST(PoseHistoryTest, SettledOnlyWhenEveryToolHasPassedTheTime) {
  PoseHistory history(0.1, {"ProbeToTracker"});
  EXPECT_FALSE(history.Settled(1.0));
  history.Add(Sample("ProbeToTracker", 1.0, 0));
  EXPECT_TRUE(history.Settled(1.0));
  history.Add(Sample("StylusToTracker", 0.9, 0));  // a second tool, behind
  EXPECT_FALSE(history.Settled(1.0));
  history.Add(Sample("StylusToTracker", 1.1, 0));
  EXPECT_TRUE(history.Settled(1.0));
  EXPECT_EQ(history.tools(), (std::vector<std::string>{"ProbeToTracker", "StylusToTracker"}));
}

TEST(PoseHistoryTest, LateSamplesAreInsertedInTimeOrder) {
  PoseHistory history(0.1, {"ProbeToTracker"});
  history.Add(Sample("ProbeToTracker", 1.0, 0));
  history.Add(Sample("ProbeToTracker", 1.1, 10));
  history.Add(Sample("ProbeToTracker", 1.05, 100));  // arrives late
  EXPECT_NEAR(history.PosesAt(1.075).at("ProbeToTracker").matrix(0, 3), 55.0, 1e-9);
  EXPECT_NEAR(history.Latest("ProbeToTracker")->timestamp, 1.1, 0);
}

TEST(PoseHistoryTest, ForgettingKeepsWhatLaterFramesNeed) {
  PoseHistory history(0.1, {"ProbeToTracker"});
  for (int i = 0; i < 100; ++i) history.Add(Sample("ProbeToTracker", i * 0.01, i));
  history.ForgetBefore(0.505);
  // 0.50 is kept (the last sample at or before 0.505), so 0.505 still interpolates.
  EXPECT_NEAR(history.PosesAt(0.505).at("ProbeToTracker").matrix(0, 3), 50.5, 1e-9);
  EXPECT_FALSE(history.PosesAt(0.45).at("ProbeToTracker").ok());
}

TEST(PoseHistoryTest, RotationIsSlerpedNotAveraged) {
  PoseHistory history(1.0, {"ProbeToTracker"});
  ToolPose a = Sample("ProbeToTracker", 0, 0), b = Sample("ProbeToTracker", 1, 0);
  b.matrix.topLeftCorner<3, 3>() = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  history.Add(a);
  history.Add(b);
  const Eigen::Matrix3d half = history.PosesAt(0.5).at("ProbeToTracker").matrix.topLeftCorner<3, 3>();
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_MATRIX_NEAR(half, expected, 1e-12);
}

}  // namespace
}  // namespace uscal
