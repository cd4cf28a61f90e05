// The conveniences of issue 18: automatic window/level with its reset and readout, the ROI
// typed as numbers, wire dots labelled in the order clicked, and the Live tab's labelled
// address field, queued Record while connecting, the end of a source and its refusal, and
// a record folder that exists.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include "tests/ui/gui_test_support.h"
#include "ui/annotation_workspace.h"
#include "ui/elided_label.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

TEST(StudioConveniencesTest, WindowLevelIsAutomaticWithReadoutAndReset) {
  ImageView view;
  view.resize(400, 300);
  view.show();
  // A dark image: grey levels 10 to 59, as the water-tank recording's.
  GrayImage image(200, 100);
  for (int v = 0; v < 100; ++v) {
    for (int u = 0; u < 200; ++u) image.mutable_data()[v * 200 + u] = static_cast<uint8_t>(10 + u % 50);
  }
  view.SetImage(image);
  EXPECT_TRUE(view.automatic_window());
  EXPECT_NEAR(view.level() - view.window() / 2, 10, 1);
  EXPECT_NEAR(view.level() + view.window() / 2, 59, 1);
  EXPECT_NE(view.WindowLevelText().indexOf("automatic"), -1);
  QTest::mousePress(&view, Qt::RightButton, Qt::NoModifier, QPoint(200, 150));
  QTest::mouseMove(&view, QPoint(260, 120));
  QTest::mouseRelease(&view, Qt::RightButton, Qt::NoModifier, QPoint(260, 120));
  EXPECT_FALSE(view.automatic_window());
  EXPECT_NE(view.WindowLevelText().indexOf("by hand"), -1);
  QTest::keyClick(&view, Qt::Key_A);
  EXPECT_TRUE(view.automatic_window());
  EXPECT_NEAR(view.level() + view.window() / 2, 59, 1);
}

TEST(StudioConveniencesTest, RoiIsTypedAsNumbers) {
  MainWindow window;
  window.show();
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  auto* x = Find<QSpinBox>(window, "roiX");
  auto* y = Find<QSpinBox>(window, "roiY");
  auto* w = Find<QSpinBox>(window, "roiWidth");
  auto* h = Find<QSpinBox>(window, "roiHeight");
  const RectangleRoi shown = window.controller()->session().document().roi->rectangle;
  EXPECT_EQ(x->value(), shown.x);
  EXPECT_EQ(h->value(), shown.height);
  ASSERT_TRUE(x->isEnabled());
  x->setValue(225);
  y->setValue(40);
  w->setValue(350);
  h->setValue(400);
  const RoiShape& roi = *window.controller()->session().document().roi;
  EXPECT_EQ(roi.kind, RoiKind::kRectangle);
  EXPECT_EQ(roi.rectangle.x, 225);
  EXPECT_EQ(roi.rectangle.y, 40);
  EXPECT_EQ(roi.rectangle.width, 350);
  EXPECT_EQ(roi.rectangle.height, 400);
  // Past the 640 x 480 image: cut at its border (typing the origin first, then the size,
  // as PLUS writes them, never has a step refused).
  h->setValue(5000);
  EXPECT_EQ(window.controller()->session().document().roi->rectangle.height, 480 - 40);
  EXPECT_EQ(h->value(), 480 - 40);
}

