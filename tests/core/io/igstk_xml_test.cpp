#include "core/io/igstk_xml.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>

#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

// Yaniv 2011, Table 1, as printed.
const char kTable1[] =
    "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
    "\n"
    "<precomputed_transform>\n"
    "\n"
    "    <description>\n"
    "    US calibration - Crosswire Phantom\n"
    "    </description>\n"
    "\n"
    "    <computation_date>\n"
    "    2011 Jan 16 15:47:28\n"
    "    </computation_date>\n"
    "\n"
    "    <transformation estimation_error=\"0.4281934697\">\n"
    "    0.1538730166      -0.0058332995      0.0013026667      -92.1328221666\n"
    "    -0.0004171231      -0.0056774548      0.9993122957      -1.3737261672\n"
    "    -0.0058393730      -0.1533074177      -0.0370572362      -33.3226485357\n"
    "    </transformation>\n"
    "\n"
    "</precomputed_transform>\n";

PrecomputedTransform Table1Transform() {
  PrecomputedTransform transform;
  transform.description = "US calibration - Crosswire Phantom";
  transform.computation_date = "2011 Jan 16 15:47:28";
  transform.estimation_error = 0.4281934697;
  transform.affine << 0.1538730166, -0.0058332995, 0.0013026667, -92.1328221666,
      -0.0004171231, -0.0056774548, 0.9993122957, -1.3737261672,
      -0.0058393730, -0.1533074177, -0.0370572362, -33.3226485357;
  return transform;
}

TEST(IgstkXmlTest, WritesExactlyTheBytesOfTable1) {
  const std::string path = testing::TempDir("IgstkXmlTable1") + "/cal.xml";
  WritePrecomputedTransformXml(Table1Transform(), path);
  EXPECT_EQ(ReadWholeFile(path), kTable1);
}

TEST(IgstkXmlTest, ReadsTable1) {
  const PrecomputedTransform read = ParsePrecomputedTransformXml(kTable1, "table1.xml");
  EXPECT_EQ(read.kind, PrecomputedTransform::kAffine);
  EXPECT_EQ(read.description, "US calibration - Crosswire Phantom");
  EXPECT_EQ(read.computation_date, "2011 Jan 16 15:47:28");
  EXPECT_EQ(read.estimation_error, 0.4281934697);
  EXPECT_TRUE(read.affine == Table1Transform().affine);
}

TEST(IgstkXmlTest, AffineAndRigidRoundTripOverSeeds) {
  const std::string dir = testing::TempDir("IgstkXmlRoundTrip");
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> number(-100, 100);
  for (int trial = 0; trial < 20; ++trial) {
    PrecomputedTransform transform;
    transform.description = "trial <" + std::to_string(trial) + "> & \"quotes\" caf\xC3\xA9";
    transform.computation_date = IgstkDateNow();
    transform.estimation_error = std::abs(number(random));
    if (trial % 2 == 0) {
      transform.affine = Matrix34::NullaryExpr([&] { return number(random); });
    } else {
      transform.kind = PrecomputedTransform::kRigid;
      transform.rotation = Eigen::Quaterniond(Eigen::Vector4d::NullaryExpr([&] { return number(random); })).normalized();
      transform.translation = Eigen::Vector3d::NullaryExpr([&] { return number(random); });
    }
    const std::string path = dir + "/t.xml";
    WritePrecomputedTransformXml(transform, path);
    const PrecomputedTransform read = ReadPrecomputedTransformXml(path);
    EXPECT_EQ(read.description, transform.description);
    EXPECT_EQ(read.computation_date, transform.computation_date);
    EXPECT_NEAR(read.estimation_error, transform.estimation_error, 1e-10);
    EXPECT_EQ(read.kind, transform.kind);
    if (read.kind == PrecomputedTransform::kAffine) {
      EXPECT_MATRIX_NEAR(read.affine, transform.affine, 0.6e-10);
    } else {
      EXPECT_LT(read.rotation.angularDistance(transform.rotation), 1e-9);
      EXPECT_MATRIX_NEAR(read.translation, transform.translation, 0.6e-10);
      Matrix34 expected;
      expected << transform.rotation.toRotationMatrix(), transform.translation;
      EXPECT_MATRIX_NEAR(read.affine, expected, 1e-9);
    }
  }
}

TEST(IgstkXmlTest, ReaderIsAsLenientAsIgstkWhereIgstkIs) {
  // Case-insensitive names, any order, unknown elements, tabs and single-line numbers.
  const PrecomputedTransform read = ParsePrecomputedTransformXml(
      "<PRECOMPUTED_TRANSFORM><note>ignored</note>"
      "<Transformation ESTIMATION_ERROR=' 1.5 '>0 0 1 0 0.1 0.2 0.3</Transformation>"
      "<Computation_Date>today</Computation_Date><Description>d</Description>"
      "</PRECOMPUTED_TRANSFORM>",
      "mem.xml");
  EXPECT_EQ(read.kind, PrecomputedTransform::kRigid);
  EXPECT_EQ(read.estimation_error, 1.5);
  EXPECT_EQ(read.description, "d");
  EXPECT_DOUBLE_EQ(read.affine(0, 0), -1);  // qz = 1: 180 degrees about z
  EXPECT_DOUBLE_EQ(read.affine(2, 3), 0.3);
}

