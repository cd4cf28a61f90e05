#include "ui/scene3d_widget.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QTest>
#include <iostream>

namespace uscal::ui {
namespace {

// Counts pixels that differ clearly from the background colour of the view.
int ForegroundPixels(const QImage& image) {
  const QColor background = image.pixelColor(1, 1);
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
              std::abs(c.blue() - background.blue()) > 60) {
        ++count;
      }
    }
  }
  return count;
}

// The scan plane faces the default camera (it lies in z = 0), so its translucent face
// covers thousands of pixels.
CalibrationScene OneScanPlaneAndAWire() {
  CalibrationScene scene;
  scene.scan_planes.push_back(
      {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(40, 0, 0), Eigen::Vector3d(40, 30, 0),
        Eigen::Vector3d(0, 30, 0)}});
  scene.phantom_wires.push_back({Eigen::Vector3d(-20, -20, 15), Eigen::Vector3d(60, 20, 15)});
  scene.feature_points = {Eigen::Vector3d(20, 0, 15)};
  return scene;
}

TEST(Scene3DWidgetTest, RendersTheSceneIntoTheQt6Widget) {
  Scene3DWidget view;
  view.resize(320, 240);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  const int empty = ForegroundPixels(view.grabFramebuffer());
  view.SetScene(OneScanPlaneAndAWire());
  const QImage image = view.grabFramebuffer();
  EXPECT_EQ(image.width(), 320);
  // The translucent face is most of them: without it (translucent geometry dropped, as
  // depth peeling with multisampling did) the wire, the point and the axes give about 400.
  EXPECT_GT(ForegroundPixels(image), empty + 3000) << "the scan plane and wire were not drawn";
  std::cout << "foreground pixels: " << ForegroundPixels(image) << " (empty view " << empty
            << ")\n";
}

TEST(Scene3DWidgetTest, DraggingTheMouseRotatesTheView) {
  Scene3DWidget view;
  view.resize(320, 240);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.SetScene(OneScanPlaneAndAWire());
  const QImage before = view.grabFramebuffer();
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(160, 120));
  for (int x = 165; x <= 260; x += 5) {
    QMouseEvent move(QEvent::MouseMove, QPointF(x, 120), view.mapToGlobal(QPointF(x, 120)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
  }
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(260, 120));
  const QImage after = view.grabFramebuffer();
  EXPECT_NE(before, after) << "a left drag should rotate the camera";
}

}  // namespace
}  // namespace uscal::ui
