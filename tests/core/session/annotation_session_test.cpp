// Annotating point targets in the calibration session (issue 8), driven through the
// component's requests on simulated cross-wire, three-wire and pointer scans with their
// truth: suggestions for every frame, clicks with seeded noise, skip, undo/redo, the running
// calibration and its residuals, calibration, the points CSV, and the autosaved session.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "core/calibration/calibrate.h"
#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/session/session_file.h"
#include "core/simulation/demo_scans.h"
#include "core/util/atomic_file.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Clicks every frame that shows the target at its true position plus seeded noise (px).
void ClickTheTruth(CalibrationSessionComponent& session, uint64_t seed, double noise_px,
                   int max_frames = 1 << 30) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0, noise_px);
  int clicked = 0;
  for (const FeatureTruth& truth : session.truth()->features) {
    if (clicked >= max_frames) break;
    if (truth.points.empty()) continue;
    const std::string label = truth.labels.empty() ? "" : truth.labels[0];
    ASSERT_TRUE(session.points().RequestAnnotate(truth.frame, truth.points[0].x() + noise(random),
                                        truth.points[0].y() + noise(random), label))
        << session.last_error();
    ++clicked;
  }
}

TEST(AnnotationSessionTest, EveryFrameGetsTheDetectorsBestCandidateInTheRoi) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  ASSERT_TRUE(session.annotating());
  EXPECT_EQ(session.points().suggested_frame_count(), session.frame_count());
  const PointTargetDetector detector(session.points().point_detector_options());
  int suggested = 0;
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    const auto candidates = detector.Detect(session.sequence()->frames[frame].image,
                                            session.document().roi->ToRegion());
    const auto suggestion = session.points().Suggestion(frame);
    ASSERT_EQ(suggestion.has_value(), !candidates.empty()) << frame;
    if (!suggestion) continue;
    ++suggested;
    EXPECT_EQ(suggestion->u, candidates.front().u);
    EXPECT_EQ(suggestion->v, candidates.front().v);
  }
  EXPECT_GT(suggested, session.frame_count() / 2);
  // A smaller ROI searches again, inside it.
  ASSERT_TRUE(session.RequestSetRoi(RoiShape::Rectangle(0, 0, 40, 40)));
  EXPECT_EQ(session.points().suggested_frame_count(), session.frame_count());
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    if (const auto suggestion = session.points().Suggestion(frame)) {
      EXPECT_LE(suggestion->u, 40);
      EXPECT_LE(suggestion->v, 40);
    }
  }
}

// The suggestions' detector is the user's to tune: a stricter score leaves frames without a
// suggestion, a bad value is refused, the calibration is kept, and the session keeps it.
TEST(AnnotationSessionTest, TheSuggestionsDetectorIsTunedAndKept) {
  const std::string dir = testing::TempDir("annotation_suggestion_options");
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  session.SetAutosavePath(dir + "/session.json");
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  const auto suggested = [&] {
    int count = 0;
    for (int frame = 0; frame < session.frame_count(); ++frame) {
      count += session.points().Suggestion(frame).has_value();
    }
    return count;
  };
  const int by_default = suggested();
  ClickTheTruth(session, 7, 0.5);
  ASSERT_TRUE(session.calibration().RequestCalibrate());
  ASSERT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();

  PointTargetDetectorOptions strict = session.document().point_detector;
  strict.min_score = 1e6;
  ASSERT_TRUE(session.points().RequestSetSuggestionOptions(strict)) << session.last_error();
  EXPECT_EQ(session.state(), SessionState::kCalibrated) << "suggestions are not features";
  EXPECT_EQ(suggested(), 0) << "no frame scores a million";
  EXPECT_EQ(session.points().point_detector_options().shape,
            PointTargetDetectorOptions::Shape::kCross)
      << "the shape follows the phantom";
  PointTargetDetectorOptions bad = strict;
  bad.sigma = 0.1;
  EXPECT_FALSE(session.points().RequestSetSuggestionOptions(bad));
  EXPECT_NE(session.last_error().find("sigma"), std::string::npos) << session.last_error();
  EXPECT_EQ(ReadSessionFile(dir + "/session.json").point_detector.min_score, 1e6);

  PointTargetDetectorOptions wider;
  wider.sigma = 4.5;
  ASSERT_TRUE(session.points().RequestSetSuggestionOptions(wider));
  EXPECT_GT(suggested(), 0);
  EXPECT_GT(by_default, 0);
  CalibrationSessionComponent reopened(&runner);
  ASSERT_TRUE(reopened.RequestOpenSession(dir + "/session.json"));
  EXPECT_EQ(reopened.document().point_detector.sigma, 4.5);
}