TEST(IgstkXmlTest, CalibrationConvenienceWritesTheAffineOfProbeFromImage) {
  const std::string path = testing::TempDir("IgstkXmlCalibration") + "/cal.xml";
  CalibrationParameters p;
  p.sx = 0.12;
  p.sy = 0.15;
  p.x = 10;
  p.y = -20;
  p.z = 30;
  p.angles.alpha = 0.3;
  p.angles.beta = -0.2;
  p.angles.gamma = 1.1;
  const ProbeFromImage probe_from_image = ProbeFromImage::FromParameters(p);
  WriteCalibrationXml(probe_from_image, 0.75, "unit test", path);
  const PrecomputedTransform read = ReadPrecomputedTransformXml(path);
  EXPECT_MATRIX_NEAR(read.affine, probe_from_image.Affine(), 0.6e-10);
  EXPECT_EQ(read.estimation_error, 0.75);
  EXPECT_EQ(read.computation_date.size(), std::string("2011 Jan 16 15:47:28").size());
}

TEST(IgstkXmlTest, EveryMalformedFileIsOneClearLine) {
  const std::string dir = testing::TempDir("IgstkXmlBad");
  const std::string path = dir + "/bad.xml";
  auto rejected = [&](const std::string& text, const std::string& words) {
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadPrecomputedTransformXml(path); }, path, words);
  };
  const std::string good = kTable1;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    return text.replace(text.find(from), from.size(), to);
  };
  rejected(good + "<precomputed_transform/>", "a second root element <precomputed_transform>");
  rejected(replaced("US calibration", "<b>US</b> calibration"), "<description> contains the nested element <b>");
  rejected(replaced("0.4281934697", "abc"), "estimation_error 'abc' is not a number");
  rejected(replaced(" estimation_error=\"0.4281934697\"", ""), "no estimation_error attribute");
  rejected(replaced("<description>\n    US calibration - Crosswire Phantom\n    </description>", ""),
           "missing element(s) <description>");
  rejected("<precomputed_transform/>", "missing element(s) <description>, <computation_date>, <transformation>");
  rejected(replaced("-92.1328221666", "-92.13x"), "'-92.13x' is not a number");
  rejected(replaced("-33.3226485357", "-33.3226485357 7"), "holds 13 numbers");
  rejected(replaced("-33.3226485357", ""), "holds 11 numbers");
  rejected(replaced("<computation_date>", "<description>x</description><computation_date>"), "<description> given twice");
  rejected("<precomputed_transform><description/><computation_date/>"
           "<transformation estimation_error='0'>0 0 0 2 0 0 0</transformation></precomputed_transform>",
           "squared norm 4, not within 0.1 of 1");
  rejected("<precomputed_transform><description/><computation_date/><transformation estimation_error='0'>" +
               std::string(41, ' ').replace(0, 41, "1 0 0 0 1 0 0 0 1 1 0 0 0 0 1 0 0 0 0 1 0") +
               "</transformation></precomputed_transform>",
           "perspective");
  rejected(good.substr(0, good.size() / 2), "not well-formed XML");
  rejected("<other/>", "root element is <other>");
  rejected("", "not well-formed XML");
  // Before: an all-zero matrix was read, and convert then blamed its output path.
  const std::string affine = "0.1538730166      -0.0058332995      0.0013026667      -92.1328221666\n"
                             "    -0.0004171231      -0.0056774548      0.9993122957      -1.3737261672\n"
                             "    -0.0058393730      -0.1533074177      -0.0370572362      -33.3226485357";
  ASSERT_NE(good.find(affine), std::string::npos);
  rejected(replaced(affine, "0 0 0 0 0 0 0 0 0 0 0 0"), "<transformation> affine: 3x3 block is singular (all zero)");
  rejected(replaced("-92.1328221666", "1e300"), "<transformation> affine: translation 1e+300 mm is beyond 10 m");
  rejected(replaced(affine, "0 0 0 1 1 2 2e4"), "<transformation> rigid tz: 20000 mm is beyond 10 m");
  // A failed write leaves nothing behind.
  PrecomputedTransform nan = Table1Transform();
  nan.affine(0, 0) = std::nan("");
  const std::string out = dir + "/out.xml";
  ExpectInputError([&] { WritePrecomputedTransformXml(nan, out); }, out, "not finite");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace uscal
