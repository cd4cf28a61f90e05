#include "core/io/plus_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <regex>
#include <vector>

#include "core/io/phantom_json.h"
#include "core/segmentation/wire_phantom_setup.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

// A small valid configuration: one N pattern, a landmark, segmentation, two transforms.
std::string SmallConfig() {
  return R"(<PlusConfiguration version="2.1">
  <DataCollection><DeviceSet Name="test set" /></DataCollection>
  <CoordinateDefinitions>
    <Transform From="Phantom" To="Reference"
      Matrix="0 -1 0 10  1 0 0 20  0 0 1 30  0 0 0 1" Error="0.5" Date="091112_152716"/>
    <Transform From="Image" To="TransducerOriginPixel" Matrix="1 0 0 -410 0 1 0 5 0 0 1 0 0 0 0 1"/>
  </CoordinateDefinitions>
  <Segmentation ApproximateSpacingMmPerPixel="0.1" MorphologicalOpeningCircleRadiusMm="0.3"
    MorphologicalOpeningBarSizeMm="2.5" ClipRectangleOrigin="10 20" ClipRectangleSize="300 200"
    ThresholdImagePercent="12" NumberOfMaximumFiducialPointCandidates="15"
    UseOriginalImageIntensityForDotIntensityScore="TRUE" />
  <PhantomDefinition>
    <Description Name="small" Type="Multi-N" Version="1.0" WiringVersion="1.1" Institution="here" />
    <Geometry>
      <Pattern Type="NWire">
        <Wire Name="1:A" EndPointFront="0 0 0" EndPointBack="0 40 0" />
        <Wire Name="2:B" EndPointFront="20 0 0" EndPointBack="5 40 0" />
        <Wire Name="3:C" EndPointFront="25 0 0" EndPointBack="25 40 0" />
      </Pattern>
      <Landmarks><Landmark Name="#1" Position="1 2 3" /></Landmarks>
    </Geometry>
  </PhantomDefinition>
</PlusConfiguration>
)";
}

