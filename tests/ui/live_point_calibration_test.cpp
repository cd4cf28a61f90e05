// The Live tab's live calibration of point phantoms (issue 20, item 1): the simulated
// cross-wire's suggestion drawn over the live image with "press space or the pedal to
// confirm", one confirmation by the space key, kept in the points CSV beside the recording;
// the shared fCal 2.0 N-wire recording played as a live source with PLUS's config, its
// labelled dots over the image and a calibration by the N-wire engine. Screenshots of both
// are saved in the test's folder.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QFile>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>

#include "core/io/points_csv.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/live_point_overlay.h"
#include "ui/live_source_form.h"
#include "ui/live_view_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;

constexpr int kTimeoutMs = 120000;

// The window on a new session in `dir`, the Live tab's calibration page, the source
// `kind` at `address` connected, recording to `recording`.
void Connect(MainWindow& window, const std::string& dir, LiveSourceKind kind,
             const std::string& address, const std::string& recording) {
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();  // the space bar is a shortcut of the active window's Live tab
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  ASSERT_NE(window.OpenSession(QString::fromStdString(dir + "/session.json"),
                               WhenLocked::kOpenReadOnly),
            SessionKeeper::Outcome::kLocked);
  window.ShowTab(MainWindow::Tab::kLive);
  Find<QTabWidget>(window, "liveDetailTabs")->setCurrentIndex(1);
  auto* kinds = Find<QComboBox>(window, "liveSourceKind");
  kinds->setCurrentIndex(kinds->findData(static_cast<int>(kind)));
  Find<QLineEdit>(window, "liveSourceAddress")->setText(QString::fromStdString(address));
  Find<QDoubleSpinBox>(window, "liveSpeed")->setValue(1);
  Find<QLineEdit>(window, "liveRecordingPath")->setText(QString::fromStdString(recording));
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return Find<QPushButton>(window, "liveCalibrateButton")->isEnabled(); }, kTimeoutMs));
}

void StartLive(MainWindow& window, const char* phantom, const std::string& definition = "") {
  Find<QComboBox>(window, "liveCalibratePhantom")->setCurrentText(phantom);
  Find<QLineEdit>(window, "liveCalibrateDefinition")->setText(QString::fromStdString(definition));
  QTest::mouseClick(Find<QPushButton>(window, "liveCalibrateButton"), Qt::LeftButton);
  ASSERT_NE(window.live_calibration_controller()->state(), LiveState::kIdle)
      << Find<QLabel>(window, "liveMessageLabel")->text().toStdString();
}

void StopLive(MainWindow& window) {
  QTest::mouseClick(Find<QPushButton>(window, "liveStopButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window.live_calibration_controller()->state() == LiveState::kStopped; },
      kTimeoutMs));
}

TEST(LivePointCalibrationGuiTest, TheSpaceKeyConfirmsTheCrossWireSuggestionOnScreen) {
  const std::string dir = ::uscal::testing::TempDir("gui_live_cross_wire");
  const std::string recording = dir + "/live.igs.mha";
  MainWindow window;
  Connect(window, dir, LiveSourceKind::kSimulated, "cross-wire", recording);
  StartLive(window, "cross-wire");
  LiveCalibrationController* live = window.live_calibration_controller();
  auto* overlay = Find<LivePointOverlay>(window, "livePointOverlay");
  // A frame with a suggestion on screen: drawn with the words that say what to do.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return overlay->frame() && !overlay->frame()->suggestions.empty(); }, kTimeoutMs));
  EXPECT_TRUE(overlay->Caption().startsWith("press space or the pedal to confirm"))
      << overlay->Caption().toStdString();
  EXPECT_EQ(live->status().frames_with_features, 0) << "nothing counts until confirmed";
  // The space key, with the live view focused, at once (the simulated scan lasts 1.8 s): one
  // point confirmed, on disk at once.
  auto* view = Find<LiveViewWidget>(window, "liveView");
  view->setFocus();
  QTest::keyClick(view, Qt::Key_Space);
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->status().frames_with_features == 1; }, 5000))
      << Find<QLabel>(window, "liveMessageLabel")->text().toStdString();
  window.grab().save(QString::fromStdString(dir + "/live-cross-wire-suggestion.png"));
  EXPECT_EQ(ReadPointsCsv(dir + "/live.points.csv").size(), 1u);
  EXPECT_EQ(window.live_controller()->stats().triggers, 0)
      << "the space bar confirmed, it did not fire the capture trigger";
  StopLive(window);
  EXPECT_EQ(live->status().frames_with_features, 1);
}

TEST(LivePointCalibrationGuiTest, TheFCalRecordingShowsLabelledDotsAndCalibratesLive) {
  USCAL_REQUIRE_SHARED_DATA(source, "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha");
  USCAL_REQUIRE_SHARED_DATA(config, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const std::string dir = ::uscal::testing::TempDir("gui_live_n_wire");
  MainWindow window;
  Connect(window, dir, LiveSourceKind::kPlayback, source, dir + "/live.igs.mha");
  StartLive(window, "wire", config);
  LiveCalibrationController* live = window.live_calibration_controller();
  auto* overlay = Find<LivePointOverlay>(window, "livePointOverlay");
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return overlay->frame() && overlay->frame()->wires.ok(); }, kTimeoutMs));
  EXPECT_EQ(overlay->Caption().toStdString(), "9 labelled dots");
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->status().precision_mm.has_value(); },
                              kTimeoutMs));
  EXPECT_EQ(live->status().engine, "N-wire, point-to-wire");
  window.grab().save(QString::fromStdString(dir + "/live-n-wire-dots.png"));
  StopLive(window);
  EXPECT_EQ(static_cast<long long>(ReadPointsCsv(dir + "/live.points.csv").size()),
            9 * live->status().frames_with_features);
  // The calibration and its report are kept beside the recording, as for the planes.
  EXPECT_TRUE(QFile::exists(QString::fromStdString(dir + "/live.calibration.xml")));
  EXPECT_TRUE(QFile::exists(QString::fromStdString(dir + "/live.live.json")));
}

}  // namespace
}  // namespace uscal::ui