TEST(AnnotationSessionTest, ClicksUndoRedoSkipAndTheRunningCalibration) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  int results = 0;
  std::string rejection;
  SessionEvents events;
  events.annotation_results_changed = [&] { ++results; };
  events.request_rejected = [&](const SessionRejection& r) { rejection = r.message; };
  session.SetEvents(events);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  EXPECT_EQ(session.state(), SessionState::kFramesLoaded);
  // The point-target workflow's table has no line detection.
  EXPECT_FALSE(session.Accepts(SessionInput::kRequestDetectLines));
  EXPECT_FALSE(session.plane().RequestDetectLines());
  EXPECT_NE(rejection.find("clicked, not detected"), std::string::npos) << rejection;

  ClickTheTruth(session, 1, 0.5, 5);
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady);
  EXPECT_EQ(session.points().Progress().points, 5);
  EXPECT_FALSE(session.points().running_calibration().report.has_value());
  EXPECT_NE(session.points().running_calibration().status.find("starts at 10 points"),
            std::string::npos);

  ClickTheTruth(session, 1, 0.5);
  const int points = session.points().Progress().points;
  ASSERT_GE(points, 30);
  ASSERT_TRUE(session.points().running_calibration().report.has_value()) << session.points().running_calibration().status;
  EXPECT_EQ(static_cast<int>(session.points().running_calibration().residuals.size()), points);
  EXPECT_LT(session.points().running_calibration().report->rms_mm, 1.5);
  EXPECT_GT(results, 0);

  // A wrong click (60 px, 5 mm, off) has the largest residual.
  const int wrong = session.points().running_calibration().residuals[7].frame;
  const AnnotatedPoint before = *session.document().annotations.at(wrong).Find("");
  ASSERT_TRUE(session.points().RequestAnnotate(wrong, before.u + 60, before.v - 3, ""));
  const auto& residuals = session.points().running_calibration().residuals;
  const auto worst = std::max_element(residuals.begin(), residuals.end(), [](const auto& a, const auto& b) {
    return a.residual_mm < b.residual_mm;
  });
  EXPECT_EQ(worst->frame, wrong);
  EXPECT_EQ(worst->u, before.u + 60);

  // Undo puts the click back exactly; redo the wrong one again; undo again.
  ASSERT_TRUE(session.points().RequestUndo());
  EXPECT_EQ(session.points().last_edited_frame(), wrong);
  EXPECT_EQ(session.document().annotations.at(wrong).Find("")->u, before.u);
  ASSERT_TRUE(session.points().RequestRedo());
  EXPECT_EQ(session.document().annotations.at(wrong).Find("")->u, before.u + 60);
  ASSERT_TRUE(session.points().RequestUndo());
  EXPECT_TRUE(session.points().CanRedo());

  // Skip and clear.
  ASSERT_TRUE(session.points().RequestSkipFrame(wrong));
  EXPECT_EQ(StatusOf(session.document().annotations, wrong), FrameStatus::kSkipped);
  EXPECT_EQ(session.points().Progress().points, points - 1);
  ASSERT_TRUE(session.points().RequestClearFrame(wrong));
  EXPECT_EQ(StatusOf(session.document().annotations, wrong), FrameStatus::kLeft);

  // Bad arguments are errors that change nothing.
  const FrameAnnotations kept = session.document().annotations;
  EXPECT_FALSE(session.points().RequestAnnotate(999, 10, 10, ""));
  EXPECT_FALSE(session.points().RequestAnnotate(0, -3, 10, ""));
  EXPECT_FALSE(session.points().RequestAnnotate(0, 10, 10, "x"));  // a cross-wire has no wires
  EXPECT_EQ(session.document().annotations, kept);
}

