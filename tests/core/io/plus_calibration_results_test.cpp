#include "core/io/plus_calibration_results.h"

#include <gtest/gtest.h>

#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

constexpr const char* kResults = "FreehandCalibration3NWires_fCal2.0.results.xml";
constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";

// A results document of one validation frame with two dots and its poses, one failed
// calibration frame; `matrix` and `position` are spliced in to break it.
std::string SmallResults(const std::string& matrix = "1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1",
                         const std::string& position = "10.5 20.25 0") {
  return "<ProbeCalibrationResult version=\"2.0\">\n"
         "<CalibrationResults><Transform From=\"Image\" To=\"Probe\" Matrix=\"" +
         matrix +
         "\"/></CalibrationResults>\n"
         "<ErrorReport>\n"
         "<ReprojectionError3DStatistics ValidationMeanMm=\"0.5\" ValidationStdDevMm=\"0.2\""
         " CalibrationMeanMm=\"0.4\" CalibrationStdDevMm=\"0.1\"/>\n"
         "<ValidationData><Frame Index=\"3\" SegmentationStatus=\"OK\"><SegmentedPoints>\n"
         "<Point WireName=\"a\" Position=\"" +
         position +
         "\"/>\n"
         "<Point WireName=\"b\" Position=\"30 40 0\"/></SegmentedPoints>\n"
         "<TrackedFrame Timestamp=\"12.5\">\n"
         "<CustomFrameField Name=\"ProbeToTrackerTransform\" Value=\"1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 "
         "1\"/>\n"
         "<CustomFrameField Name=\"ReferenceToTrackerTransform\" Value=\"1 0 0 1 0 1 0 1 0 0 1 1 0 "
         "0 0 1\"/>\n"
         "<CustomFrameField Name=\"ReferenceToTrackerTransformStatus\" Value=\"OK\"/>\n"
         "</TrackedFrame></Frame></ValidationData>\n"
         "<CalibrationData><Frame Index=\"0\" SegmentationStatus=\"Failed\"/></CalibrationData>\n"
         "</ErrorReport></ProbeCalibrationResult>\n";
}

TEST(PlusCalibrationResultsTest, ReadsFramesDotsPosesAndStatistics) {
  const PlusCalibrationResults results = ParsePlusCalibrationResults(SmallResults(), "mem.xml");
  EXPECT_EQ(results.probe_from_image(1, 3), 2);
  EXPECT_EQ(results.validation_mean_mm, 0.5);
  EXPECT_EQ(results.calibration_std_mm, 0.1);
  ASSERT_EQ(results.validation_frames.size(), 1u);
  ASSERT_EQ(results.calibration_frames.size(), 1u);
  EXPECT_FALSE(results.calibration_frames[0].segmented());
  const PlusResultsFrame& frame = results.validation_frames[0];
  EXPECT_EQ(frame.index, 3);
  EXPECT_EQ(frame.timestamp, 12.5);
  ASSERT_EQ(frame.dots.size(), 2u);
  EXPECT_EQ(frame.dots[0].wire, "a");
  EXPECT_EQ(frame.dots[0].pixel, Eigen::Vector2d(10.5, 20.25));
  ASSERT_TRUE(frame.tracker_from_probe && frame.tracker_from_reference);

  Eigen::Matrix4d reference_from_phantom = Eigen::Matrix4d::Identity();
  reference_from_phantom(0, 3) = 100;
  const TrackedPoints points = PlusResultsPoints(results.validation_frames, reference_from_phantom);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].label, "b");
  EXPECT_EQ(points[1].frame, 3);
  EXPECT_EQ(points[1].tracker_from_probe(2, 3), 7);
  ASSERT_TRUE(points[1].tracker_from_phantom);
  EXPECT_EQ((*points[1].tracker_from_phantom)(0, 3), 101);
  EXPECT_FALSE(PlusResultsPoints(results.validation_frames, std::nullopt)[0].tracker_from_phantom);
}