// SmallConfig with the first occurrence of `from` replaced by `to`.
std::string Broken(const std::string& from, const std::string& to) {
  std::string text = SmallConfig();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void ExpectRefused(const std::string& text, const std::string& expected_words) {
  ExpectInputError([&] { ParsePlusConfiguration(text, "cfg.xml"); }, "cfg.xml", expected_words);
}

TEST(PlusConfigTest, ReadsASmallConfiguration) {
  const PlusConfiguration config = ParsePlusConfiguration(SmallConfig(), "cfg.xml");
  EXPECT_EQ(config.device_set_name, "test set");
  ASSERT_TRUE(config.phantom);
  EXPECT_EQ(config.phantom->name, "small");
  ASSERT_EQ(config.phantom->wires.size(), 3u);
  EXPECT_EQ(config.phantom->wires[1].name, "2:B");
  EXPECT_EQ(config.phantom->wires[1].to, Eigen::Vector3d(5, 40, 0));
  ASSERT_EQ(config.phantom->patterns.size(), 1u);
  EXPECT_EQ(config.phantom->patterns[0].wires, (std::array<int, 3>{0, 1, 2}));
  ASSERT_EQ(config.phantom->landmarks.size(), 1u);
  EXPECT_EQ(config.phantom->landmarks[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(config.phantom_description.wiring_version, "1.1");
  ASSERT_TRUE(config.segmentation);
  EXPECT_EQ(config.segmentation->approximate_spacing_mm_per_pixel, 0.1);
  EXPECT_EQ(config.segmentation->clip_rectangle_origin, Eigen::Vector2i(10, 20));
  EXPECT_EQ(config.segmentation->clip_rectangle_size, Eigen::Vector2i(300, 200));
  EXPECT_EQ(config.segmentation->number_of_maximum_fiducial_point_candidates, 15);
  EXPECT_TRUE(config.segmentation->use_original_image_intensity_for_dot_intensity_score);
  EXPECT_EQ(config.segmentation->max_line_shift_mm, 10);  // PLUS's default: not in the file
  ASSERT_EQ(config.transforms.size(), 2u);
  Eigen::Matrix4d reference_from_phantom;
  reference_from_phantom << 0, -1, 0, 10, 1, 0, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1;
  EXPECT_EQ(config.ReferenceFromPhantom(), reference_from_phantom);
  EXPECT_EQ(config.FindTransform("Phantom", "Reference")->error_mm, 0.5);
  EXPECT_EQ(config.FindTransform("Phantom", "Reference")->date, "091112_152716");
  EXPECT_FALSE(config.ProbeFromImage());
  EXPECT_FALSE(config.StylusFromTip());
}

TEST(PlusConfigTest, RefusesMalformedPartsInOneLineNamingElementAndAttribute) {
  ExpectRefused("<PlusConfiguration><Segmentation", "not well-formed XML");
  ExpectRefused("<DeviceSet/>", "not <PlusConfiguration>");
  ExpectRefused(Broken(R"( EndPointBack="0 40 0")", ""),
                "<Wire Name=\"1:A\"> EndPointBack: missing");
  ExpectRefused(Broken(R"(EndPointFront="20 0 0")", R"(EndPointFront="20 0")"),
                "<Wire Name=\"2:B\"> EndPointFront: expected 3 numbers, found 2");
  ExpectRefused(Broken(R"(EndPointFront="25 0 0")", R"(EndPointFront="25 x 0")"),
                "<Wire Name=\"3:C\"> EndPointFront: 'x' is not a number");
  ExpectRefused(Broken(R"(<Wire Name="3:C" EndPointFront="25 0 0" EndPointBack="25 40 0" />)", ""),
                "<Pattern Type=\"NWire\">: has 2 <Wire> elements (an N has 3)");
  ExpectRefused(Broken(R"(Name="3:C")", R"(Name="1:A")"),
                "<Wire Name=\"1:A\"> Name: wire name given twice");
  ExpectRefused(Broken(R"(<Wire Name="1:A")", R"(<Wire Name="")"),
                "<Wire Name=\"\"> Name: missing or empty");
  ExpectRefused(
      Broken(R"(<Pattern Type="NWire">)", R"(<Pattern Type="CoplanarParallelWires">)"),
      "<Pattern Type=\"CoplanarParallelWires\"> Type: 'CoplanarParallelWires' is not supported");
  ExpectRefused(Broken(R"(EndPointBack="25 40 0")", R"(EndPointBack="25 40 3")"),
                "not an N pattern: the outer wires '1:A' and '3:C' are not parallel");
  ExpectRefused(Broken(R"(EndPointBack="5 40 0")", R"(EndPointBack="5 40 2")"),
                "are not in one plane");
  ExpectRefused(Broken(R"(EndPointBack="5 40 0")", R"(EndPointBack="20 40 0")"),
                "must be diagonal");
  ExpectRefused(Broken(R"(EndPointBack="0 40 0")", R"(EndPointBack="0 0 0")"),
                "equals EndPointFront");
  ExpectRefused(Broken(R"(Type="Multi-N")", R"(Type="CIRS")"),
                "<Description Name=\"small\" Type=\"CIRS\"> Type");
  ExpectRefused(Broken("0 -1 0 10  1 0", "0 -1 0 ten  1 0"),
                "<Transform From=\"Phantom\" To=\"Reference\"> Matrix: 'ten' is not a number");
  ExpectRefused(Broken("0 0 1 30  0 0 0 1", "0 0 1 30  0 0 0"),
                "Matrix: expected 16 numbers, found 15");
  ExpectRefused(Broken("0 0 1 30  0 0 0 1", "0 0 1 30  0 0 1 1"),
                "Matrix: the last row must be 0 0 0 1");
  ExpectRefused(Broken("0 -1 0 10  1 0 0 20", "0 -2 0 10  1 0 0 20"),
                "Matrix: is not a rigid transform");
  ExpectRefused(Broken(R"(Error="0.5")", R"(Error="small")"), "Error: 'small' is not a number");
  ExpectRefused(
      Broken(R"(From="Image" To="TransducerOriginPixel")", R"(From="Phantom" To="Reference")"),
      "<Transform From=\"Phantom\" To=\"Reference\">: given twice");
  ExpectRefused(Broken(R"(From="Image" )", ""),
                "<Transform To=\"TransducerOriginPixel\"> From: missing");
  ExpectRefused(
      Broken(R"(ApproximateSpacingMmPerPixel="0.1")", R"(ApproximateSpacingMmPerPixel="-0.1")"),
      "<Segmentation> ApproximateSpacingMmPerPixel: must be a positive number");
  ExpectRefused(Broken(R"(ThresholdImagePercent="12")", R"(ThresholdImagePercent="120")"),
                "ThresholdImagePercent: must be from 0 to 100");
  ExpectRefused(Broken(R"(ClipRectangleOrigin="10 20")", R"(ClipRectangleOrigin="10.5 20")"),
                "ClipRectangleOrigin: expected two whole numbers");
  ExpectRefused(Broken(R"(ClipRectangleSize="300 200")", ""), "ClipRectangleSize: missing");
  ExpectRefused(Broken(R"(="TRUE")", R"(="maybe")"), "'maybe' is neither TRUE nor FALSE");
  ExpectRefused(Broken(R"(Candidates="15")", R"(Candidates="2")"),
                "must be a whole number from 3 to 1000");
  ExpectRefused(Broken(R"(Position="1 2 3")", R"(Position="1 2")"),
                "<Landmark Name=\"#1\"> Position");
}

TEST(PlusConfigTest, MessagesGiveTheLineOfTheElement) {
  try {
    ParsePlusConfiguration(Broken(R"(EndPointFront="20 0 0")", R"(EndPointFront="20 0")"),
                           "cfg.xml");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("cfg.xml:17: <Wire Name=\"2:B\">", 0), 0u)
        << error.what();
  }
}

TEST(PlusConfigTest, PhantomDefinitionReaderTakesTheConfiguration) {
  const PhantomDefinition phantom = ParsePhantomDefinition(SmallConfig(), "cfg.xml");
  EXPECT_EQ(phantom.wires.size(), 3u);
  EXPECT_EQ(phantom.patterns.size(), 1u);
  ExpectInputError([] { ParsePhantomDefinition("<PlusConfiguration/>", "cfg.xml"); }, "cfg.xml",
                   "has no <PhantomDefinition>");
}

TEST(PlusConfigTest, PatternsAndLandmarksSurviveTheJson) {
  const PhantomDefinition phantom = ParsePhantomDefinition(SmallConfig(), "cfg.xml");
  const PhantomDefinition again =
      ParsePhantomDefinition(PhantomDefinitionText(phantom, "p.json"), "p.json");
  ASSERT_EQ(again.patterns.size(), 1u);
  EXPECT_EQ(again.patterns[0].wires, phantom.patterns[0].wires);
  ASSERT_EQ(again.landmarks.size(), 1u);
  EXPECT_EQ(again.landmarks[0].name, "#1");
  ExpectInputError(
      [] {
        ParsePhantomDefinition(R"({"name": "p", "wires": [{"name": "a", "from": [0,0,0],
      "to": [0,1,0]}], "patterns": [["a", "a", "b"]]})",
                               "p.json");
      },
      "p.json", "patterns[0][2]: no wire is named 'b'");
}

