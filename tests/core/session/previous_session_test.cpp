// Session files written by the previous version of the session (one machine for every
// phantom, before the split into a shell and its workflows) still open: the two files in
// data/ were autosaved by it, a calibrated Cambridge-phantom session with its detected lines
// and a calibrated cross-wire session with its clicks and their undo history. The layout did
// not change (version 2), so nothing needs migrating; each reopens to the step it had
// reached with the calibration it had.
#include <gtest/gtest.h>

#include "core/session/calibration_session_component.h"
#include "core/session/session_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

std::string PreviousSession(const std::string& name) {
  return std::string(USCAL_SOURCE_DIR) + "/tests/core/session/data/" + name;
}

void ExpectReopensCalibrated(const std::string& path, Phantom phantom) {
  const SessionDocument saved = ReadSessionFile(path);
  ASSERT_TRUE(saved.result.has_value());
  EXPECT_EQ(saved.state, "Calibrated");
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestOpenSession(path)) << session.last_error();
  ASSERT_EQ(session.state(), SessionState::kCalibrated) << session.last_error();
  EXPECT_EQ(session.document().phantom, phantom);
  EXPECT_EQ(session.annotating(), !IsPlanePhantom(phantom));
  // Calibrating the same features with the same options gives the saved calibration.
  EXPECT_MATRIX_NEAR(session.calibration().report()->probe_from_image.Matrix4(),
                     saved.result->probe_from_image, 1e-9);
  EXPECT_NEAR(session.calibration().report()->rms_mm, saved.result->rms_mm, 1e-9);
}

TEST(PreviousSessionTest, APlaneSessionOfThePreviousVersionReopensCalibrated) {
  const std::string path = PreviousSession("cambridge_calibrated_v2.json");
  ExpectReopensCalibrated(path, Phantom::kCambridge);
  EXPECT_FALSE(ReadSessionFile(path).lines.empty());
}

TEST(PreviousSessionTest, APointTargetSessionOfThePreviousVersionReopensWithItsHistory) {
  const std::string path = PreviousSession("cross_wire_calibrated_v2.json");
  ExpectReopensCalibrated(path, Phantom::kCrossWire);
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  ASSERT_TRUE(session.RequestOpenSession(path));
  const int points = session.points().Progress().points;
  EXPECT_GT(points, 10);
  ASSERT_TRUE(session.points().CanUndo());
  ASSERT_TRUE(session.points().RequestUndo()) << session.last_error();
  EXPECT_EQ(session.state(), SessionState::kFeaturesReady) << "an edit makes it stale";
  ASSERT_TRUE(session.points().RequestRedo());
  EXPECT_EQ(session.points().Progress().points, points);
}

}  // namespace
}  // namespace uscal
