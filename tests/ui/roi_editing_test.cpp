// Drawing and editing the ROI with synthetic mouse events on the running window.
#include <gtest/gtest.h>

#include <QPushButton>

#include "core/simulation/demo_scans.h"
#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;
using testing::WidgetPoint;

class RoiEditingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    window_.LoadSimulatedScan();
    ASSERT_TRUE(WaitForState(window_, SessionState::kFramesLoaded))
        << window_.controller()->session().last_error();
    view_ = Find<ImageView>(window_, "imageView");
  }

  const RoiShape& Roi() { return *window_.controller()->session().document().roi; }

  MainWindow window_;
  ImageView* view_ = nullptr;
};

TEST_F(RoiEditingTest, DrawingARectangleWithTheMouseSetsTheSessionRoi) {
  QTest::mouseClick(Find<QPushButton>(window_, "roiRectangleButton"), Qt::LeftButton);
  QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, WidgetPoint(view_, 99.5, 79.5));
  QTest::mouseMove(view_, WidgetPoint(view_, 300, 250));
  QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, WidgetPoint(view_, 499.5, 399.5));
  const RoiShape& roi = Roi();
  ASSERT_EQ(roi.kind, RoiKind::kRectangle);
  // The view maps pixels to screen points at about 1.3 screen pixels per image pixel.
  EXPECT_NEAR(roi.rectangle.x, 100, 1);
  EXPECT_NEAR(roi.rectangle.y, 80, 1);
  EXPECT_NEAR(roi.rectangle.width, 400, 2);
  EXPECT_NEAR(roi.rectangle.height, 320, 2);
  EXPECT_EQ(view_->roi_editor().tool(), RoiTool::kEdit);  // back to editing handles
  // The overlay follows the new ROI: its scan lines lie inside it.
  ASSERT_TRUE(view_->detection().has_value());
  for (const ScanLineResult& scan : view_->detection()->scan_lines) {
    EXPECT_GE(scan.x, roi.rectangle.x);
    EXPECT_LT(scan.x, roi.rectangle.x + roi.rectangle.width);
  }
}

TEST_F(RoiEditingTest, ClickingThePolygonsVerticesAndDoubleClickingClosesIt) {
  QTest::mouseClick(Find<QPushButton>(window_, "roiPolygonButton"), Qt::LeftButton);
  const std::vector<Eigen::Vector2d> corners = {{60, 40}, {580, 50}, {600, 440}, {40, 430}};
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier,
                      WidgetPoint(view_, corners[i].x(), corners[i].y()));
  }
  const QPoint last = WidgetPoint(view_, corners.back().x(), corners.back().y());
  QTest::mouseClick(view_, Qt::LeftButton, Qt::NoModifier, last);
  QTest::mouseDClick(view_, Qt::LeftButton, Qt::NoModifier, last);
  const RoiShape& roi = Roi();
  ASSERT_EQ(roi.kind, RoiKind::kPolygon);
  ASSERT_EQ(roi.polygon.size(), 4u);
  for (size_t i = 0; i < corners.size(); ++i) {
    EXPECT_LT((roi.polygon[i] - corners[i]).norm(), 1.5) << i;
  }
}

TEST_F(RoiEditingTest, DraggingAHandleResizesAndAnOutsideDragIsRefused) {
  const RoiShape before = Roi();  // the default rectangle
  const Eigen::Vector2d corner = before.Handles()[2];  // bottom-right
  QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, WidgetPoint(view_, corner.x(), corner.y()));
  QTest::mouseMove(view_, WidgetPoint(view_, corner.x() - 30, corner.y() - 20));
  QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier,
                      WidgetPoint(view_, corner.x() - 60, corner.y() - 40));
  EXPECT_NEAR(Roi().rectangle.width, before.rectangle.width - 60, 2);
  EXPECT_NEAR(Roi().rectangle.height, before.rectangle.height - 40, 2);
  EXPECT_EQ(Roi().rectangle.x, before.rectangle.x);
  // Beyond the image: the session refuses, says why, and the view shows its ROI again.
  const RoiShape resized = Roi();
  const Eigen::Vector2d moved = resized.Handles()[2];
  QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, WidgetPoint(view_, moved.x(), moved.y()));
  QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, WidgetPoint(view_, 700, 520));
  EXPECT_EQ(Roi().rectangle.width, resized.rectangle.width);
  EXPECT_NE(window_.banner_text().indexOf("inside the 640 x 480 image"), -1)
      << window_.banner_text().toStdString();
  EXPECT_EQ(view_->roi_editor().shape()->rectangle.width, resized.rectangle.width);
}

}  // namespace
}  // namespace uscal::ui
