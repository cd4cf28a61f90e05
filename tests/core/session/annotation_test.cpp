// The annotation data of point-target sessions (issue 8): per-frame records, progress, the
// wire of each frame range, undo/redo, and the conversion to and from the tracked points
// CSV (formats.md 2.1), including the rows of other data it must refuse.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/io/points_csv.h"
#include "core/session/annotated_points.h"
#include "core/session/annotation_history.h"
#include "core/session/frame_annotation.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

FrameAnnotation Point(double u, double v, const std::string& label = "") {
  FrameAnnotation annotation;
  annotation.Place({label, u, v, false});
  return annotation;
}

FrameAnnotation Skipped() {
  FrameAnnotation annotation;
  annotation.skipped = true;
  return annotation;
}

TEST(FrameAnnotationTest, PlaceKeepsOnePointPerLabelAndUnskips) {
  FrameAnnotation annotation = Skipped();
  annotation.Place({"x", 1.25, 2.5, false});
  EXPECT_FALSE(annotation.skipped);
  annotation.Place({"y", 3, 4, true});
  annotation.Place({"x", 5.125, 6.0625, false});
  ASSERT_EQ(annotation.points.size(), 2u);
  EXPECT_EQ(annotation.Find("x")->u, 5.125);
  EXPECT_EQ(annotation.Find("x")->v, 6.0625);
  EXPECT_TRUE(annotation.Find("y")->from_suggestion);
  EXPECT_EQ(annotation.Find("z"), nullptr);
}

TEST(FrameAnnotationTest, StatusProgressAndNextUnannotated) {
  FrameAnnotations annotations = {{0, Point(1, 1)}, {1, Skipped()}, {3, Point(2, 2)}};
  annotations[3].Place({"other", 4, 4, false});
  EXPECT_EQ(StatusOf(annotations, 0), FrameStatus::kAnnotated);
  EXPECT_EQ(StatusOf(annotations, 1), FrameStatus::kSkipped);
  EXPECT_EQ(StatusOf(annotations, 2), FrameStatus::kLeft);
  const AnnotationProgress progress = ProgressOf(annotations, 6);
  EXPECT_EQ(progress.annotated, 2);
  EXPECT_EQ(progress.skipped, 1);
  EXPECT_EQ(progress.left, 3);
  EXPECT_EQ(progress.points, 3);
  EXPECT_EQ(progress.Text(), "2 annotated, 1 skipped, 3 left (3 points)");
  EXPECT_EQ(NextUnannotatedFrame(annotations, 6, 0), 2);
  EXPECT_EQ(NextUnannotatedFrame(annotations, 6, 2), 4);
  EXPECT_EQ(NextUnannotatedFrame(annotations, 6, 5), 2);  // wraps around
  EXPECT_EQ(NextUnannotatedFrame(annotations, 4, 0), 2);
  annotations[2] = Skipped();
  EXPECT_EQ(NextUnannotatedFrame(annotations, 4, 0), std::nullopt);
}

TEST(FrameAnnotationTest, TheWireOfAFrameIsItsRangesWire) {
  const WireRanges ranges = {{10, "x"}, {40, "y"}, {70, "z"}};
  EXPECT_EQ(WireOfFrame(ranges, 0), "");
  EXPECT_EQ(WireOfFrame(ranges, 9), "");
  EXPECT_EQ(WireOfFrame(ranges, 10), "x");
  EXPECT_EQ(WireOfFrame(ranges, 39), "x");
  EXPECT_EQ(WireOfFrame(ranges, 40), "y");
  EXPECT_EQ(WireOfFrame(ranges, 1000), "z");
}

