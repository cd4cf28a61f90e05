// The detector panel is bound to the session's LineDetectorOptions, and every change of a
// parameter shows at once in the overlay on the image.
#include <gtest/gtest.h>

#include <cmath>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"
#include "ui/frame_browser_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

class DetectorOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    window_.LoadSimulatedScan();
    ASSERT_TRUE(WaitForState(window_, SessionState::kFramesLoaded));
  }
  MainWindow window_;
};

TEST_F(DetectorOverlayTest, ChangingNRedrawsTheOverlayWithThatManyScanLines) {
  const auto& overlay = Find<ImageView>(window_, "imageView")->detection();
  ASSERT_TRUE(overlay.has_value());
  EXPECT_EQ(overlay->scan_lines.size(), 40u);
  Find<QSpinBox>(window_, "detectorN")->setValue(17);
  EXPECT_EQ(window_.controller()->session().document().line_detector.num_scan_lines, 17);
  ASSERT_TRUE(Find<ImageView>(window_, "imageView")->detection().has_value());
  EXPECT_EQ(Find<ImageView>(window_, "imageView")->detection()->scan_lines.size(), 17u);
  EXPECT_NE(Find<QLabel>(window_, "previewVerdict")->text().indexOf("of m 17"), -1)
      << Find<QLabel>(window_, "previewVerdict")->text().toStdString();
}

TEST_F(DetectorOverlayTest, AStrictFractionRejectsTheFrameAndSaysWhy) {
  // p = 1 with d = 0.1 pixel: on most frames speckle moves some edge point further than
  // that (on a few every edge lies within 0.1 pixel of the line); the first such frame shows
  // the rejection and its reason.
  Find<QDoubleSpinBox>(window_, "detectorDistance")->setValue(0.1);
  Find<QDoubleSpinBox>(window_, "detectorFraction")->setValue(1.0);
  const auto& overlay = Find<ImageView>(window_, "imageView")->detection();
  for (int frame = 0; frame < 20 && overlay.has_value() && overlay->accepted; ++frame) {
    Find<FrameBrowserWidget>(window_, "frameBrowser")->SetCurrentFrame(frame);
  }
  ASSERT_TRUE(overlay.has_value());
  ASSERT_FALSE(overlay->accepted) << "every one of the first 20 frames was accepted with p = 1, d = 0.1";
  EXPECT_EQ(overlay->reason, "low_consensus");
  EXPECT_NE(Find<QLabel>(window_, "previewVerdict")->text().indexOf("rejected (low_consensus)"), -1);
  // An invalid value is refused by the session and the widget shows the session's value.
  auto* sigma = Find<QDoubleSpinBox>(window_, "detectorSigma");
  Find<QSpinBox>(window_, "detectorN")->setValue(1000);  // more scan lines than ROI columns
  EXPECT_EQ(Find<QSpinBox>(window_, "detectorN")->value(), 40);
  EXPECT_NE(window_.banner_text().indexOf("n (scan lines)"), -1) << window_.banner_text().toStdString();
  EXPECT_DOUBLE_EQ(sigma->value(), 2.0);
}

TEST_F(DetectorOverlayTest, AStrictTiltLimitRejectsATiltedLineAndStillDrawsIt) {
  // A limit below the demo frame's own tilt rejects it as too steep; the line stays drawn.
  const auto& overlay = Find<ImageView>(window_, "imageView")->detection();
  ASSERT_TRUE(overlay.has_value() && overlay->has_line);
  const double tilt = overlay->tilt_deg;
  ASSERT_GT(tilt, 1.5) << "the demo frame's line is level: no limit below its tilt to try";
  Find<QDoubleSpinBox>(window_, "detectorMaxTilt")->setValue(std::floor(tilt) - 0.5);
  EXPECT_DOUBLE_EQ(window_.controller()->session().document().line_detector.max_tilt_deg,
                   std::floor(tilt) - 0.5);
  ASSERT_TRUE(overlay.has_value());
  EXPECT_FALSE(overlay->accepted);
  EXPECT_EQ(overlay->reason, "too_steep");
  EXPECT_TRUE(overlay->has_line);
  EXPECT_NE(Find<QLabel>(window_, "previewVerdict")->text().indexOf("rejected (too_steep)"), -1);
  Find<QDoubleSpinBox>(window_, "detectorMaxTilt")->setValue(90);
  EXPECT_TRUE(Find<ImageView>(window_, "imageView")->detection()->accepted);
}

TEST_F(DetectorOverlayTest, AnotherRandomFrameShowsThatFramesDetection) {
  const int before = Find<FrameBrowserWidget>(window_, "frameBrowser")->current_frame();
  QTest::mouseClick(Find<QPushButton>(window_, "randomFrameButton"), Qt::LeftButton);
  const int frame = window_.controller()->session().document().sample_frame;
  EXPECT_EQ(Find<FrameBrowserWidget>(window_, "frameBrowser")->current_frame(), frame);
  if (frame == before) GTEST_SKIP() << "the seeded choice picked the same frame";
  std::string why;
  const auto expected = window_.controller()->session().plane().PreviewDetection(frame, &why);
  ASSERT_TRUE(expected.has_value()) << why;
  ASSERT_TRUE(Find<ImageView>(window_, "imageView")->detection().has_value());
  EXPECT_DOUBLE_EQ(Find<ImageView>(window_, "imageView")->detection()->end1.y(), expected->end1.y());
}

}  // namespace
}  // namespace uscal::ui