TEST(PlusCalibrationResultsTest, RefusesBrokenFilesInOneLine) {
  const std::string dir = testing::TempDir("PlusCalibrationResultsBroken");
  const auto expect_refused = [&](const std::string& text, const std::string& words) {
    const std::string path = dir + "/broken.xml";
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadPlusCalibrationResults(path); }, path, words);
  };
  expect_refused(SmallResults().substr(0, 300), "not well-formed");
  expect_refused("<PlusConfiguration/>", "ProbeCalibrationResult");
  expect_refused(SmallResults("1 0 0"), "Matrix: expected 16 numbers");
  expect_refused(SmallResults("1 0 0 x 0 1 0 2 0 0 1 3 0 0 0 1"), "'x' is not a number");
  expect_refused(SmallResults("1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1", "10 20"), "Position: expected 3");
  expect_refused(SmallResults("1 0 0 1 0 1 0 2 0 0 1 3 0 0 0 1", "10 nan 0"),
                 "'nan' is not a number");
  std::string no_index = SmallResults();
  no_index.replace(no_index.find("Index=\"3\""), 9, "Index=\"-1\"");
  expect_refused(no_index, "not a frame index");
  std::string no_wire = SmallResults();
  no_wire.replace(no_wire.find("WireName=\"a\""), 12, "WireName=\"\"");
  expect_refused(no_wire, "WireName: missing");
}

// PLUS's own results on the fCal 2.0 pair: 184 of 190 calibration frames and 103 of 103
// validation frames segmented, nine labelled dots each.
TEST(PlusCalibrationResultsTest, ReadsTheSharedFcalResults) {
  USCAL_REQUIRE_SHARED_DATA(path, kResults);
  const PlusCalibrationResults results = ReadPlusCalibrationResults(path);
  EXPECT_EQ(results.calibration_frames.size(), 190u);
  EXPECT_EQ(results.validation_frames.size(), 103u);
  EXPECT_EQ(CountSegmentedFrames(results.calibration_frames), 184);
  EXPECT_EQ(CountSegmentedFrames(results.validation_frames), 103);
  EXPECT_EQ(results.calibration_frames[98].status, "Failed");
  EXPECT_EQ(results.validation_mean_mm, 0.539932);
  EXPECT_EQ(results.validation_std_mm, 0.223536);
  EXPECT_EQ(results.probe_from_image(1, 3), 48.4162);
  EXPECT_EQ(results.probe_from_image(0, 1), 0.0744587);
  ASSERT_EQ(results.wire_errors_2d.size(), 9u);
  EXPECT_EQ(results.wire_errors_2d[0].wire, "7:G1_g1");
  const PlusResultsFrame& first = results.calibration_frames[0];
  ASSERT_EQ(first.dots.size(), 9u);
  EXPECT_EQ(first.dots[1].wire, "8:L1_h1");
  EXPECT_EQ(first.dots[1].pixel, Eigen::Vector2d(498.569, 187.81));
  ASSERT_TRUE(first.tracker_from_probe);
  EXPECT_EQ((*first.tracker_from_probe)(0, 3), 284.342);

  const std::string config = testing::SharedDataPath(kConfig);
  ASSERT_FALSE(config.empty());
  const Eigen::Matrix4d reference_from_phantom =
      ReadPlusTransformXml(config, "Phantom", "Reference").matrix;
  const TrackedPoints calibration =
      PlusResultsPoints(results.calibration_frames, reference_from_phantom);
  EXPECT_EQ(calibration.size(), 184u * 9u);
  ASSERT_TRUE(calibration[0].tracker_from_phantom);
  EXPECT_EQ(PlusResultsPoints(results.validation_frames, std::nullopt).size(), 103u * 9u);
}

// uscal convert RESULTS.xml --to points: the CSV reads back as the same labelled rows.
TEST(PlusCalibrationResultsTest, ConvertWritesThePointsCsv) {
  USCAL_REQUIRE_SHARED_DATA(path, kResults);
  const std::string dir = testing::TempDir("PlusResultsConvert");
  const testing::CliRun run = testing::RunUscal(
      dir, "convert " + path + " --to points --recording validation --plus-config " +
               testing::SharedDataPath(kConfig) + " --out " + dir + "/val.csv");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("103 of 103 validation frames"), std::string::npos) << run.out;
  const TrackedPoints points = ReadPointsCsv(dir + "/val.csv");
  ASSERT_EQ(points.size(), 103u * 9u);
  EXPECT_EQ(points[0].label, "7:G1_g1");
  EXPECT_EQ(points[0].u, 605.737);
  EXPECT_TRUE(points[0].tracker_from_phantom);
}

}  // namespace
}  // namespace uscal
