// Step 2's suggestion settings for point targets: changing the least score or the dot size
// through the boxes searches every frame again, off the GUI thread, and the session keeps
// the values.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>

#include "core/session/session_file.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

// Waits until every frame was searched and returns how many have a suggestion.
int SuggestedFrames(MainWindow& window) {
  const CalibrationSessionComponent& session = window.controller()->session();
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return session.points().suggested_frame_count() == session.frame_count(); }, 60000));
  int with = 0;
  for (int frame = 0; frame < session.frame_count(); ++frame) {
    with += session.points().Suggestion(frame) ? 1 : 0;
  }
  return with;
}

TEST(SuggestionOptionsTest, TheBoxesTuneTheSuggestionsAndTheSessionKeepsThem) {
  const std::string dir = ::uscal::testing::TempDir("gui_suggestion_options");
  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kCrossWire)));
  window.LoadSimulatedScan();
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  const int by_default = SuggestedFrames(window);
  ASSERT_GT(by_default, 0);
  auto* score = Find<QDoubleSpinBox>(window, "suggestionMinScore");
  auto* size = Find<QDoubleSpinBox>(window, "suggestionSigma");
  ASSERT_TRUE(score->isEnabled());
  EXPECT_EQ(score->value(), PointTargetDetectorOptions().min_score);

  score->setValue(10000);  // nothing scores that
  EXPECT_EQ(window.controller()->session().document().point_detector.min_score, 10000);
  EXPECT_EQ(SuggestedFrames(window), 0);
  const int frames = window.controller()->session().frame_count();
  const QString none = QString("Suggestions: 0 of %1 frames have one").arg(frames);
  auto* status = Find<QLabel>(window, "suggestionStatus");
  EXPECT_TRUE(QTest::qWaitFor([&] { return status->text() == none; }, 10000))
      << status->text().toStdString();

  score->setValue(PointTargetDetectorOptions().min_score);
  size->setValue(4.0);
  EXPECT_GT(SuggestedFrames(window), 0);
  const CalibrationSessionComponent& session = window.controller()->session();
  EXPECT_EQ(session.document().point_detector.sigma, 4.0);
  EXPECT_TRUE(QTest::qWaitFor(  // the autosave writes in the background
      [&] { return ReadSessionFile(dir + "/session.json").point_detector.sigma == 4.0; }, 10000));
}

}  // namespace
}  // namespace uscal::ui