void ExpectSameConfiguration(const PlusConfiguration& a, const PlusConfiguration& b) {
  EXPECT_EQ(a.device_set_name, b.device_set_name);
  ASSERT_EQ(a.phantom.has_value(), b.phantom.has_value());
  if (a.phantom) {
    ASSERT_EQ(a.phantom->wires.size(), b.phantom->wires.size());
    for (size_t i = 0; i < a.phantom->wires.size(); ++i) {
      EXPECT_EQ(a.phantom->wires[i].name, b.phantom->wires[i].name);
      EXPECT_EQ(a.phantom->wires[i].from, b.phantom->wires[i].from);
      EXPECT_EQ(a.phantom->wires[i].to, b.phantom->wires[i].to);
    }
    ASSERT_EQ(a.phantom->patterns.size(), b.phantom->patterns.size());
    for (size_t i = 0; i < a.phantom->patterns.size(); ++i) {
      EXPECT_EQ(a.phantom->patterns[i].wires, b.phantom->patterns[i].wires);
    }
    ASSERT_EQ(a.phantom->landmarks.size(), b.phantom->landmarks.size());
    for (size_t i = 0; i < a.phantom->landmarks.size(); ++i) {
      EXPECT_EQ(a.phantom->landmarks[i].name, b.phantom->landmarks[i].name);
      EXPECT_EQ(a.phantom->landmarks[i].position, b.phantom->landmarks[i].position);
    }
  }
  EXPECT_EQ(a.segmentation.has_value(), b.segmentation.has_value());
  if (a.segmentation && b.segmentation) {
    EXPECT_TRUE(*a.segmentation == *b.segmentation);
  }
  ASSERT_EQ(a.transforms.size(), b.transforms.size());
  for (size_t i = 0; i < a.transforms.size(); ++i) {
    EXPECT_EQ(a.transforms[i].from, b.transforms[i].from);
    EXPECT_EQ(a.transforms[i].to, b.transforms[i].to);
    EXPECT_EQ(a.transforms[i].matrix, b.transforms[i].matrix);
    EXPECT_EQ(a.transforms[i].error_mm, b.transforms[i].error_mm);
    EXPECT_EQ(a.transforms[i].date, b.transforms[i].date);
  }
}

