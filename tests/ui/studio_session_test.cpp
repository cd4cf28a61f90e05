// Sessions are never lost (issue 18), shown on the real executable: app/uscal-studio is
// started with --session FILE and with --session=FILE on a cross-wire session, clicked on
// with xdotool (real X events, as a user), killed with SIGKILL mid-annotation and started
// again with the same command line; the file and the new instance hold every click. A
// second instance is refused the file (or opens it read-only), and an existing autosave is
// restored, never replaced, by a start without --session.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTest>
#include <csignal>
#include <string>

#include "core/session/session_file.h"
#include "core/simulation/demo_scans.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal::ui {
namespace {

constexpr int kClicks = 5;

QString StudioPath() { return QString(USCAL_BINARY_DIR) + "/app/uscal-studio"; }

bool HaveXdotool() { return !QStandardPaths::findExecutable("xdotool").isEmpty(); }

// Runs xdotool; its stdout, trimmed.
QString Xdotool(const QStringList& arguments) {
  QProcess process;
  process.start("xdotool", arguments);
  process.waitForFinished(30000);
  return QString::fromUtf8(process.readAllStandardOutput()).trimmed();
}

// A cross-wire scan to annotate, nothing annotated yet.
void WriteCrossWireSession(const std::string& path) {
  SessionDocument document;
  document.source.kind = DataSourceKind::kSimulated;
  document.source.simulation = DemoOptions(Phantom::kCrossWire);
  document.phantom = Phantom::kCrossWire;
  WriteSessionFile(document, path);
}

// The saved annotations (0 when the file is missing or unreadable at this instant).
int AnnotatedFrames(const std::string& path) {
  try {
    return static_cast<int>(ReadSessionFile(path).annotations.size());
  } catch (const InputError&) {
    return 0;
  }
}

bool WaitFor(const std::function<bool()>& condition, int timeout_ms = 60000) {
  return QTest::qWaitFor(condition, timeout_ms);
}

// One uscal-studio process with an isolated data and settings folder.
class Studio {
 public:
  Studio(const QString& home, const QStringList& arguments) {
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_DATA_HOME", home + "/data");
    environment.insert("XDG_CONFIG_HOME", home + "/config");
    environment.insert("QT_QPA_PLATFORM", "xcb");  // real X events
    process_.setProcessEnvironment(environment);
    process_.start(StudioPath(), arguments);
  }
  ~Studio() { Kill(); }
  // Waits for a line of stderr containing `text`.
  bool WaitForStderr(const QString& text) {
    return WaitFor([&] {
      stderr_ += QString::fromUtf8(process_.readAllStandardError());
      return stderr_.contains(text) || process_.state() == QProcess::NotRunning;
    }) && stderr_.contains(text);
  }
  // The id of the visible top-level window whose title contains `title`.
  QString WaitForWindow(const QString& title) {
    QString id;
    WaitFor([&] {
      id = Xdotool({"search", "--onlyvisible", "--pid", QString::number(process_.processId()),
                    "--name", title}).section('\n', 0, 0);
      return !id.isEmpty();
    });
    return id;
  }
  void Kill() {
    if (process_.state() == QProcess::NotRunning) return;
    ::kill(static_cast<pid_t>(process_.processId()), SIGKILL);
    process_.waitForFinished(30000);
  }
  const QString& standard_error() const { return stderr_; }
  QProcess& process() { return process_; }

