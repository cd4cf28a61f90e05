#include "core/data/tracked_frame.h"

#include <gtest/gtest.h>

namespace uscal {
namespace {

TEST(TrackedFrameTest, PoseOnlyWhenPresentAndOk) {
  TrackedFrame frame;
  EXPECT_EQ(frame.FindTransform(kTrackerFromProbe), nullptr);
  EXPECT_FALSE(frame.Pose(kTrackerFromProbe));
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose(0, 3) = 5;
  frame.SetTransform(kTrackerFromProbe, pose);
  ASSERT_TRUE(frame.Pose(kTrackerFromProbe));
  EXPECT_EQ((*frame.Pose(kTrackerFromProbe))(0, 3), 5);
  EXPECT_EQ(frame.transforms.count("ProbeToTracker"), 1u);
  frame.SetTransform(kTrackerFromStylus, pose, TransformStatus::kInvalid);
  EXPECT_NE(frame.FindTransform(kTrackerFromStylus), nullptr);
  EXPECT_FALSE(frame.Pose(kTrackerFromStylus));
}

TEST(TrackedSequenceTest, TransformNamesInFirstSeenOrderAndImagesFlag) {
  TrackedSequence sequence;
  EXPECT_FALSE(sequence.has_images());
  sequence.width = 2;
  sequence.height = 2;
  EXPECT_TRUE(sequence.has_images());
  sequence.frames.resize(2);
  sequence.frames[0].SetTransform(kTrackerFromStylus, Eigen::Matrix4d::Identity());
  sequence.frames[1].SetTransform(kTrackerFromProbe, Eigen::Matrix4d::Identity());
  sequence.frames[1].SetTransform(kTrackerFromStylus, Eigen::Matrix4d::Identity());
  EXPECT_EQ(sequence.TransformNames(), (std::vector<std::string>{"StylusToTracker", "ProbeToTracker"}));
}

}  // namespace
}  // namespace uscal