PlusTransformElement ProbeFromImageExample() {
  PlusTransformElement transform;
  transform.matrix << -0.000519165, 0.0744587, 0.000837223, 11.2137, -0.0803067, -6.68987e-05,
      0.00174527, 48.4162, 0.00181709, -0.000804192, 0.0773718, -0.398993, 0, 0, 0, 1;
  transform.matrix(0, 3) += 1.0 / 3;  // a number with all 17 digits
  transform.error_mm = 0.53;
  transform.date = "121826_120000";
  return transform;
}

TEST(PlusConfigTest, SettingImageToProbeReadsBackWithOnlyThatChanged) {
  const PlusConfiguration before = ParsePlusConfiguration(SmallConfig(), "cfg.xml");
  const PlusTransformElement transform = ProbeFromImageExample();
  const std::string written = PlusConfigurationWithTransform(SmallConfig(), "cfg.xml", transform);
  PlusConfiguration after = ParsePlusConfiguration(written, "new.xml");
  ASSERT_TRUE(after.ProbeFromImage());
  EXPECT_EQ(*after.ProbeFromImage(), transform.matrix);
  EXPECT_EQ(after.FindTransform("Image", "Probe")->error_mm, 0.53);
  EXPECT_EQ(after.FindTransform("Image", "Probe")->date, "121826_120000");
  PlusConfiguration expected = before;
  expected.transforms.push_back(transform);
  ExpectSameConfiguration(expected, after);

  // Setting it again replaces the element rather than adding a second one.
  PlusTransformElement second = transform;
  second.matrix(1, 3) = 7;
  second.error_mm = 0;
  second.date.clear();
  after = ParsePlusConfiguration(PlusConfigurationWithTransform(written, "new.xml", second),
                                 "new2.xml");
  expected.transforms.back() = second;
  ExpectSameConfiguration(expected, after);
}

TEST(PlusConfigTest, SettingATransformCreatesCoordinateDefinitions) {
  const std::string text =
      Broken(SmallConfig().substr(SmallConfig().find("  <CoordinateDefinitions>"),
                                  SmallConfig().find("  <Segmentation") -
                                      SmallConfig().find("  <CoordinateDefinitions>")),
             "");
  const PlusConfiguration after = ParsePlusConfiguration(
      PlusConfigurationWithTransform(text, "cfg.xml", ProbeFromImageExample()), "n.xml");
  ASSERT_EQ(after.transforms.size(), 1u);
  EXPECT_EQ(*after.ProbeFromImage(), ProbeFromImageExample().matrix);
}

TEST(PlusConfigTest, RefusesToWriteFromAMalformedConfiguration) {
  ExpectInputError(
      [] {
        PlusConfigurationWithTransform(Broken("0 -1 0 10", "0 -1 0 x"), "cfg.xml",
                                       ProbeFromImageExample());
      },
      "cfg.xml", "'x' is not a number");
}