TEST(StudioConveniencesTest, WireDotsTakeTheNextWireInOrderAndRelabel) {
  MainWindow window;
  window.show();
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  const CalibrationSessionComponent& session = window.controller()->session();
  const std::vector<std::string> wires = session.points().WireNames();
  ASSERT_GE(wires.size(), 3u);
  auto* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  workspace->SetCurrentFrame(2);
  EXPECT_EQ(workspace->NextWire(), wires[0]);
  const QString hint = Find<ElidedLabel>(window, "annotationFrameLine")->full_text();
  EXPECT_NE(hint.indexOf(QString("next dot: wire %1 (1 of").arg(QString::fromStdString(wires[0]))),
            -1) << hint.toStdString();
  for (int i = 0; i < 3; ++i) {
    QTest::mouseClick(workspace->view(), Qt::LeftButton, Qt::NoModifier,
                      testing::WidgetPoint(workspace->view(), 100 + 50 * i, 200));
  }
  const FrameAnnotation& annotation = session.document().annotations.at(2);
  ASSERT_EQ(annotation.points.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto point = std::find_if(annotation.points.begin(), annotation.points.end(),
                                    [&](const AnnotatedPoint& p) { return p.label == wires[i]; });
    ASSERT_NE(point, annotation.points.end()) << wires[i];
    EXPECT_NEAR(point->u, 100 + 50 * i, 1.5) << "clicked in order, labelled in order";
  }
  EXPECT_EQ(workspace->NextWire(), wires.size() > 3 ? wires[3] : std::string())
      << "the next unlabelled wire, none when every wire has its dot";
  // A relabel: the first wire chosen by hand, clicked again elsewhere.
  workspace->ChooseNextWire(wires[0]);
  QTest::mouseClick(workspace->view(), Qt::LeftButton, Qt::NoModifier,
                    testing::WidgetPoint(workspace->view(), 400, 300));
  const FrameAnnotation& after = session.document().annotations.at(2);
  const auto first = std::find_if(after.points.begin(), after.points.end(),
                                  [&](const AnnotatedPoint& p) { return p.label == wires[0]; });
  ASSERT_NE(first, after.points.end());
  EXPECT_NEAR(first->u, 400, 1.5);
  EXPECT_EQ(after.points.size(), 3u);
}

TEST(StudioConveniencesTest, LiveFieldsQueuedRecordAndTheEndOfTheSource) {
  MainWindow window;
  window.show();
  window.ShowTab(MainWindow::Tab::kLive);
  EXPECT_EQ(Find<QLabel>(window, "liveSourceAddressLabel")->text(), "phantom");
  const QString folder = QFileInfo(Find<QLineEdit>(window, "liveRecordingPath")->text()).path();
  EXPECT_TRUE(QDir(folder).exists()) << folder.toStdString();
  const QString recording = QDir::tempPath() + "/uscal_live_queued.igs.mha";
  Find<QLineEdit>(window, "liveRecordingPath")->setText(recording);
  Find<QDoubleSpinBox>(window, "liveSpeed")->setValue(50);
  QTest::mouseClick(Find<QPushButton>(window, "liveConnectButton"), Qt::LeftButton);
  // Record pressed while connecting is kept and starts once connected.
  auto* record = Find<QPushButton>(window, "liveRecordButton");
  if (window.live_controller()->state() == AcquisitionState::kConnecting) {
    ASSERT_TRUE(record->isEnabled());
    QTest::mouseClick(record, Qt::LeftButton);
    EXPECT_NE(Find<QLabel>(window, "liveMessageLabel")->text().indexOf("as soon as"), -1);
    EXPECT_TRUE(QTest::qWaitFor(
        [&] { return window.live_controller()->state() == AcquisitionState::kRecording; }, 60000));
  }
  // The simulated source ends (530 frames at 50 x real time): a state of the acquisition
  // component, with its words, in which the component refuses Record.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window.live_controller()->state() == AcquisitionState::kSourceEnded; },
      120000));
  auto* state = Find<QLabel>(window, "liveStateLabel");
  ASSERT_TRUE(QTest::qWaitFor([&] { return state->text().indexOf("SourceEnded") != -1; }, 5000));
  EXPECT_NE(state->text().indexOf("the source has ended"), -1) << state->text().toStdString();
  EXPECT_FALSE(record->isEnabled());
  auto* message = Find<QLabel>(window, "liveMessageLabel");
  message->clear();
  window.live_controller()->RequestStartRecording(recording);
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return message->text().indexOf("not possible now (state SourceEnded)") != -1; }, 5000))
      << message->text().toStdString();
  EXPECT_NE(message->text().indexOf("the source has ended"), -1) << message->text().toStdString();
  QFile::remove(recording);
}

}  // namespace
}  // namespace uscal::ui
