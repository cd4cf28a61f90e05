#pragma once
// Helpers of the GUI tests: waiting for the session (its jobs run on worker threads and
// report through the event loop), placing the mouse on image pixels, running the CLI.
#include <gtest/gtest.h>

#include <QPoint>
#include <QProcess>
#include <QStringList>
#include <QTest>
#include <string>

#include "core/session/calibration_session_component.h"
#include "ui/image_view.h"
#include "ui/main_window.h"

namespace uscal::ui::testing {

// Runs the event loop until the session is in `state` (or `timeout_ms` passed).
inline bool WaitForState(MainWindow& window, SessionState state, int timeout_ms = 60000) {
  return QTest::qWaitFor([&] { return window.controller()->session().state() == state; },
                         timeout_ms);
}

// The widget position of image pixel (u, v) in the view.
inline QPoint WidgetPoint(const ImageView* view, double u, double v) {
  return view->ImageToWidget().map(QPointF(u, v)).toPoint();
}

// A button of the window by object name (the names are set where the buttons are built).
template <typename Widget>
Widget* Find(MainWindow& window, const char* name) {
  return window.findChild<Widget*>(name);
}

// Runs the uscal CLI built beside the tests; returns its stdout, fails the test on exit != 0.
inline std::string RunUscal(const QStringList& arguments) {
  QProcess process;
  process.start(QString(USCAL_BINARY_DIR) + "/app/uscal", arguments);
  EXPECT_TRUE(process.waitForFinished(300000));
  const std::string err = process.readAllStandardError().toStdString();
  EXPECT_EQ(process.exitCode(), 0) << "uscal " << arguments.join(' ').toStdString() << ": " << err;
  return process.readAllStandardOutput().toStdString();
}

}  // namespace uscal::ui::testing
