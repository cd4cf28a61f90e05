#include "core/session/session_file.h"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

SessionDocument FullDocument() {
  SessionDocument d;
  d.source.kind = DataSourceKind::kSimulated;
  d.source.simulation.seed = 99;
  d.source.simulation.frames = 50;
  d.source.simulation.noise_position_mm = 0.4;
  d.phantom = Phantom::kSingleWall;
  d.roi = RoiShape::Sector({320, -40}, 60, 500, -35, 30);
  d.line_detector.num_scan_lines = 33;
  d.line_detector.sigma = 1.5;
  d.line_detector.threshold = 9;
  d.line_detector.distance = 3;
  d.line_detector.fraction = 0.7;
  d.line_detector.max_tilt_deg = 35;
  d.point_detector.sigma = 4.25;
  d.point_detector.min_score = 12.5;
  d.point_detector.min_roundness = 0.45;
  d.sample_frame = 17;
  LineRecord accepted;
  accepted.frame = 0;
  accepted.accepted = true;
  accepted.has_line = true;
  accepted.x1 = 10.25;
  accepted.y1 = 200.5;
  accepted.x2 = 600.75;
  accepted.y2 = 180.125;
  accepted.consensus = 30;
  accepted.m = 33;
  LineRecord rejected;
  rejected.frame = 1;
  rejected.reason = "no_edges";
  d.lines = {accepted, rejected};
  d.accepted_by_hand = {{0, false}};
  d.exported_path = "/tmp/cal.xml";
  d.state = "FeaturesReady";
  return d;
}

TEST(SessionFileTest, RoundTripKeepsEveryField) {
  const SessionDocument d = FullDocument();
  const SessionDocument back = SessionFromJson(SessionToJson(d), "s.json");
  EXPECT_EQ(back.source.simulation.seed, 99u);
  EXPECT_EQ(back.source.simulation.frames, 50);
  EXPECT_DOUBLE_EQ(back.source.simulation.noise_position_mm, 0.4);
  EXPECT_EQ(back.phantom, Phantom::kSingleWall);
  ASSERT_TRUE(back.roi.has_value());
  EXPECT_EQ(back.roi->kind, RoiKind::kSector);
  EXPECT_DOUBLE_EQ(back.roi->sector.from_degrees, -35);
  EXPECT_DOUBLE_EQ(back.roi->sector.outer_radius, 500);
  EXPECT_EQ(back.line_detector.num_scan_lines, 33);
  EXPECT_DOUBLE_EQ(back.line_detector.fraction, 0.7);
  EXPECT_DOUBLE_EQ(back.line_detector.max_tilt_deg, 35);
  EXPECT_DOUBLE_EQ(back.point_detector.sigma, 4.25);
  EXPECT_DOUBLE_EQ(back.point_detector.min_score, 12.5);
  EXPECT_DOUBLE_EQ(back.point_detector.min_roundness, 0.45);
  EXPECT_EQ(back.sample_frame, 17);
  ASSERT_EQ(back.lines.size(), 2u);
  EXPECT_TRUE(back.lines[0].has_line);
  EXPECT_DOUBLE_EQ(back.lines[0].y2, 180.125);
  EXPECT_FALSE(back.lines[1].has_line);
  EXPECT_EQ(back.lines[1].reason, "no_edges");
  EXPECT_EQ(back.accepted_by_hand, d.accepted_by_hand);
  EXPECT_EQ(back.exported_path, "/tmp/cal.xml");
  EXPECT_EQ(back.state, "FeaturesReady");
  // And the text is stable: writing what was read gives the same file.
  EXPECT_EQ(SessionToJson(back), SessionToJson(d));
}

TEST(SessionFileTest, SequenceSourceAndRectangleRoundTrip) {
  SessionDocument d;
  d.source.kind = DataSourceKind::kSequenceFile;
  d.source.sequence_path = "/data/WaterTank.igs.mha";
  d.roi = RoiShape::Rectangle(225, 40, 350, 510);
  const SessionDocument back = SessionFromJson(SessionToJson(d), "s.json");
  EXPECT_EQ(back.source.kind, DataSourceKind::kSequenceFile);
  EXPECT_EQ(back.source.sequence_path, "/data/WaterTank.igs.mha");
  EXPECT_EQ(back.roi->ToRegion().description(), "rectangle 225,40,350,510");
}

