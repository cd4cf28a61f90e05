// The CLI itself (cli.md): `uscal info`, `uscal convert`, `uscal bench io` run as a user runs
// them, checking exit codes (0, 2) and the one-line message on bad files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/io/calibration_file.h"
#include "core/io/igstk_xml.h"
#include "core/io/lines_csv.h"
#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

testing::CliRun RunUscal(const std::string& arguments) {
  return testing::RunUscal(testing::TempDir("UscalCliRun"), arguments);
}

void ExpectOneLineError(const testing::CliRun& result, const std::string& words) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  ASSERT_FALSE(result.err.empty());
  EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << "not one line: " << result.err;
  EXPECT_NE(result.err.find(words), std::string::npos) << result.err;
}

TEST(UscalCliTest, InfoOnTheWaterTankRecording) {
  USCAL_REQUIRE_SHARED_DATA(path, "WaterTankBottomTranslationCombined.igs.mha");
  const testing::CliRun result = RunUscal("info " + path);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* line : {"frames: 201\n", "image size: 820 x 616\n", "pixel type: MET_UCHAR",
                           "orientation: MFA\n", "transforms: 3\n",
                           "  ProbeToTracker (tracker_from_probe): ",
                           "  ReferenceToTracker (tracker_from_reference): ",
                           "  StylusToTracker (tracker_from_stylus): ", "rate: "}) {
    EXPECT_NE(result.out.find(line), std::string::npos) << line << "\n" << result.out;
  }
  // The counts of each transform add up to the frames.
  const TrackedSequence sequence = ReadSequenceMetafile(path);
  for (const auto& [name, ours] : {std::pair<std::string, std::string>{"ProbeToTracker", "tracker_from_probe"},
                                   {"ReferenceToTracker", "tracker_from_reference"},
                                   {"StylusToTracker", "tracker_from_stylus"}}) {
    int ok = 0;
    for (const TrackedFrame& frame : sequence.frames) ok += frame.transforms.at(name).ok() ? 1 : 0;
    const std::string line = "  " + name + " (" + ours + "): " + std::to_string(ok) + " OK, " +
                             std::to_string(201 - ok) + " INVALID\n";
    EXPECT_NE(result.out.find(line), std::string::npos) << line << result.out;
  }
}

TEST(UscalCliTest, InfoOnBadFilesIsExitTwoWithOneLine) {
  const std::string dir = testing::TempDir("UscalCliInfoBad");
  const std::string good = dir + "/good.igs.mha";
  WriteSequenceMetafile(testing::MakeTestSequence(16, 8, 4, 1), good);
  const std::string content = ReadWholeFile(good);
  const std::string truncated = dir + "/truncated.igs.mha";
  testing::WriteBytes(truncated, content.substr(0, content.size() - 20));
  ExpectOneLineError(RunUscal("info " + truncated), truncated);
  ExpectOneLineError(RunUscal("info " + dir + "/absent.igs.mha"), "cannot open file");
  const std::string text = dir + "/notes.doc";
  testing::WriteBytes(text, "hello");
  ExpectOneLineError(RunUscal("info " + text), "unknown kind of file");
  // .txt is an ITK transform (3D Slicer reads and writes them).
  testing::WriteBytes(dir + "/notes.txt", "hello");
  ExpectOneLineError(RunUscal("info " + dir + "/notes.txt"), "not an ITK transform file");
  const std::string csv = dir + "/bad.csv";
  testing::WriteBytes(csv, "u,v\n1,2\n");
  ExpectOneLineError(RunUscal("info " + csv), "missing columns ProbeToTracker_00");
  ExpectOneLineError(RunUscal("info"), "FILE is required");
  EXPECT_EQ(RunUscal("info " + good).exit_code, 0);
}

