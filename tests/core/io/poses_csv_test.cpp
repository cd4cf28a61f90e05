// The pivot poses CSV: the 12 pose columns by name, and one clear line for bad input.
#include "core/io/poses_csv.h"

#include <gtest/gtest.h>

#include <string>

#include "core/util/errors.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

std::string Header() {
  std::string header = "note";
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) header += ",ToolToTracker_" + std::to_string(r) + std::to_string(c);
  }
  return header + "\n";
}

TEST(PosesCsvTest, ReadsEachRowAsATrackerFromToolPose) {
  const std::string path = testing::TempDir("PosesCsvRead") + "/poses.csv";
  testing::WriteBytes(path, Header() + "a,1,0,0,10,0,1,0,20,0,0,1,30\nb,0,-1,0,1,1,0,0,2,0,0,1,3\n");
  const std::vector<Eigen::Matrix4d> poses = ReadPosesCsv(path);
  ASSERT_EQ(poses.size(), 2u);
  Eigen::Matrix4d second = Eigen::Matrix4d::Identity();
  second.topRows<3>() << 0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3;
  const Eigen::Vector3d first_translation = poses[0].topRightCorner<3, 1>();
  EXPECT_MATRIX_NEAR(first_translation, Eigen::Vector3d(10, 20, 30), 0);
  EXPECT_MATRIX_NEAR(poses[1], second, 0);
}

TEST(PosesCsvTest, AMissingColumnOrABadCellIsOneLineNamingTheFile) {
  const std::string dir = testing::TempDir("PosesCsvBad");
  const std::string missing = dir + "/missing.csv";
  testing::WriteBytes(missing, "ToolToTracker_00,ToolToTracker_01\n1,0\n");
  const std::string bad = dir + "/bad.csv";
  testing::WriteBytes(bad, Header() + "a,1,0,0,x,0,1,0,20,0,0,1,30\n");
  for (const std::string& path : {missing, bad}) {
    try {
      ReadPosesCsv(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace uscal
