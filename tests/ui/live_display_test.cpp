// What issue 20's speed work changed on screen: the renderer that puts a grey frame on the
// screen (box-filtered when shrunk, blocks when enlarged, through the window/level table),
// the image view's count of new frames painted (what `uscal bench live` reports), the Live
// tab's image in the window's centre, the 3-D view made only when its tab is first shown,
// the Live tab's ROI field taking the CLI's three shapes, and the Results' count of what a
// calibration used in the units of its observations.
#include <gtest/gtest.h>

#include <QLineEdit>
#include <QStackedWidget>
#include <QTabWidget>

#include "tests/ui/gui_test_support.h"
#include "ui/gray_image_renderer.h"
#include "ui/image_view.h"
#include "ui/live_calibration_panel.h"
#include "ui/results_panel.h"
#include "ui/scene3d_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;

GreyTable Identity() {
  GreyTable table;
  for (int i = 0; i < 256; ++i) table[i] = qRgb(i, i, i);
  return table;
}

// A 4 x 2 image with grey u * 10 + v * 100.
GrayImage Ramp() {
  GrayImage image(4, 2);
  for (int v = 0; v < 2; ++v) {
    for (int u = 0; u < 4; ++u) {
      image.mutable_data()[v * 4 + u] = static_cast<uint8_t>(u * 10 + v * 100);
    }
  }
  return image;
}

TEST(GrayImageRendererTest, ShrinkingAveragesTheCoveredPixelsThroughTheTable) {
  // Scale 0.5: pixel (u, v) centred at 0.5 u + 0.25, so screen pixel (0, 0) covers image
  // pixels u 0-1, v 0-1 and screen pixel (1, 0) u 2-3.
  QImage out;
  const QRect filled =
      RenderGrayImage(Ramp(), Identity(), 0.5, 0.25, 0.25, QRect(0, 0, 100, 100), &out);
  EXPECT_EQ(filled, QRect(0, 0, 2, 1));
  EXPECT_EQ(qRed(out.pixel(0, 0)), (0 + 10 + 100 + 110 + 2) / 4);
  EXPECT_EQ(qRed(out.pixel(1, 0)), (20 + 30 + 120 + 130 + 2) / 4);
  // The window/level table is applied to the average.
  GreyTable inverted;
  for (int i = 0; i < 256; ++i) inverted[i] = qRgb(255 - i, 255 - i, 255 - i);
  RenderGrayImage(Ramp(), inverted, 0.5, 0.25, 0.25, QRect(0, 0, 100, 100), &out);
  EXPECT_EQ(qRed(out.pixel(0, 0)), 255 - 55);
}

TEST(GrayImageRendererTest, EnlargingRepeatsPixelsAndClipsToTheTarget) {
  // Scale 3: pixel (u, v) covers screen [3u - 1.5 + 1.5, ...) = [3u, 3u + 3) with offset 1.5.
  QImage out;
  const QRect filled = RenderGrayImage(Ramp(), Identity(), 3, 1.5, 1.5, QRect(0, 0, 7, 100), &out);
  EXPECT_EQ(filled, QRect(0, 0, 7, 6));
  EXPECT_EQ(out.size(), QSize(7, 6));
  EXPECT_EQ(qRed(out.pixel(0, 0)), 0);
  EXPECT_EQ(qRed(out.pixel(2, 2)), 0);
  EXPECT_EQ(qRed(out.pixel(3, 0)), 10);
  EXPECT_EQ(qRed(out.pixel(6, 5)), 120);  // u 2, v 1
  // An image wholly outside the target fills nothing.
  EXPECT_TRUE(
      RenderGrayImage(Ramp(), Identity(), 3, 500, 1.5, QRect(0, 0, 7, 100), &out).isEmpty());
}

TEST(ImageViewPaintTest, CountsEachNewImageOnceWhenItIsPainted) {
  ImageView view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  const long long before = view.new_images_painted();
  view.SetImage(Ramp());
  view.repaint();
  EXPECT_EQ(view.new_images_painted(), before + 1);
  view.repaint();  // the same image again: no new frame shown
  EXPECT_EQ(view.new_images_painted(), before + 1);
  view.SetImage(Ramp());
  view.SetImage(Ramp());  // replaced before it was painted: never shown
  view.repaint();
  EXPECT_EQ(view.new_images_painted(), before + 2);
}

TEST(LiveDisplayTest, TheLiveImageTakesTheCentreWhileTheLiveTabIsShown) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* pane = Find<QWidget>(window, "liveImagePane");
  auto* session_image = Find<ImageView>(window, "imageView");
  window.ShowTab(MainWindow::Tab::kLive);
  EXPECT_TRUE(pane->isVisible());
  EXPECT_FALSE(session_image->isVisible());
  // As wide as the centre pane: more than the Live tab's own column.
  EXPECT_GT(Find<ImageView>(window, "liveImageView")->width(),
            Find<QWidget>(window, "liveView")->width() * 0.9);
  window.ShowTab(MainWindow::Tab::kResults);
  EXPECT_FALSE(pane->isVisible());
  EXPECT_TRUE(session_image->isVisible());
}

