// The wire segmentation against PLUS fCal's own on its public fCal 2.0 recordings: at least as
// many frames segmented, and PLUS's dots found with the same label within a pixel.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <cstdio>
#include <map>

#include "core/io/sequence_metafile.h"
#include "core/segmentation/wire_phantom_setup.h"
#include "core/segmentation/wire_segmentation_job.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";
constexpr const char* kResults = "FreehandCalibration3NWires_fCal2.0.results.xml";

struct PlusDot {
  std::string wire;
  Eigen::Vector2d position;
};
// PLUS's segmented dots of one section (<CalibrationData> or <ValidationData>), by frame index,
// for the frames PLUS segmented.
std::map<int, std::vector<PlusDot>> ReadPlusDots(const std::string& path, const char* section) {
  pugi::xml_document document;
  EXPECT_TRUE(document.load_file(path.c_str()));
  std::map<int, std::vector<PlusDot>> dots;
  const pugi::xml_node data =
      document.child("ProbeCalibrationResult").child("ErrorReport").child(section);
  for (const pugi::xml_node& frame : data.children("Frame")) {
    if (std::string(frame.attribute("SegmentationStatus").value()) != "OK") continue;
    std::vector<PlusDot>& list = dots[frame.attribute("Index").as_int()];
    for (const pugi::xml_node& point : frame.child("SegmentedPoints").children("Point")) {
      double u = 0, v = 0;
      std::sscanf(point.attribute("Position").value(), "%lf %lf", &u, &v);
      list.push_back({point.attribute("WireName").value(), Eigen::Vector2d(u, v)});
    }
  }
  return dots;
}

struct Agreement {
  int plus_frames = 0, our_frames = 0, plus_dots = 0, matched_dots = 0;
  double mean_distance_px = 0;
};

Agreement Compare(const std::string& recording, const char* section) {
  const WirePhantomSetup setup = LoadWirePhantomSetup(testing::SharedDataPath(kConfig));
  const std::map<int, std::vector<PlusDot>> plus =
      ReadPlusDots(testing::SharedDataPath(kResults), section);
  SequenceMetafileReader reader(testing::SharedDataPath(recording));
  const WireSegmenter segmenter(setup.phantom, setup.parameters, reader.info().width,
                                reader.info().height);
  WireSegmentationJob job(segmenter, {},
                          [&](TrackedFrame* frame) { return reader.ReadNextFrame(frame); });
  const WireSegmentationJobReport report = job.Run(nullptr);
  Agreement agreement;
  agreement.plus_frames = static_cast<int>(plus.size());
  agreement.our_frames = report.segmented;
  double distance_sum = 0;
  for (const auto& [index, dots] : plus) {
    for (const PlusDot& dot : dots) {
      ++agreement.plus_dots;
      if (index >= static_cast<int>(report.frames.size())) continue;
      for (const LabelledWireDot& ours : report.frames[index].segmentation.dots) {
        const double distance = (ours.position - dot.position).norm();
        if (ours.label == dot.wire && distance <= 1.0) {
          ++agreement.matched_dots;
          distance_sum += distance;
        }
      }
    }
  }
  agreement.mean_distance_px =
      agreement.matched_dots > 0 ? distance_sum / agreement.matched_dots : 0;
  std::printf(
      "%s: PLUS %d frames, ours %d of %zu; %d of %d PLUS dots (%.2f %%) matched within 1 px, "
      "mean %.3f px\n",
      recording.c_str(), agreement.plus_frames, agreement.our_frames, report.frames.size(),
      agreement.matched_dots, agreement.plus_dots,
      100.0 * agreement.matched_dots / agreement.plus_dots, agreement.mean_distance_px);
  return agreement;
}

// PLUS segmented `plus_frames` frames: at least as many, and 98 % of its dots within 1 px.
void ExpectAsGoodAsPlus(const std::string& recording, const char* section, int plus_frames) {
  const Agreement a = Compare(recording, section);
  EXPECT_EQ(a.plus_frames, plus_frames);
  EXPECT_GE(a.our_frames, a.plus_frames);
  EXPECT_GE(a.matched_dots, 0.98 * a.plus_dots);
}

TEST(WireSegmentationFCalTest, CalibrationRecordingAsGoodAsPlus) {
  USCAL_REQUIRE_SHARED_DATA(results, kResults);
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  USCAL_REQUIRE_SHARED_DATA(recording, "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha");
  ExpectAsGoodAsPlus("fCal_Test_Calibration_3NWires_fCal2.0.igs.mha", "CalibrationData", 184);
}

TEST(WireSegmentationFCalTest, ValidationRecordingAsGoodAsPlus) {
  USCAL_REQUIRE_SHARED_DATA(results, kResults);
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  USCAL_REQUIRE_SHARED_DATA(recording, "fCal_Test_Validation_3NWires_fCal2.0.igs.mha");
  ExpectAsGoodAsPlus("fCal_Test_Validation_3NWires_fCal2.0.igs.mha", "ValidationData", 103);
}

}  // namespace
}  // namespace uscal
