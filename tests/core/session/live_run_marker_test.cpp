#include "core/session/live_run_marker.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

TEST(LiveRunMarkerTest, SitsBesideTheSession) {
  EXPECT_EQ(LiveRunMarkerPath("/data/s.json"), "/data/s.live.json");
  EXPECT_EQ(LiveRunMarkerPath("/data/session"), "/data/session.live.json");
}

TEST(LiveRunMarkerTest, WritesAndReadsBackEveryFieldAndEveryRoiShape) {
  const std::string dir = testing::TempDir("live_run_marker");
  const std::string path = dir + "/s.live.json";
  LiveRunMarker marker;
  marker.recording = dir + "/live.igs.mha";
  marker.observations = dir + "/live.lines.csv";
  marker.phantom = Phantom::kSingleWall;
  marker.target_mm = 1.25;
  for (const std::optional<RoiShape>& roi :
       {std::optional<RoiShape>(), std::optional<RoiShape>(RoiShape::Rectangle(225, 40, 350, 510)),
        std::optional<RoiShape>(RoiShape::Polygon({{1, 2}, {300, 4}, {150, 200}})),
        std::optional<RoiShape>(RoiShape::Sector({320, -20}, 40, 400, -35, 35))}) {
    marker.roi = roi;
    WriteLiveRunMarker(path, marker);
    const std::optional<LiveRunMarker> back = ReadLiveRunMarker(path);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->recording, marker.recording);
    EXPECT_EQ(back->observations, marker.observations);
    EXPECT_EQ(back->phantom, Phantom::kSingleWall);
    EXPECT_DOUBLE_EQ(back->target_mm, 1.25);
    ASSERT_EQ(back->roi.has_value(), roi.has_value());
    if (roi) {
      EXPECT_EQ(back->roi->ToRegion().description(), roi->ToRegion().description());
    }
  }
  RemoveLiveRunMarker(path);
  EXPECT_FALSE(ReadLiveRunMarker(path).has_value()) << "removed: no marker";
}

TEST(LiveRunMarkerTest, AMalformedMarkerIsReportedWithItsKeyNeverActedOn) {
  const std::string path = testing::TempDir("live_run_marker_bad") + "/s.live.json";
  const auto error_of = [&](const std::string& text) {
    WriteText(path, text);
    try {
      ReadLiveRunMarker(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("{\"recording\": ").find("not JSON"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("expected an object"), std::string::npos);
  const std::string no_phantom = error_of(
      R"({"recording": "a.igs.mha", "observations": "", "phantom": "box", "target_mm": 0.5})");
  EXPECT_NE(no_phantom.find("phantom: 'box' is not one of"), std::string::npos) << no_phantom;
  const std::string empty = error_of(
      R"({"recording": "", "observations": "", "phantom": "cambridge", "target_mm": 0.5})");
  EXPECT_NE(empty.find("recording: empty"), std::string::npos) << empty;
  const std::string roi = error_of(
      R"({"recording": "a", "observations": "", "phantom": "cambridge", "target_mm": 0.5,
          "roi": {"kind": "rectangle", "x": 1}})");
  EXPECT_NE(roi.find("roi.y: missing"), std::string::npos) << roi;
}

}  // namespace
}  // namespace uscal