// Before: the device-set readers read the whole file as it came (no size cap, a folder or a
// FIFO read as whatever came, a UTF-8 BOM before the root element). Now as every XML input.
TEST(PlusConfigTest, ReadersCheckTheFileAsEveryXmlInput) {
  const std::string dir = ::uscal::testing::TempDir("PlusConfigInputFile");
  WriteFileAtomically(dir + "/bom.xml", "\xEF\xBB\xBF" + SmallConfig());
  EXPECT_EQ(ReadPlusConfiguration(dir + "/bom.xml").device_set_name, "test set");
  EXPECT_EQ(LoadWirePhantomSetup(dir + "/bom.xml").phantom.patterns.size(), 1u);
  PlusTransformElement transform = ProbeFromImageExample();
  transform.date.clear();
  EXPECT_NE(PlusConfigurationFileWithTransform(dir + "/bom.xml", transform).find("Date=\""),
            std::string::npos)
      << "dated now";
  std::filesystem::create_directories(dir + "/folder.xml");
  for (const auto& read : std::vector<std::function<void()>>{
           [&] { ReadPlusConfiguration(dir + "/folder.xml"); },
           [&] { LoadWirePhantomSetup(dir + "/folder.xml"); },
           [&] { PlusConfigurationFileWithTransform(dir + "/folder.xml", transform); }}) {
    ExpectInputError(read, dir + "/folder.xml", "is a directory");
  }
}