 private:
  QProcess process_;
  QString stderr_;
};

// Clicks the middle of the image (the centre pane) and goes to the next frame, `count` times.
void ClickFrames(const QString& window, int count) {
  Xdotool({"windowmove", window, "0", "0"});
  Xdotool({"windowsize", window, "1600", "1000"});
  QTest::qWait(500);
  for (int i = 0; i < count; ++i) {
    Xdotool({"mousemove", "--window", window, "760", "420", "click", "1"});
    QTest::qWait(200);
    Xdotool({"key", "--clearmodifiers", "n"});
    QTest::qWait(300);
  }
}

void KillMidAnnotationAndRestart(const QString& home, const QStringList& arguments,
                                 const std::string& session) {
  {
    Studio studio(home, arguments);
    ASSERT_TRUE(studio.WaitForStderr("restoring")) << studio.standard_error().toStdString();
    const QString window = studio.WaitForWindow("session.json");
    ASSERT_FALSE(window.isEmpty()) << "no window";
    // Restored: the keeper writes the file again once the frames are loaded.
    ASSERT_TRUE(WaitFor([&] { return ReadSessionFile(session).state == "FramesLoaded"; }));
    ClickFrames(window, kClicks);
    ASSERT_TRUE(WaitFor([&] { return AnnotatedFrames(session) == kClicks; }, 10000))
        << AnnotatedFrames(session) << " clicks saved of " << kClicks;
    studio.Kill();  // SIGKILL: nothing more is written
    EXPECT_EQ(studio.process().exitStatus(), QProcess::CrashExit);
  }
  const SessionDocument killed = ReadSessionFile(session);
  ASSERT_EQ(static_cast<int>(killed.annotations.size()), kClicks);
  for (int frame = 0; frame < kClicks; ++frame) {
    EXPECT_EQ(killed.annotations.count(frame), 1u) << "frame " << frame;
  }

  // The same command line again: the session is restored (the stale lock of the killed
  // instance is taken over), and the new instance holds every click: one more click on
  // another frame saves all of them.
  Studio again(home, arguments);
  ASSERT_TRUE(again.WaitForStderr("restoring")) << again.standard_error().toStdString();
  const QString window = again.WaitForWindow("session.json");
  ASSERT_FALSE(window.isEmpty());
  ASSERT_TRUE(WaitFor([&] { return ReadSessionFile(session).state == "FeaturesReady"; }));
  EXPECT_EQ(AnnotatedFrames(session), kClicks);
  Xdotool({"windowmove", window, "0", "0"});
  Xdotool({"windowsize", window, "1600", "1000"});
  QTest::qWait(500);
  Xdotool({"mousemove", "--window", window, "760", "420", "click", "1"});
  Xdotool({"key", "--clearmodifiers", "u"});  // to the next unannotated frame
  QTest::qWait(300);
  Xdotool({"mousemove", "--window", window, "760", "420", "click", "1"});
  ASSERT_TRUE(WaitFor([&] { return AnnotatedFrames(session) == kClicks + 1; }, 10000))
      << AnnotatedFrames(session);
  const SessionDocument after = ReadSessionFile(session);
  for (const auto& [frame, annotation] : killed.annotations) {
    ASSERT_EQ(after.annotations.count(frame), 1u) << "frame " << frame;
    EXPECT_EQ(after.annotations.at(frame).points.at(0).u, annotation.points.at(0).u);
  }

  // A second instance with the same command line does not write the file: read-only on
  // request, otherwise it asks (the "Session in use" question) and writes nothing.
  const QByteArray before_second = [&] {
    QFile file(QString::fromStdString(session));
    file.open(QIODevice::ReadOnly);
    return file.readAll();
  }();
  {
    Studio second(home, arguments + QStringList{"--read-only"});
    EXPECT_TRUE(second.WaitForStderr("(read-only): restoring"))
        << second.standard_error().toStdString();
    EXPECT_FALSE(second.WaitForWindow("[read-only]").isEmpty());
  }
  {
    Studio second(home, arguments);
    EXPECT_FALSE(second.WaitForWindow("Session in use").isEmpty());
  }
  QFile file(QString::fromStdString(session));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_EQ(file.readAll(), before_second);
}

class StudioSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveXdotool()) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh)";
    if (qEnvironmentVariableIsEmpty("DISPLAY")) GTEST_SKIP() << "no X display (xvfb-run)";
  }
};

TEST_F(StudioSessionTest, SessionWithSpaceSurvivesKill) {
  const QString home = QString::fromStdString(::uscal::testing::TempDir("studio_session_space"));
  const std::string session = home.toStdString() + "/session.json";
  WriteCrossWireSession(session);
  KillMidAnnotationAndRestart(home, {"--session", QString::fromStdString(session)}, session);
}

TEST_F(StudioSessionTest, SessionWithEqualsSurvivesKill) {
  const QString home = QString::fromStdString(::uscal::testing::TempDir("studio_session_equals"));
  const std::string session = home.toStdString() + "/session.json";
  WriteCrossWireSession(session);
  KillMidAnnotationAndRestart(home, {"--session=" + QString::fromStdString(session)}, session);
}

// --session FILE for a file that does not exist yet: it is created once data is loaded.
TEST_F(StudioSessionTest, NewSessionFileIsCreated) {
  const QString home = QString::fromStdString(::uscal::testing::TempDir("studio_session_new"));
  const std::string session = home.toStdString() + "/new.json";
  Studio studio(home, {"--demo", "--session", QString::fromStdString(session)});
  ASSERT_TRUE(studio.WaitForStderr(": new")) << studio.standard_error().toStdString();
  EXPECT_TRUE(WaitFor([&] { return QFile::exists(QString::fromStdString(session)); }));
}

// Without --session: the last autosave is restored, even with --demo, never replaced.
TEST_F(StudioSessionTest, StartWithoutSessionRestoresTheAutosave) {
  const QString home = QString::fromStdString(::uscal::testing::TempDir("studio_session_default"));
  const QString folder = home + "/data/uscal/uscal-studio";
  QDir().mkpath(folder);
  const std::string autosave = (folder + "/autosave-session.json").toStdString();
  SessionDocument document;
  document.source.simulation = DemoOptions(Phantom::kCrossWire);
  document.phantom = Phantom::kCrossWire;
  document.annotations[3].points.push_back({"", 320.5, 200.25, false});
  WriteSessionFile(document, autosave);
  Studio studio(home, {"--demo"});
  ASSERT_TRUE(studio.WaitForStderr("restoring")) << studio.standard_error().toStdString();
  ASSERT_TRUE(WaitFor([&] { return ReadSessionFile(autosave).state == "FeaturesReady"; }));
  const SessionDocument restored = ReadSessionFile(autosave);
  ASSERT_EQ(restored.annotations.count(3), 1u);
  EXPECT_EQ(restored.annotations.at(3).points.at(0).u, 320.5);
  EXPECT_EQ(restored.phantom, Phantom::kCrossWire);
}

}  // namespace
}  // namespace uscal::ui