TEST(AnnotationHistoryTest, UndoAndRedoWalkThroughTheEdits) {
  FrameAnnotations annotations;
  AnnotationHistory history;
  EXPECT_FALSE(history.CanUndo());
  EXPECT_EQ(history.Undo(&annotations), std::nullopt);
  EXPECT_TRUE(history.Apply(&annotations, 4, Point(10.5, 20.25)));
  EXPECT_TRUE(history.Apply(&annotations, 4, Point(11.5, 21.25)));  // moved
  EXPECT_TRUE(history.Apply(&annotations, 7, Skipped()));
  EXPECT_FALSE(history.Apply(&annotations, 7, Skipped()));  // no change, no command
  EXPECT_EQ(history.Undo(&annotations), 7);
  EXPECT_EQ(annotations.count(7), 0u);  // an empty frame has no entry
  EXPECT_EQ(history.Undo(&annotations), 4);
  EXPECT_EQ(annotations.at(4), Point(10.5, 20.25));
  EXPECT_EQ(history.Redo(&annotations), 4);
  EXPECT_EQ(annotations.at(4), Point(11.5, 21.25));
  EXPECT_TRUE(history.CanRedo());
  // A new edit after an undo drops what could have been redone.
  EXPECT_TRUE(history.Apply(&annotations, 2, Point(1, 2)));
  EXPECT_FALSE(history.CanRedo());
  EXPECT_EQ(history.Undo(&annotations), 2);
  EXPECT_EQ(history.Undo(&annotations), 4);  // moved back
  EXPECT_EQ(history.Undo(&annotations), 4);  // placed: gone again
  EXPECT_EQ(history.Undo(&annotations), std::nullopt);
  EXPECT_TRUE(annotations.empty());
}

TEST(AnnotationHistoryTest, ARestoredHistoryUndoesAndRedoesAsTheOriginal) {
  FrameAnnotations annotations;
  AnnotationHistory history;
  history.Apply(&annotations, 4, Point(10.5, 20.25));
  history.Apply(&annotations, 4, Point(11.5, 21.25));
  history.Apply(&annotations, 7, Skipped());
  history.Undo(&annotations);
  EXPECT_TRUE(history.Fits(annotations));
  FrameAnnotations other = annotations;
  other[4] = Point(0, 0);
  EXPECT_FALSE(history.Fits(other)) << "frame 4 is not where the last command left it";
  other = annotations;
  other[7] = Skipped();
  EXPECT_FALSE(history.Fits(other)) << "frame 7's command is undone: its frame must be empty";

  auto restored = AnnotationHistory::Restore(history.commands(), history.done());
  ASSERT_TRUE(restored.has_value());
  FrameAnnotations copy = annotations;
  EXPECT_EQ(restored->Redo(&copy), history.Redo(&annotations));
  EXPECT_EQ(copy, annotations);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(restored->Undo(&copy), history.Undo(&annotations));
    EXPECT_EQ(copy, annotations);
  }
  EXPECT_TRUE(copy.empty());
  EXPECT_FALSE(AnnotationHistory::Restore(history.commands(), 4).has_value()) << "3 commands";
}

TEST(AnnotationHistoryTest, RandomEditsUndoneInFullRestoreEveryState) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<int> frame(0, 9), kind(0, 2);
    std::uniform_real_distribution<double> pixel(0, 640);
    FrameAnnotations annotations;
    AnnotationHistory history;
    std::vector<FrameAnnotations> states = {annotations};
    for (int edit = 0; edit < 60; ++edit) {
      const int k = kind(random);
      const FrameAnnotation after = k == 0 ? Point(pixel(random), pixel(random)) : k == 1 ? Skipped() : FrameAnnotation();
      if (history.Apply(&annotations, frame(random), after)) states.push_back(annotations);
    }
    for (size_t i = states.size() - 1; i > 0; --i) {
      ASSERT_EQ(annotations, states[i]) << "seed " << seed;
      ASSERT_TRUE(history.Undo(&annotations).has_value());
    }
    EXPECT_EQ(annotations, states[0]);
    for (size_t i = 1; i < states.size(); ++i) {
      ASSERT_TRUE(history.Redo(&annotations).has_value());
      ASSERT_EQ(annotations, states[i]) << "seed " << seed;
    }
  }
}