TEST(AnnotationSessionTest, CalibrationEqualsTheEngineOnTheExportedPointsAndReopens) {
  const std::string dir = testing::TempDir("annotation_session");
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  session.SetAutosavePath(dir + "/session.json");
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  ClickTheTruth(session, 2, 0.5);
  int accepted = 0;
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    if (StatusOf(session.document().annotations, frame) != FrameStatus::kLeft) continue;
    if (session.points().Suggestion(frame) && session.points().RequestAcceptSuggestion(frame)) {
      ++accepted;
    }
  }
  ASSERT_TRUE(session.calibration().RequestCalibrate());
  ASSERT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();
  ASSERT_TRUE(session.points().RequestExportPoints(dir + "/points.csv"));

  // The engine on the CSV: the same matrix.
  CalibrationOptions options = session.calibration().EffectiveCalibrationOptions();
  CalibrationData data;
  data.points = ReadPointsCsv(dir + "/points.csv");
  EXPECT_EQ(data.points.size(), static_cast<size_t>(session.points().Progress().points));
  const CalibrationReport engine = Calibrate(data, options);
  EXPECT_MATRIX_NEAR(session.calibration().report()->probe_from_image.Matrix4(), engine.probe_from_image.Matrix4(), 1e-9);
  std::printf("clicked + %d suggestions: RMS %.3f mm, corner precision %.3f mm\n", accepted,
              session.calibration().report()->rms_mm,
              session.calibration().report()->corner_precision_mm);

  // Every click was autosaved; reopening restores them, the state and the calibration.
  const SessionDocument saved = ReadSessionFile(dir + "/session.json");
  EXPECT_EQ(saved.annotations, session.document().annotations);
  CalibrationSessionComponent reopened(&runner);
  ASSERT_TRUE(reopened.RequestOpenSession(dir + "/session.json"));
  EXPECT_EQ(reopened.state(), SessionState::kCalibrated) << reopened.last_error();
  EXPECT_EQ(reopened.document().annotations, session.document().annotations);
  EXPECT_MATRIX_NEAR(reopened.calibration().report()->probe_from_image.Matrix4(), session.calibration().report()->probe_from_image.Matrix4(), 1e-9);
  // ... and the undo history: the last edit undone in the reopened session is the last one
  // made before it was closed, and redoing it gives the same annotations back.
  ASSERT_TRUE(reopened.points().CanUndo());
  EXPECT_FALSE(reopened.points().CanRedo());
  const int last_edited = session.document().annotation_history.commands().back().frame;
  ASSERT_TRUE(reopened.points().RequestUndo());
  EXPECT_NE(reopened.document().annotations, session.document().annotations);
  EXPECT_EQ(reopened.document().annotations.count(last_edited), 0u) << "its frame was empty before";
  ASSERT_TRUE(reopened.points().RequestRedo());
  EXPECT_EQ(reopened.document().annotations, session.document().annotations);

  // Import into a fresh session of the same data: the same annotations, undoable.
  CalibrationSessionComponent imported(&runner);
  ASSERT_TRUE(imported.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  ASSERT_TRUE(imported.points().RequestImportPoints(dir + "/points.csv")) << imported.last_error();
  ASSERT_EQ(imported.document().annotations.size(), static_cast<size_t>(session.points().Progress().annotated));
  for (const auto& [frame, annotation] : imported.document().annotations) {
    EXPECT_EQ(annotation.points[0].u, session.document().annotations.at(frame).points[0].u);
    EXPECT_EQ(annotation.points[0].v, session.document().annotations.at(frame).points[0].v);
  }
  ASSERT_TRUE(imported.points().RequestUndo());
  EXPECT_EQ(imported.document().annotations.size(), static_cast<size_t>(session.points().Progress().annotated) - 1);
  // Points of other data are refused in one line.
  CalibrationSessionComponent other(&runner);
  SimulationOptions other_scan = DemoOptions(Phantom::kCrossWire);
  other_scan.seed = 9;
  ASSERT_TRUE(other.RequestLoadSimulated(other_scan));
  EXPECT_FALSE(other.points().RequestImportPoints(dir + "/points.csv"));
  EXPECT_NE(other.last_error().find("belong to other data"), std::string::npos) << other.last_error();
}

