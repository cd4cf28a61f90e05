// The poses of a tracked tool from a sequence or a poses CSV (core/io/tool_poses.h).
#include "core/io/tool_poses.h"

#include <gtest/gtest.h>

#include "app/demo/studio_demo_files.h"
#include "core/io/text_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

std::string PosesCsv(const std::vector<Eigen::Matrix4d>& poses) {
  std::string text;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) text += "ToolToTracker_" + std::to_string(r) + std::to_string(c) + ",";
  }
  text.back() = '\n';
  for (const Eigen::Matrix4d& m : poses) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) text += FormatShortest(m(r, c)) + (r == 2 && c == 3 ? "\n" : ",");
    }
  }
  return text;
}

TEST(ToolPosesTest, SequenceAndCsvGiveTheSamePoses) {
  const std::string dir = testing::TempDir("ToolPosesTest");
  const SimulationTruth truth = WritePivotDemoSequence(dir + "/pivot.igs.mha", 4);
  const std::vector<Eigen::Matrix4d> from_sequence = ReadToolPoses(dir + "/pivot.igs.mha", "Stylus");
  // Every OK pose of the recording, each near the true (noise-free) one.
  ASSERT_EQ(from_sequence.size(), truth.true_tracker_from_stylus.size() - truth.dropout_frames.size());
  ASSERT_GE(from_sequence.size(), 30u);
  WriteFileAtomically(dir + "/poses.csv", PosesCsv(from_sequence));
  const std::vector<Eigen::Matrix4d> from_csv = ReadToolPoses(dir + "/poses.csv", "ignored");
  ASSERT_EQ(from_csv.size(), from_sequence.size());
  for (size_t i = 0; i < from_csv.size(); ++i) {
    EXPECT_MATRIX_NEAR(from_csv[i], from_sequence[i], 1e-9);
  }
}

TEST(ToolPosesTest, AToolTheSequenceDoesNotHaveIsOneLineNamingFileAndTool) {
  const std::string dir = testing::TempDir("ToolPosesMissingTool");
  WritePivotDemoSequence(dir + "/pivot.igs.mha", 1);
  try {
    ReadToolPoses(dir + "/pivot.igs.mha", "Needle");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pivot.igs.mha"), std::string::npos) << what;
    EXPECT_NE(what.find("NeedleToTrackerTransform"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_THROW(ReadToolPoses(dir + "/absent.igs.mha", "Stylus"), InputError);
}

}  // namespace
}  // namespace uscal
