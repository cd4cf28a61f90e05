// Requests the state does not allow: the buttons are disabled from the session's state, and
// a request sent anyway (a script, a shortcut) is refused and shown in words.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>

#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

TEST(InvalidRequestTest, CalibrateBeforeDetectionIsDisabledRefusedAndShown) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* calibrate = Find<QPushButton>(window, "calibrateButton");
  auto* detect = Find<QPushButton>(window, "detectAllButton");
  EXPECT_FALSE(calibrate->isEnabled());
  EXPECT_FALSE(detect->isEnabled());  // no data yet
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  EXPECT_TRUE(detect->isEnabled());
  EXPECT_FALSE(calibrate->isEnabled());
  EXPECT_FALSE(Find<QPushButton>(window, "exportButton")->isEnabled());

  EXPECT_FALSE(window.controller()->session().calibration().RequestCalibrate());
  EXPECT_EQ(window.controller()->session().state(), SessionState::kFramesLoaded);
  EXPECT_EQ(window.banner_text(),
            "Calibrating is not possible now: detect the lines first (Detect all).");
  EXPECT_EQ(Find<QLabel>(window, "stateLabel")->text(), "Session: FramesLoaded");
  // The refusal is in the log panel too, with the state and input names.
  QTest::qWait(50);  // log lines arrive through queued calls
  EXPECT_NE(window.findChild<QWidget*>("logPanel")
                ->property("plainText")
                .toString()
                .indexOf("rejected input RequestCalibrate in state FramesLoaded"),
            -1);
}

TEST(InvalidRequestTest, ButtonsFollowTheStateWhileDetecting) {
  MainWindow window;
  window.show();
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  QTest::mouseClick(Find<QPushButton>(window, "detectAllButton"), Qt::LeftButton);
  // While the job runs (or as soon as it ended) the buttons say what is possible.
  if (window.controller()->session().state() == SessionState::kDetecting) {
    EXPECT_TRUE(Find<QPushButton>(window, "cancelDetectionButton")->isEnabled());
    EXPECT_FALSE(Find<QPushButton>(window, "detectAllButton")->isEnabled());
    EXPECT_FALSE(Find<QPushButton>(window, "simulateButton")->isEnabled());
  }
  ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady));
  EXPECT_TRUE(Find<QPushButton>(window, "calibrateButton")->isEnabled());
  EXPECT_FALSE(Find<QPushButton>(window, "cancelDetectionButton")->isEnabled());
}

}  // namespace
}  // namespace uscal::ui