TEST(LiveDisplayTest, TheThreeDViewIsMadeOnlyWhenItsTabIsFirstShown) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.ShowTab(MainWindow::Tab::kLive);
  EXPECT_EQ(window.findChild<Scene3DWidget*>(), nullptr)
      << "an OpenGL widget makes Qt compose the whole window through OpenGL";
  window.ShowTab(MainWindow::Tab::kScene);
  EXPECT_NE(window.findChild<Scene3DWidget*>("sceneView"), nullptr);
}

TEST(LiveDisplayTest, TheRoiFieldTakesTheShapesOfTheCliFlags) {
  LiveCalibrationController controller;
  LiveCalibrationPanel panel(&controller);
  auto* field = panel.findChild<QLineEdit*>("liveCalibrateRoi");
  ASSERT_NE(field, nullptr);
  LiveCalibrationOptions options;
  QString why;
  field->setText("225, 40, 350, 510");
  ASSERT_TRUE(panel.Options(&options, &why)) << why.toStdString();
  EXPECT_EQ(options.detector.roi.description(), "rectangle 225,40,350,510");
  field->setText("100,50; 700,50; 400,600");
  ASSERT_TRUE(panel.Options(&options, &why)) << why.toStdString();
  EXPECT_EQ(panel.roi()->kind, RoiKind::kPolygon);
  field->setText("410,-40,60,600,-30,30");
  ASSERT_TRUE(panel.Options(&options, &why)) << why.toStdString();
  EXPECT_EQ(panel.roi()->kind, RoiKind::kSector);
  // Malformed and degenerate shapes are refused with the parser's words.
  field->setText("10, 20, 30");
  EXPECT_FALSE(panel.Options(&options, &why));
  EXPECT_TRUE(why.startsWith("ROI: expected X,Y,W,H (4 numbers)")) << why.toStdString();
  field->setText("0,0; 10,10; 0,10; 10,0");
  EXPECT_FALSE(panel.Options(&options, &why)) << "a self-crossing polygon";
  field->clear();
  EXPECT_TRUE(panel.Options(&options, &why));
  EXPECT_FALSE(panel.roi().has_value()) << "empty: the default";
}

// `uscal bench live` runs the real studio (Qt's offscreen platform here) and passes its
// figures on; no figure is judged for speed (that is the benchmark's, never a test's), but
// none may be missing, and no frame may be lost from the recording or the observations.
TEST(LiveBenchTest, TheCliRunsTheStudioAndNoFrameIsLost) {
  const std::string out = ::uscal::ui::testing::RunUscal(
      {"bench", "live", "--seconds", "3", "--platform", "offscreen"});
  const auto figure = [&out](const std::string& key) {
    const size_t at = out.find("\n" + key + ": ");
    EXPECT_NE(at, std::string::npos) << key << " missing in:\n" << out;
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + key.size() + 3));
  };
  for (const char* key : {"frames_shown_per_s", "solves_per_s", "solve_latency_mean",
                          "segmentation_latency_mean", "gui_longest_stall"}) {
    EXPECT_GE(figure(key), 0) << key;
  }
  EXPECT_GT(figure("frames_shown"), 0);
  EXPECT_GT(figure("frames_recorded"), 0);
  EXPECT_EQ(figure("frames_observed"), figure("frames_recorded"));
  EXPECT_EQ(figure("frames_lost"), 0);
}

TEST(ResultsWordingTest, CountsWhatWasUsedInTheUnitsOfTheObservations) {
  CalibrationReport plane;
  plane.equations = CalibrationMethod::kPlane;
  plane.inlier_mask = {1, 1, 0};
  for (int f = 0; f < 3; ++f) plane.residuals.push_back({f, 0.1, f < 2});
  EXPECT_EQ(ObservationsUsedText(plane).toStdString(), "2 of 3 frames used (a line each)");
  // An N-wire recording: three points a frame.
  CalibrationReport n_wire;
  n_wire.equations = CalibrationMethod::kPointTarget;
  for (int f = 0; f < 4; ++f) {
    for (int n = 0; n < 3; ++n) {
      const bool used = !(f == 3);  // the last frame's three points are outliers
      n_wire.residuals.push_back({f, 0.2, used});
      n_wire.inlier_mask.push_back(used);
    }
  }
  EXPECT_EQ(ObservationsUsedText(n_wire).toStdString(), "9 of 12 points used, from 3 of 4 frames");
  CalibrationReport cross_wire;
  cross_wire.equations = CalibrationMethod::kPointTarget;
  for (int f = 0; f < 5; ++f) {
    cross_wire.residuals.push_back({f, 0.2, true});
    cross_wire.inlier_mask.push_back(1);
  }
  EXPECT_EQ(ObservationsUsedText(cross_wire).toStdString(), "5 of 5 frames used (a point each)");
}

}  // namespace
}  // namespace uscal::ui