TEST(UscalCliTest, InfoOnCsvAndXmlFiles) {
  const std::string dir = testing::TempDir("UscalCliInfoOthers");
  TrackedPoints points(3);
  points[0].label = "x";
  points[1].frame = 4;
  WritePointsCsv(points, dir + "/p.csv");
  testing::CliRun result = RunUscal("info " + dir + "/p.csv");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("points: 3\n"), std::string::npos) << result.out;

  LineRecords lines(2);
  lines[0].accepted = lines[0].has_line = true;
  lines[1].reason = "no_edges";
  WriteLinesCsv(lines, dir + "/l.csv");
  result = RunUscal("info " + dir + "/l.csv");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("accepted: 1\nrejected: 1, no_edges 1\n"), std::string::npos) << result.out;

  CalibrationParameters p;
  p.sx = 0.1;
  p.sy = 0.2;
  p.x = 5;
  WriteCalibrationXml(ProbeFromImage::FromParameters(p), 0.5, "cli test", dir + "/cal.xml");
  result = RunUscal("info " + dir + "/cal.xml");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("scales: sx 0.1 mm/pixel, sy 0.2 mm/pixel"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("estimation error: 0.5 mm"), std::string::npos) << result.out;
}

TEST(UscalCliTest, ConvertBetweenAllThreeFormatsKeepsTheCalibration) {
  const std::string dir = testing::TempDir("UscalCliConvert");
  CalibrationParameters p;
  p.sx = 0.11;
  p.sy = 0.13;
  p.x = -7;
  p.y = 12;
  p.z = 3;
  p.angles.alpha = 0.4;
  p.angles.beta = 0.1;
  p.angles.gamma = -2.0;
  const ProbeFromImage original = ProbeFromImage::FromParameters(p);
  WriteCalibrationXml(original, 0.42, "convert test", dir + "/cal.xml");
  ASSERT_EQ(RunUscal("convert " + dir + "/cal.xml --to plus --out " + dir + "/cal_plus.xml").exit_code, 0);
  ASSERT_EQ(RunUscal("convert " + dir + "/cal_plus.xml --to tfm --out " + dir + "/cal.tfm").exit_code, 0);
  ASSERT_EQ(RunUscal("convert " + dir + "/cal.tfm --to igstk --out " + dir + "/back.xml").exit_code, 0);
  EXPECT_MATRIX_NEAR(ReadCalibrationFile(dir + "/cal_plus.xml").probe_from_image, original.Affine(), 1e-10);
  EXPECT_EQ(ReadCalibrationFile(dir + "/cal_plus.xml").error_mm, 0.42);
  EXPECT_MATRIX_NEAR(ReadCalibrationFile(dir + "/back.xml").probe_from_image, original.Affine(), 1e-9);
  // The IGSTK date survives into PLUS's format.
  const std::string igstk_date = ReadPrecomputedTransformXml(dir + "/cal.xml").computation_date;
  const std::tm date = *ParseIgstkDate(igstk_date);
  EXPECT_NE(ReadWholeFile(dir + "/cal_plus.xml").find("Date=\"" + PlusDate(date) + "\""), std::string::npos);

  ExpectOneLineError(RunUscal("convert " + dir + "/cal.xml --to pdf --out " + dir + "/x"), "--to");
  ExpectOneLineError(RunUscal("convert " + dir + "/absent.xml --to plus --out " + dir + "/x.xml"), "cannot open");
  EXPECT_FALSE(std::ifstream(dir + "/x.xml").good());
}

TEST(UscalCliTest, BenchIoPrintsBothFiguresInOneRun) {
  const std::string path = testing::TempDir("UscalCliBenchIo") + "/s.igs.mha";
  WriteSequenceMetafile(testing::MakeTestSequence(64, 48, 10, 2), path);
  const testing::CliRun result = RunUscal("bench io " + path + " --repeats 1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* key : {"load_s: ", "inflate_s: ", "load_over_inflate: "}) {
    EXPECT_NE(result.out.find(std::string("\n") + key), std::string::npos) << key << result.out;
  }
  SequenceWriteOptions raw;
  raw.compress = false;
  WriteSequenceMetafile(testing::MakeTestSequence(8, 8, 2, 2), path, raw);
  ExpectOneLineError(RunUscal("bench io " + path), "not compressed");
}

}  // namespace
}  // namespace uscal
