// A layout that stays put (issue 18): the panes keep their widths when their content
// changes (the image does not move under the cursor, the buttons do not move under the
// mouse), the window's least size fits a 1366 x 768 screen in every state, every tab is in
// sight without scroll arrows at 1366 and 1920 pixels, and elided text has its whole
// content in a tooltip.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QTabBar>
#include <QTabWidget>

#include "tests/ui/gui_test_support.h"
#include "ui/annotation_workspace.h"
#include "ui/elided_label.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

// The least window the layout can take: below this Qt would grow the window.
QSize LeastSize(MainWindow& window) { return window.minimumSizeHint().expandedTo(window.minimumSize()); }

TEST(StudioLayoutTest, PanesKeepTheirWidthsWhileAnnotating) {
  MainWindow window;
  window.resize(1366, 768);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  auto* open_sequence = Find<QPushButton>(window, "openSequenceButton");
  const QPoint button_at = open_sequence->mapTo(&window, QPoint(0, 0));
  // Choosing a wire phantom changes the wires line: the buttons stay where they were.
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  QTest::qWait(50);
  EXPECT_EQ(open_sequence->mapTo(&window, QPoint(0, 0)), button_at);
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kCrossWire)));
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  auto* splitter = Find<QSplitter>(window, "mainSplitter");
  auto* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  QTest::qWait(50);
  const QList<int> sizes = splitter->sizes();
  const CalibrationSessionComponent& session = window.controller()->session();
  // Each frame's line says something else (its point, its suggestion, its score).
  for (int frame = 0; frame < std::min(session.frame_count(), 12); ++frame) {
    workspace->SetCurrentFrame(frame);
    QTest::mouseClick(workspace->view(), Qt::LeftButton, Qt::NoModifier,
                      testing::WidgetPoint(workspace->view(), 100 + 7 * frame, 90 + 3 * frame));
    QTest::qWait(10);
    ASSERT_EQ(splitter->sizes(), sizes) << "frame " << frame;
  }
  EXPECT_EQ(window.size(), QSize(1366, 768));
}

TEST(StudioLayoutTest, LeastSizeFitsTheSmallScreenInEveryState) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QSize small(1366, 768 - 60);  // less a title bar and a task bar
  EXPECT_LE(LeastSize(window).width(), small.width());
  EXPECT_LE(LeastSize(window).height(), small.height());
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  QTest::mouseClick(Find<QPushButton>(window, "detectAllButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady));
  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated));
  QTest::qWait(50);
  EXPECT_LE(LeastSize(window).width(), small.width()) << "calibrated";
  EXPECT_LE(LeastSize(window).height(), small.height()) << "calibrated";
  // The window never outgrows the screen.
  const QRect screen = window.screen()->availableGeometry();
  EXPECT_LE(window.frameGeometry().width(), screen.width());
  EXPECT_LE(window.frameGeometry().height(), screen.height());
}

TEST(StudioLayoutTest, EveryTabIsInSightWithoutScrollArrows) {
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    MainWindow window;
    window.resize(size);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* tabs = Find<QTabWidget>(window, "resultTabs");
    EXPECT_FALSE(tabs->usesScrollButtons());
    const QTabBar* bar = tabs->tabBar();
    for (int i = 0; i < bar->count(); ++i) {
      EXPECT_LE(bar->tabRect(i).right(), bar->width()) << size.width() << ": " << i;
      EXPECT_FALSE(bar->tabText(i).isEmpty());
    }
    window.ShowTab(MainWindow::Tab::kEvaluation);
    EXPECT_EQ(tabs->currentWidget()->objectName(), "evaluationPanel");
    EXPECT_EQ(window.current_tab(), MainWindow::Tab::kEvaluation);
  }
}

// The workflow steps scroll vertically (never sideways) and every state brings its next
// action into sight, at 1366 x 768 and at 1920 x 1080.
bool InSight(QScrollArea* steps, QWidget* widget) {
  const QRect shown(widget->mapTo(steps->viewport(), QPoint(0, 0)), widget->size());
  return steps->viewport()->rect().contains(shown);
}

TEST(StudioLayoutTest, StepsScrollToTheNextAction) {
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    MainWindow window;
    window.resize(size);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* steps = Find<QScrollArea>(window, "workflowSteps");
    EXPECT_EQ(steps->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
    window.LoadSimulatedScan();
    ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
    QTest::qWait(20);
    EXPECT_TRUE(InSight(steps, Find<QPushButton>(window, "detectAllButton"))) << size.height();
    QTest::mouseClick(Find<QPushButton>(window, "detectAllButton"), Qt::LeftButton);
    ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady));
    QTest::qWait(20);
    EXPECT_TRUE(InSight(steps, Find<QPushButton>(window, "calibrateButton"))) << size.height();
    QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
    ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated));
    QTest::qWait(20);
    EXPECT_TRUE(InSight(steps, Find<QPushButton>(window, "exportButton"))) << size.height();
  }
}

TEST(StudioLayoutTest, ElidedTextHasItsWholeContentInATooltip) {
  ElidedLabel label;
  label.resize(80, 20);
  label.show();
  const QString text = "Frame 12 of 40: 1 point(s) at (320.50, 200.25), clicked | no suggestion";
  label.SetFullText(text);
  EXPECT_TRUE(label.elided());
  EXPECT_EQ(label.toolTip(), text);
  EXPECT_LE(label.minimumSizeHint().width(), 1) << "a long text must not widen its pane";
  label.resize(2000, 20);
  QTest::qWait(10);
  EXPECT_FALSE(label.elided());
  EXPECT_TRUE(label.toolTip().isEmpty());
}

}  // namespace
}  // namespace uscal::ui