TEST(SessionFileTest, WritesAtomicallyAndReadsBack) {
  const std::string path = testing::TempDir("session_file") + "/s.json";
  WriteSessionFile(FullDocument(), path);
  EXPECT_EQ(ReadSessionFile(path).sample_frame, 17);
}

// Each broken file must give one InputError line naming the file and the key.
void ExpectBroken(const std::string& text, const std::string& expected) {
  try {
    SessionFromJson(text, "broken.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("broken.json: ", 0), 0u) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// The valid file with one key changed by `edit`.
std::string Edited(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json json = nlohmann::json::parse(SessionToJson(FullDocument()));
  edit(json);
  return json.dump();
}

TEST(SessionFileTest, MalformedFilesNameTheKey) {
  ExpectBroken("", "not valid JSON");
  const std::string full = SessionToJson(FullDocument());
  ExpectBroken(full.substr(0, full.size() / 2), "not valid JSON");  // truncated
  ExpectBroken("[1, 2]", "expected an object");
  ExpectBroken(R"({"format": "something-else"})", "not a uscal session file");
  ExpectBroken(Edited([](auto& j) { j["version"] = 99; }), "newer uscal");
  ExpectBroken(Edited([](auto& j) { j.erase("line_detector"); }), "line_detector: missing");
  ExpectBroken(Edited([](auto& j) { j["line_detector"]["sigma"] = "wide"; }),
               "line_detector.sigma: expected a number");
  ExpectBroken(Edited([](auto& j) { j["phantom"] = "teapot"; }), "phantom: 'teapot' is not one of");
  ExpectBroken(Edited([](auto& j) { j["roi"]["kind"] = "circle"; }), "roi.kind");
  ExpectBroken(Edited([](auto& j) { j["roi"]["outer_radius"] = 10; }), "ROI: sector radii");
  ExpectBroken(Edited([](auto& j) { j["lines"][0]["ends"] = {1, 2}; }), "lines[0].ends");
  ExpectBroken(Edited([](auto& j) { j["lines"][1]["frame"] = -4; }), "lines[1].frame");
  ExpectBroken(Edited([](auto& j) { j["accepted_by_hand"][0]["accepted"] = 1; }),
               "accepted_by_hand[0].accepted: expected true or false");
  ExpectBroken(Edited([](auto& j) { j["source"]["kind"] = "camera"; }), "source.kind");
  ExpectBroken(Edited([](auto& j) { j["source"]["simulation"]["seed"] = -1; }),
               "source.simulation.seed");
  ExpectBroken(Edited([](auto& j) { j["source"]["simulation"]["width"] = 1e9; }),
               "source.simulation.width");
}

TEST(SessionFileTest, UnreadableFileIsAnInputError) {
  EXPECT_THROW(ReadSessionFile("/nonexistent/session.json"), InputError);
}

SessionDocument AnnotatedDocument() {
  SessionDocument d = FullDocument();
  d.phantom = Phantom::kThreeWire;
  d.lines.clear();
  d.accepted_by_hand.clear();
  FrameAnnotation two_dots;
  two_dots.Place({"x", 100.1234567890123, 200.0000000001, false});
  two_dots.Place({"y", 0.1, 479.4, true});
  FrameAnnotation skipped;
  skipped.skipped = true;
  d.annotations = {{3, two_dots}, {8, skipped}};
  d.wire_ranges = {{0, "x"}, {30, "y"}};
  d.tip_in_stylus = Eigen::Vector3d(0.5, -1.25, 151.0000001);
  return d;
}

TEST(SessionFileTest, AnnotationsWireRangesAndTipRoundTripExactly) {
  const SessionDocument d = AnnotatedDocument();
  const SessionDocument back = SessionFromJson(SessionToJson(d), "s.json");
  EXPECT_EQ(back.annotations, d.annotations);
  EXPECT_EQ(back.wire_ranges, d.wire_ranges);
  ASSERT_TRUE(back.tip_in_stylus.has_value());
  EXPECT_EQ(*back.tip_in_stylus, *d.tip_in_stylus);
  EXPECT_EQ(nlohmann::json::parse(SessionToJson(d))["version"], 2);
}

// The undo history is saved with the annotations: a reopened session undoes as before.
TEST(SessionFileTest, TheUndoHistoryRoundTripsAndMustEndAtTheAnnotations) {
  SessionDocument d = AnnotatedDocument();
  FrameAnnotation moved = d.annotations.at(3);
  moved.points[0].u += 2;
  d.annotation_history.Apply(&d.annotations, 3, moved);
  d.annotation_history.Apply(&d.annotations, 9, d.annotations.at(8));
  d.annotation_history.Undo(&d.annotations);  // one to redo
  const SessionDocument back = SessionFromJson(SessionToJson(d), "s.json");
  EXPECT_EQ(back.annotations, d.annotations);
  ASSERT_EQ(back.annotation_history.commands().size(), 2u);
  EXPECT_EQ(back.annotation_history.done(), 1u);
  for (size_t i = 0; i < 2; ++i) {
    const AnnotationHistory::Command& read = back.annotation_history.commands()[i];
    const AnnotationHistory::Command& written = d.annotation_history.commands()[i];
    EXPECT_EQ(read.frame, written.frame);
    EXPECT_EQ(read.before, written.before);
    EXPECT_EQ(read.after, written.after);
  }
  nlohmann::json json = nlohmann::json::parse(SessionToJson(d));
  json["annotation_history"]["done"] = 3;
  ExpectBroken(json.dump(), "annotation_history.done: more than the commands");
  json = nlohmann::json::parse(SessionToJson(d));
  json["annotations"][0]["points"][0]["u"] = 1.0;  // frame 3 edited by hand
  ExpectBroken(json.dump(), "annotation_history: does not end at the annotations");
  json = nlohmann::json::parse(SessionToJson(d));
  json["annotation_history"]["commands"][1]["after"]["frame"] = 10;
  ExpectBroken(json.dump(), "annotation_history.commands[1].after.frame: not the frame of before");
  const nlohmann::json unedited = nlohmann::json::parse(SessionToJson(AnnotatedDocument()));
  EXPECT_FALSE(unedited.contains("annotation_history")) << "no edits, no history";
}

TEST(SessionFileTest, AVersionOneFileWithoutAnnotationsStillOpens) {
  nlohmann::json json = nlohmann::json::parse(SessionToJson(FullDocument()));
  json["version"] = 1;
  json.erase("annotations");
  json.erase("wire_ranges");
  json.erase("tip_in_stylus");
  const SessionDocument back = SessionFromJson(json.dump(), "old.json");
  EXPECT_TRUE(back.annotations.empty());
  EXPECT_TRUE(back.wire_ranges.empty());
  EXPECT_FALSE(back.tip_in_stylus.has_value());
  EXPECT_EQ(back.lines.size(), 2u);
}

TEST(SessionFileTest, MalformedAnnotationsNameTheKey) {
  const auto edited = [](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json json = nlohmann::json::parse(SessionToJson(AnnotatedDocument()));
    edit(json);
    return json.dump();
  };
  ExpectBroken(edited([](auto& j) { j["annotations"] = 3; }), "annotations: expected an array");
  ExpectBroken(edited([](auto& j) { j["annotations"][0]["frame"] = -1; }), "annotations[0].frame");
  ExpectBroken(edited([](auto& j) { j["annotations"][1]["frame"] = 3; }), "annotations[1].frame: frame 3 twice");
  ExpectBroken(edited([](auto& j) { j["annotations"][0]["points"][1]["u"] = "left"; }),
               "annotations[0].points[1].u: expected a number");
  ExpectBroken(edited([](auto& j) { j["annotations"][0]["points"][1]["label"] = "x"; }),
               "annotations[0].points[1].label: a second point with label 'x'");
  ExpectBroken(edited([](auto& j) { j["annotations"][0]["skipped"] = true; }),
               "annotations[0].skipped: a skipped frame has no points");
  ExpectBroken(edited([](auto& j) { j["annotations"][1].erase("points"); }), "annotations[1].points: missing");
  ExpectBroken(edited([](auto& j) { j["wire_ranges"][1]["wire"] = 7; }), "wire_ranges[1].wire: expected a string");
  ExpectBroken(edited([](auto& j) { j["tip_in_stylus"] = {1, 2}; }), "tip_in_stylus: expected [x, y, z]");
  ExpectBroken(edited([](auto& j) { j["point_detector"]["min_score"] = 0; }),
               "point_detector: min_score must be > 0");
  ExpectBroken(edited([](auto& j) { j["point_detector"].erase("sigma"); }),
               "point_detector.sigma: missing");
}

}  // namespace
}  // namespace uscal
