// The CLI with PLUS's matrices and 3D Slicer's transform files: `evaluate precision` and
// `convert` accept PLUS's calibrations with one warning line, `info` says so, and `convert`
// writes .tfm and .h5 in both Slicer scenes.
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/calibration_file.h"
#include "core/io/igstk_xml.h"
#include "core/io/slicer_transform_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

testing::CliRun RunUscal(const std::string& arguments) {
  return testing::RunUscal(testing::TempDir("UscalCliSlicerRun"), arguments);
}

int CountOf(const std::string& text, const std::string& words) {
  int count = 0;
  for (size_t at = text.find(words); at != std::string::npos; at = text.find(words, at + 1))
    ++count;
  return count;
}

// The Image -> Probe of PLUS's device-set example (docs/formats.md 1.3).
std::string WriteFormatsExample(const std::string& dir) {
  const std::string path = dir + "/PlusDeviceSet_formats_1_3.xml";
  testing::WriteBytes(path,
                      "<PlusConfiguration><CoordinateDefinitions>\n"
                      "<Transform From=\"Image\" To=\"Probe\"\n"
                      "  Matrix=\"-0.000538836 0.0744513 0.00095356 11.225\n"
                      "          -0.0803396 -8.23381e-005 0.00160118 48.4359\n"
                      "          0.00166894 -0.000915702 0.0773854 -0.302106\n"
                      "          0 0 0 1\"\n"
                      "  Error=\"0.571604\" Date=\"010214_115636\" />\n"
                      "</CoordinateDefinitions></PlusConfiguration>\n");
  return path;
}

TEST(UscalCliSlicerTest, EvaluatePrecisionAcceptsPlusCalibrationsWithOneWarningEach) {
  USCAL_REQUIRE_SHARED_DATA(results, "FreehandCalibration3NWires_fCal2.0.results.xml");
  const std::string example = WriteFormatsExample(testing::TempDir("UscalCliPlusPrecision"));
  const testing::CliRun run =
      RunUscal("evaluate precision " + results + " " + example + " --image-size 820,616");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(CountOf(run.err, "\n"), 2) << run.err;
  for (const std::string& path : {results, example}) {
    EXPECT_EQ(CountOf(run.err, "warning: " + path +
                                   ": probe_from_image straightened to [R diag(sx, sy, 1) | t]: "
                                   "image axes "),
              1)
        << run.err;
  }
  EXPECT_NE(run.err.find("third column of length 0.077"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("pixels of a 820 x 616 image move at most"), std::string::npos) << run.err;
}

TEST(UscalCliSlicerTest, InfoAndConvertOnPlusResults) {
  USCAL_REQUIRE_SHARED_DATA(results, "FreehandCalibration3NWires_fCal2.0.results.xml");
  testing::CliRun info = RunUscal("info " + results);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("format: PLUS fCal results (<CalibrationResults> Image -> Probe)"),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("error: 0.539932 mm"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("warning: " + results + ": probe_from_image straightened"),
            std::string::npos)
      << info.out;
  const std::string dir = testing::TempDir("UscalCliPlusResultsConvert");
  const testing::CliRun convert =
      RunUscal("convert " + results + " --to igstk --out " + dir + "/cal.xml");
  ASSERT_EQ(convert.exit_code, 0) << convert.err;
  EXPECT_EQ(CountOf(convert.err, "\n"), 1) << convert.err;
  // What was written is straight: read back without a warning.
  const CalibrationRecord back = ReadCalibrationFile(dir + "/cal.xml");
  EXPECT_FALSE(back.straightening.has_value());
  EXPECT_MATRIX_NEAR(back.probe_from_image, ReadCalibrationFile(results).probe_from_image, 1e-9);
}

TEST(UscalCliSlicerTest, ConvertWritesTfmAndH5InBothScenes) {
  const std::string dir = testing::TempDir("UscalCliSlicerConvert");
  CalibrationParameters p;
  p.sx = 0.08;
  p.sy = 0.075;
  p.x = 11;
  p.y = 48;
  p.angles.alpha = 1.2;
  p.angles.gamma = -0.3;
  const ProbeFromImage original = ProbeFromImage::FromParameters(p);
  WriteCalibrationXml(original, 0.4, "slicer test", dir + "/cal.xml");
  for (const char* scene : {"plus", "ras"}) {
    for (const char* format : {"tfm", "h5"}) {
      const std::string out = dir + "/cal_" + scene + "." + format;
      const testing::CliRun run = RunUscal("convert " + dir + "/cal.xml --to " + format +
                                           " --slicer-scene " + scene + " --out " + out);
      ASSERT_EQ(run.exit_code, 0) << run.err;
      EXPECT_NE(run.out.find(std::string("slicer scene ") + scene), std::string::npos) << run.out;
      const SlicerTransformFile read = ReadSlicerTransformFile(out);
      EXPECT_EQ(SlicerSceneName(read.scene), std::string(scene));
      // The IGSTK file keeps 10 decimals.
      EXPECT_MATRIX_NEAR(read.probe_from_image, original.Affine(), 1e-9);
      const testing::CliRun info = RunUscal("info " + out);
      ASSERT_EQ(info.exit_code, 0) << info.err;
      EXPECT_NE(
          info.out.find(std::string("slicer scene: ") + scene + " (uscal's marker in the file)"),
          std::string::npos)
          << info.out;
    }
  }
  // The plus default: the node's to-parent matrix C F^-1 C is P itself.
  ASSERT_EQ(
      RunUscal("convert " + dir + "/cal.xml --to tfm --out " + dir + "/default.tfm").exit_code, 0);
  const SlicerTransformFile plus = ReadSlicerTransformFile(dir + "/default.tfm");
  EXPECT_EQ(plus.scene, SlicerScene::kPlus);
  EXPECT_MATRIX_NEAR(SlicerNodeToParent(plus.resampling, "t"), original.Affine(), 1e-9);
  // A mismatched extension or scene is one line, no file.
  const testing::CliRun bad =
      RunUscal("convert " + dir + "/cal.xml --to h5 --out " + dir + "/x.tfm");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("must end in .h5"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::ifstream(dir + "/x.tfm").good());
  EXPECT_EQ(
      RunUscal("convert " + dir + "/cal.xml --to tfm --slicer-scene lps --out " + dir + "/y.tfm")
          .exit_code,
      2);
}

}  // namespace
}  // namespace uscal