// Four frames with probe poses (frame 2's INVALID) and stylus poses.
TrackedSequence FourFrames() {
  TrackedSequence sequence;
  sequence.width = 640;
  sequence.height = 480;
  for (int i = 0; i < 4; ++i) {
    TrackedFrame frame;
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topRightCorner<3, 1>() = Eigen::Vector3d(10.0 * i, 1.0 / 3.0, -2.5);
    pose.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(0.1 * i + 0.05, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    frame.SetTransform(kTrackerFromProbe, pose,
                       i == 2 ? TransformStatus::kInvalid : TransformStatus::kOk);
    Eigen::Matrix4d stylus = Eigen::Matrix4d::Identity();
    stylus.topRightCorner<3, 1>() = Eigen::Vector3d(100, 0, i);
    frame.SetTransform(kTrackerFromStylus, stylus);
    sequence.frames.push_back(frame);
  }
  return sequence;
}

TEST(AnnotatedPointsTest, PointsCarryTheirFramesPosesAndTheTip) {
  const TrackedSequence sequence = FourFrames();
  FrameAnnotations annotations = {{0, Point(100.125, 200.375)}, {1, Skipped()},
                                  {2, Point(5, 5)}, {3, Point(320.5, 10.0625)}};
  const AnnotatedTrackedPoints plain = TrackedPointsFromAnnotations(sequence, annotations, std::nullopt);
  ASSERT_EQ(plain.points.size(), 2u);
  EXPECT_EQ(plain.frames_without_pose, std::vector<int>{2});
  EXPECT_EQ(plain.points[0].frame, 0);
  EXPECT_EQ(plain.points[0].u, 100.125);
  EXPECT_EQ(plain.points[1].v, 10.0625);
  EXPECT_MATRIX_NEAR(plain.points[1].tracker_from_probe, *sequence.frames[3].Pose(kTrackerFromProbe), 0);
  EXPECT_FALSE(plain.points[0].tip_in_tracker.has_value());
  EXPECT_FALSE(plain.points[0].tracker_from_phantom.has_value());

  const AnnotatedTrackedPoints pointer =
      TrackedPointsFromAnnotations(sequence, annotations, Eigen::Vector3d(0, 0, 150));
  ASSERT_EQ(pointer.points.size(), 2u);
  ASSERT_TRUE(pointer.points[1].tip_in_tracker.has_value());
  EXPECT_MATRIX_NEAR(*pointer.points[1].tip_in_tracker, Eigen::Vector3d(100, 0, 153), 1e-12);
}

TEST(AnnotatedPointsTest, PointsCsvRoundTripIsExact) {
  const TrackedSequence sequence = FourFrames();
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> pixel(0, 479);
  FrameAnnotations annotations;
  for (int frame : {0, 1, 3}) annotations[frame] = Point(pixel(random), pixel(random));
  annotations[3].Place({"second", pixel(random), pixel(random), false});
  const std::string path = testing::TempDir("annotated_points") + "/points.csv";
  WritePointsCsv(TrackedPointsFromAnnotations(sequence, annotations, std::nullopt).points, path);
  const FrameAnnotations back = AnnotationsFromTrackedPoints(ReadPointsCsv(path), sequence, path);
  EXPECT_EQ(back, annotations);  // bit-exact u, v
}

void ExpectRefused(const TrackedPoints& points, const std::string& what) {
  try {
    AnnotationsFromTrackedPoints(points, FourFrames(), "p.csv");
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("p.csv"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(AnnotatedPointsTest, PointsOfOtherDataAreRefusedWithTheRowNamed) {
  const TrackedSequence sequence = FourFrames();
  const TrackedPoints good =
      TrackedPointsFromAnnotations(sequence, {{0, Point(1, 2)}, {1, Point(3, 4)}}, std::nullopt).points;
  TrackedPoints no_frame = good;
  no_frame[1].frame = -1;
  ExpectRefused(no_frame, "row 2: no frame");
  TrackedPoints beyond = good;
  beyond[0].frame = 9;
  ExpectRefused(beyond, "row 1: frame 9 is beyond the sequence's 4 frames");
  TrackedPoints moved = good;
  moved[1].tracker_from_probe(0, 3) += 0.01;
  ExpectRefused(moved, "row 2: ProbeToTracker differs from frame 1's");
  TrackedPoints invalid_pose = good;
  invalid_pose[1].frame = 2;  // INVALID in the sequence
  ExpectRefused(invalid_pose, "row 2: ProbeToTracker differs from frame 2's");
  TrackedPoints twice = good;
  twice[1] = twice[0];
  ExpectRefused(twice, "row 2: a second point on frame 0");
}

}  // namespace
}  // namespace uscal
