// Killing uscal-studio mid-annotation loses no click that was saved, and leaves a readable
// session (issue 8): this test runs its own binary again as a child that annotates a
// simulated cross-wire scan by synthetic mouse clicks. The session autosaves in the background
// (one write going on and the newest state waiting), so the clicks made while a write runs
// are on disk only when the next write ends: the child reports each click on stdout once the
// autosave is idle again. After some clicks the parent kills the child with SIGKILL (no
// chance to save anything more), reopens the session file and finds every reported click
// there with its exact coordinates, and a new window reopens the session with them.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QProcess>
#include <QPushButton>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <random>
#include <sstream>

#include "core/session/session_file.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/annotation_workspace.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

constexpr const char* kChildSessionVariable = "USCAL_ANNOTATION_CHILD_SESSION";
constexpr int kClicksBeforeKill = 8;

struct ReportedClick {
  int frame;
  double u, v;
};

// The child: annotates until killed. Skipped unless the parent started it.
TEST(AnnotationKillTest, ChildAnnotatesUntilKilled) {
  const char* session_path = std::getenv(kChildSessionVariable);
  if (session_path == nullptr) GTEST_SKIP() << "the child of KilledMidAnnotationLosesNoClick";
  MainWindow window;
  window.controller()->session().SetAutosavePath(session_path);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findText("cross-wire"));
  QTest::mouseClick(Find<QPushButton>(window, "simulateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  const CalibrationSessionComponent& session = window.controller()->session();
  AnnotationWorkspace* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  std::mt19937_64 random(21);
  std::normal_distribution<double> noise(0, 0.5);
  for (int frame = 0;; frame = (frame + 1) % session.frame_count()) {
    const FeatureTruth& truth = session.truth()->features[frame];
    if (truth.points.empty()) continue;
    workspace->SetCurrentFrame(frame);
    const double u = truth.points[0].x() + noise(random) + (frame % 3);  // new positions each round
    const double v = truth.points[0].y() + noise(random);
    QTest::mouseClick(workspace->view(), Qt::LeftButton, Qt::NoModifier,
                      testing::WidgetPoint(workspace->view(), u, v));
    const AnnotatedPoint& point = session.document().annotations.at(frame).points.at(0);
    ASSERT_TRUE(QTest::qWaitFor([&] { return !session.autosave_in_progress(); }, 30000));
    std::printf("CLICK %d %.17g %.17g\n", frame, point.u, point.v);
    std::fflush(stdout);
    QTest::qWait(20);  // the event loop runs between clicks, as for a user
  }
}

TEST(AnnotationKillTest, KilledMidAnnotationLosesNoClick) {
  const std::string dir = ::uscal::testing::TempDir("gui_annotation_kill");
  const std::string session_path = dir + "/session.json";
  QProcess child;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert(kChildSessionVariable, QString::fromStdString(session_path));
  child.setProcessEnvironment(environment);
  child.start(QCoreApplication::applicationFilePath(),
              {"--gtest_filter=AnnotationKillTest.ChildAnnotatesUntilKilled"});
  ASSERT_TRUE(child.waitForStarted(30000));

  std::vector<ReportedClick> clicks;
  std::string pending;
  while (static_cast<int>(clicks.size()) < kClicksBeforeKill) {
    ASSERT_TRUE(child.waitForReadyRead(120000)) << "the child stopped: "
                                                << child.readAllStandardError().toStdString();
    pending += child.readAllStandardOutput().toStdString();
    for (size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
      std::istringstream line(pending.substr(0, end));
      std::string word;
      ReportedClick click{};
      if (line >> word && word == "CLICK" && line >> click.frame >> click.u >> click.v) clicks.push_back(click);
    }
  }
  ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
  ASSERT_TRUE(child.waitForFinished(30000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

  // Every reported click is what the file must hold: each was reported once written, and
  // the clicks after it went to other frames (the scan has far more than kClicksBeforeKill).
  const SessionDocument saved = ReadSessionFile(session_path);
  std::map<int, ReportedClick> last;
  for (const ReportedClick& click : clicks) last[click.frame] = click;
  ASSERT_EQ(last.size(), clicks.size());
  for (const auto& [frame, click] : last) {
    ASSERT_EQ(saved.annotations.count(frame), 1u) << "frame " << frame;
    const AnnotatedPoint& point = saved.annotations.at(frame).points.at(0);
    EXPECT_EQ(point.u, click.u) << "frame " << frame;
    EXPECT_EQ(point.v, click.v) << "frame " << frame;
  }

  // A new window reopens the session with every click.
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.controller()->session().RequestOpenSession(session_path));
  ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady)) << window.controller()->session().last_error();
  for (const auto& [frame, click] : last) {
    EXPECT_EQ(window.controller()->session().document().annotations.at(frame).points.at(0).u, click.u);
  }
  EXPECT_TRUE(Find<AnnotationWorkspace>(window, "annotationWorkspace")->isVisible());
}

}  // namespace
}  // namespace uscal::ui