// The fCal phantom 2.0 configuration shipped with PLUS: every number as the file has it.
TEST(PlusConfigTest, ReadsTheSharedFCalConfigurationExactly) {
  USCAL_REQUIRE_SHARED_DATA(path, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const PlusConfiguration config = ReadPlusConfiguration(path);
  EXPECT_EQ(config.device_set_name,
            "fCal: Simulation mode for spatial calibration - fCal Phantom 2.0 - 3Nwires");
  ASSERT_TRUE(config.phantom);
  EXPECT_EQ(config.phantom->name, "fCAL");
  EXPECT_EQ(config.phantom_description.type, "Multi-N");
  EXPECT_EQ(config.phantom_description.version, "2.0");
  EXPECT_EQ(config.phantom_description.institution, "Queen's University PerkLab");
  struct ExpectedWire {
    const char* name;
    Eigen::Vector3d front, back;
  };
  const ExpectedWire wires[9] = {
      {"7:G1_g1", {30, 0, 20}, {30, 40, 20}}, {"8:L1_h1", {55, 0, 20}, {35, 40, 20}},
      {"9:M1_m1", {60, 0, 20}, {60, 40, 20}}, {"4:G3_g3", {30, 0, 10}, {30, 40, 10}},
      {"5:H3_l3", {35, 0, 10}, {55, 40, 10}}, {"6:M3_m3", {60, 0, 10}, {60, 40, 10}},
      {"1:H5_h5", {35, 0, 0}, {35, 40, 0}},   {"2:L5_i5", {55, 0, 0}, {40, 40, 0}},
      {"3:M5_m5", {60, 0, 0}, {60, 40, 0}}};
  ASSERT_EQ(config.phantom->wires.size(), 9u);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(config.phantom->wires[i].name, wires[i].name);
    EXPECT_EQ(config.phantom->wires[i].from, wires[i].front) << wires[i].name;
    EXPECT_EQ(config.phantom->wires[i].to, wires[i].back) << wires[i].name;
  }
  ASSERT_EQ(config.phantom->patterns.size(), 3u);
  EXPECT_EQ(config.phantom->patterns[2].wires, (std::array<int, 3>{6, 7, 8}));
  ASSERT_EQ(config.phantom->landmarks.size(), 8u);
  EXPECT_EQ(config.phantom->landmarks[0].name, "#1");
  EXPECT_EQ(config.phantom->landmarks[0].position, Eigen::Vector3d(104.3, 5.0, 20.0));
  EXPECT_EQ(config.phantom->landmarks[4].position, Eigen::Vector3d(-34.3, 45.0, 15.0));
  EXPECT_EQ(config.phantom->landmarks[7].position, Eigen::Vector3d(-34.3, 45.0, 0.0));

  ASSERT_TRUE(config.segmentation);
  const PlusSegmentationParameters& s = *config.segmentation;
  EXPECT_EQ(s.approximate_spacing_mm_per_pixel, 0.078);
  EXPECT_EQ(s.morphological_opening_circle_radius_mm, 0.27);
  EXPECT_EQ(s.morphological_opening_bar_size_mm, 2.0);
  EXPECT_EQ(s.clip_rectangle_origin, Eigen::Vector2i(27, 27));
  EXPECT_EQ(s.clip_rectangle_size, Eigen::Vector2i(766, 562));
  EXPECT_EQ(s.max_line_pair_distance_error_percent, 10);
  EXPECT_EQ(s.angle_tolerance_degrees, 10);
  EXPECT_EQ(s.max_angle_difference_degrees, 10);
  EXPECT_EQ(s.min_theta_degrees, -70);
  EXPECT_EQ(s.max_theta_degrees, 70);
  EXPECT_EQ(s.max_line_shift_mm, 10.0);
  EXPECT_EQ(s.threshold_image_percent, 10);
  EXPECT_EQ(s.collinear_points_max_distance_from_line_mm, 0.6);
  EXPECT_FALSE(s.use_original_image_intensity_for_dot_intensity_score);
  EXPECT_EQ(s.number_of_maximum_fiducial_point_candidates, 20);

  ASSERT_EQ(config.transforms.size(), 4u);
  Eigen::Matrix4d reference_from_phantom;
  reference_from_phantom << -0.0167397, -0.0153548, -0.999742, 15.6642, -0.999834, 0.0075107,
      0.0166258, -25.3628, 0.00725347, 0.999854, -0.015478, -40.7799, 0, 0, 0, 1;
  EXPECT_EQ(config.ReferenceFromPhantom(), reference_from_phantom);
  EXPECT_EQ(config.FindTransform("Phantom", "Reference")->error_mm, 0.660751);
  EXPECT_EQ(config.FindTransform("Phantom", "Reference")->date, "091112_152716");
  Eigen::Matrix4d stylus_from_tip;
  stylus_from_tip << 0.997221, 0.0675365, 0.0314631, 194.844, -0.06757, 0.997715, 0, -13.2023,
      -0.0313912, -0.00212596, 0.999505, -6.13342, 0, 0, 0, 1;
  EXPECT_EQ(config.StylusFromTip(), stylus_from_tip);
  EXPECT_EQ(config.FindTransform("StylusTip", "Stylus")->error_mm, 0.450335);
  Eigen::Matrix4d pixel_from_image = Eigen::Matrix4d::Identity();
  pixel_from_image(0, 3) = -410;
  pixel_from_image(1, 3) = 5;
  EXPECT_EQ(config.FindTransform("Image", "TransducerOriginPixel")->matrix, pixel_from_image);
  EXPECT_EQ(config.FindTransform("Image", "TransducerOriginPixel")->date, "2011.12.06 17:57:00");
  EXPECT_EQ(config.FindTransform("TransducerOriginPixel", "TransducerOrigin")->matrix.diagonal(),
            Eigen::Vector4d(0.0796446, 0.0744856, 0.0770651, 1));
  EXPECT_FALSE(config.ProbeFromImage());
}

TEST(PlusConfigTest, TheSharedConfigurationWithACalibrationReadsBackIdentically) {
  USCAL_REQUIRE_SHARED_DATA(path, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const std::string out = testing::TempDir("PlusConfigSharedWrite") + "/new.xml";
  WritePlusConfigurationWithTransform(path, ProbeFromImageExample(), out);
  PlusConfiguration expected = ReadPlusConfiguration(path);
  expected.transforms.push_back(ProbeFromImageExample());
  ExpectSameConfiguration(expected, ReadPlusConfiguration(out));
  // The parts we do not read are kept: devices, rendering, the fCal element.
  const std::string text = ReadWholeFile(out);
  EXPECT_NE(text.find("SequenceFile=\"fCal_Test_Calibration_3NWires_fCal2.0.igs.mha\""),
            std::string::npos);
  EXPECT_NE(text.find("<vtkPlusProbeCalibrationAlgo"), std::string::npos);
  EXPECT_NE(text.find("NumberOfCalibrationImagesToAcquire=\"140\""), std::string::npos);
}

}  // namespace
}  // namespace uscal