TEST(AnnotationSessionTest, ThreeWireDotsTakeTheWireOfTheirFrameRange) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kThreeWire)));
  EXPECT_EQ(session.points().WireNames(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_FALSE(session.points().RequestAnnotate(0, 10, 10, ""));  // which wire?
  EXPECT_FALSE(session.points().RequestAnnotate(0, 10, 10, "w"));
  ASSERT_TRUE(session.points().RequestSetWire(0, "x"));
  ASSERT_TRUE(session.points().RequestSetWire(30, "y"));
  EXPECT_EQ(WireOfFrame(session.document().wire_ranges, 29), "x");
  EXPECT_EQ(WireOfFrame(session.document().wire_ranges, 31), "y");
  for (int frame : {5, 35}) {
    if (!session.points().Suggestion(frame)) continue;
    ASSERT_TRUE(session.points().RequestAcceptSuggestion(frame));
    EXPECT_EQ(session.document().annotations.at(frame).points[0].label, frame < 30 ? "x" : "y");
    EXPECT_TRUE(session.document().annotations.at(frame).points[0].from_suggestion);
  }
  ClickTheTruth(session, 3, 0.5);
  ASSERT_TRUE(session.calibration().RequestCalibrate());
  EXPECT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();
}

TEST(AnnotationSessionTest, ThePointerNeedsTheStylusTipWhichCarriesOverToNewData) {
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestSetStylusTip(Eigen::Vector3d(1, 2, 3)));  // before any data
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kPointer)));
  EXPECT_EQ(*session.document().tip_in_stylus, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(session.RequestSetStylusTip(Eigen::Vector3d(0, std::nan(""), 0)));
  ClickTheTruth(session, 4, 0.5);
  const Eigen::Vector3d tip = session.truth()->tip_in_stylus;
  ASSERT_TRUE(session.RequestSetStylusTip(tip));
  const AnnotatedTrackedPoints points = session.points().AnnotatedPoints();
  ASSERT_FALSE(points.points.empty());
  EXPECT_TRUE(points.points[0].tip_in_tracker.has_value());
  ASSERT_TRUE(session.calibration().RequestCalibrate());
  ASSERT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();
  EXPECT_LT(session.calibration().report()->rms_mm, 3.0);
}

// The same clicks on a simulated wire-phantom scan and on that scan read back from a file:
// the file needs the phantom's definition, given from a file and kept in the session.
TEST(AnnotationSessionTest, ARecordedWirePhantomCalibratesWithItsDefinitionFromAFile) {
  const std::string dir = testing::TempDir("annotation_wire_definition");
  InlineJobRunner runner;
  CalibrationSessionComponent simulated(&runner);
  const SimulationOptions options = DemoOptions(Phantom::kWire);
  ASSERT_TRUE(simulated.RequestLoadSimulated(options));
  ClickTheTruth(simulated, 6, 0.5);
  ASSERT_TRUE(simulated.calibration().RequestCalibrate());
  ASSERT_EQ(simulated.state(), SessionState::kCalibrated) << simulated.last_error();
  const std::string sequence = dir + "/wire.igs.mha", definition = dir + "/wire.json";
  WriteSequenceMetafile(*simulated.sequence(), sequence);
  WritePhantomDefinition(options.phantom_definition, definition);
  WriteFileAtomically(dir + "/broken.json", "{\"units\": \"mm\", \"wires\": [");

  CalibrationSessionComponent recorded(&runner);
  ASSERT_TRUE(recorded.RequestLoadSequence(sequence, Phantom::kWire));
  ASSERT_EQ(recorded.state(), SessionState::kFramesLoaded) << recorded.last_error();
  EXPECT_TRUE(recorded.points().WireNames().empty()) << "no definition yet";
  const AnnotatedPoint& first = simulated.document().annotations.begin()->second.points.at(0);
  EXPECT_FALSE(recorded.points().RequestAnnotate(0, first.u, first.v, first.label));
  EXPECT_NE(recorded.last_error().find("Phantom definition"), std::string::npos)
      << recorded.last_error();
  EXPECT_FALSE(recorded.RequestSetPhantomDefinition(dir + "/broken.json"));
  EXPECT_NE(recorded.last_error().find("broken.json"), std::string::npos) << recorded.last_error();

  ASSERT_TRUE(recorded.RequestSetPhantomDefinition(definition)) << recorded.last_error();
  std::vector<std::string> names;
  for (const Wire& wire : options.phantom_definition.wires) names.push_back(wire.name);
  EXPECT_EQ(recorded.points().WireNames(), names);
  for (const auto& [frame, annotation] : simulated.document().annotations) {
    for (const AnnotatedPoint& point : annotation.points) {
      ASSERT_TRUE(recorded.points().RequestAnnotate(frame, point.u, point.v, point.label))
          << recorded.last_error();
    }
  }
  ASSERT_TRUE(recorded.calibration().RequestCalibrate());
  ASSERT_EQ(recorded.state(), SessionState::kCalibrated) << recorded.last_error();
  EXPECT_MATRIX_NEAR(recorded.document().result->probe_from_image,
                     simulated.document().result->probe_from_image, 1e-9);

  // Kept in the session file (the definition itself, not only its path) and carried over to
  // the next sequence.
  recorded.SetAutosavePath(dir + "/session.json");
  const SessionDocument reopened = ReadSessionFile(dir + "/session.json");
  ASSERT_TRUE(reopened.phantom_definition.has_value());
  EXPECT_EQ(reopened.phantom_definition_path, definition);
  EXPECT_EQ(reopened.phantom_definition->wires.size(), names.size());
  ASSERT_TRUE(recorded.RequestLoadSequence(sequence, Phantom::kWire));
  EXPECT_EQ(recorded.points().WireNames(), names);
}

TEST(AnnotationSessionTest, TheRunningCalibrationIsCoalescedAndOffTheOwnersThread) {
  testing::SteppedJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestLoadSimulated(DemoOptions(Phantom::kCrossWire)));
  runner.Finish();  // the load, then the suggestions
  runner.Finish();
  ASSERT_EQ(session.points().suggested_frame_count(), session.frame_count());
  ClickTheTruth(session, 5, 0.5);  // many clicks while the first run waits in the queue
  EXPECT_TRUE(session.points().running_calibration_busy());
  EXPECT_FALSE(session.points().running_calibration().report.has_value());
  runner.Finish();  // the first run, which starts the one waiting run (the newest clicks)
  EXPECT_TRUE(session.points().running_calibration_busy());
  runner.Finish();
  EXPECT_FALSE(session.points().running_calibration_busy());
  ASSERT_TRUE(session.points().running_calibration().report.has_value());
  EXPECT_EQ(static_cast<int>(session.points().running_calibration().residuals.size()), session.points().Progress().points);
  EXPECT_TRUE(runner.idle());
}

}  // namespace
}  // namespace uscal
