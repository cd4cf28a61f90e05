// uscal-studio: the desktop application (cli.md):
//   uscal-studio [--version] [--demo] [--session FILE] [--read-only]
//                [--screenshot FILE.png [--screenshot-step STEP] [--plus-data DIR]]
//                [--bench-live [--bench-phantom P] [--bench-seconds S] [--bench-frame-rate R]
//                 [--bench-size WxH]]
// The session (--session FILE, default: the user's data folder) is restored when it exists,
// autosaved into once data is loaded, and locked against a second window; --read-only opens
// a locked one without asking. --demo opens on the embedded default, a simulated Cambridge
// scan (no files, no hardware), unless a session was restored. --screenshot walks the demo
// to STEP, writes a PNG of the window and exits (without a session unless one is given).
// --bench-live live-calibrates the simulated source in the Live tab, prints the frames shown
// and the pipeline's figures (app/studio_demo/live_bench.h; `uscal bench live` runs it) and
// exits, without a session unless one is given.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "app/studio_demo/demo_workflow.h"
#include "app/studio_demo/live_bench.h"
#include "app/version.h"
#include "core/util/resource_paths.h"
#include "ui/main_window.h"
#include "ui/surface_format.h"

namespace {

QString DefaultSessionPath() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(folder);
  return folder + "/autosave-session.json";
}

// Qt's X11 platform takes "-session ID" and "--session ID" for its own session management
// and removes them from argv (QGuiApplication), so ours is taken out of argv before the
// QApplication sees it, in every form: --session FILE, --session=FILE, -session FILE.
// Returns false (with `error`) for a --session without its FILE.
bool TakeSessionArgument(int* argc, char** argv, std::optional<std::string>* session,
                         std::string* error) {
  std::vector<char*> kept;
  for (int i = 0; i < *argc; ++i) {
    const char* arg = argv[i];
    const char* name = arg[0] == '-' && arg[1] == '-' ? arg + 2 : arg[0] == '-' ? arg + 1 : nullptr;
    if (i == 0 || name == nullptr || std::strncmp(name, "session", 7) != 0 ||
        (name[7] != '\0' && name[7] != '=')) {
      kept.push_back(argv[i]);
    } else if (name[7] == '=') {
      *session = std::string(name + 8);
    } else if (i + 1 < *argc) {
      *session = std::string(argv[++i]);
    } else {
      *error = "--session needs a FILE";
      return false;
    }
  }
  if (session->has_value() && (*session)->empty()) {
    *error = "--session needs a FILE";
    return false;
  }
  for (size_t i = 0; i < kept.size(); ++i) argv[i] = kept[i];
  *argc = static_cast<int>(kept.size());
  argv[*argc] = nullptr;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (uscal::app::PrintVersionIfAsked(argc, argv, "uscal-studio")) return 0;  // no display needed
  std::optional<std::string> session_argument;
  std::string argument_error;
  if (!TakeSessionArgument(&argc, argv, &session_argument, &argument_error)) {
    std::fprintf(stderr, "uscal-studio: %s\n", argument_error.c_str());
    return 2;
  }
  uscal::ui::SetDefaultSurfaceFormat();  // before the QApplication (vtk-qt6.md)
  QApplication application(argc, argv);
  QApplication::setApplicationName("uscal-studio");
  QApplication::setOrganizationName("uscal");
  QApplication::setWindowIcon(
      QIcon(QString::fromStdString(uscal::ResourcePath("icons/uscal.png"))));

  QCommandLineParser parser;
  parser.setApplicationDescription("uscal-studio: calibration of tracked freehand 3-D ultrasound probes");
  parser.addHelpOption();
  parser.addOption({"version", "Print the version and exit."});  // answered before the display
  const QCommandLineOption demo("demo", "Open on the embedded simulated Cambridge scan, unless a "
                                "session is restored.");
  // Documented here; taken out of argv above, before Qt's platform could take it.
  const QCommandLineOption session("session", "The session: restored when FILE exists, "
                                   "autosaved into (default: the user's data folder).", "FILE");
  const QCommandLineOption read_only("read-only", "When the session is open in another "
                                     "uscal-studio, open it read-only without asking.");
  const QCommandLineOption screenshot("screenshot", "Write a PNG of the window and exit.", "FILE.png");
  const QCommandLineOption step("screenshot-step",
                                "Demo step to picture: " + uscal::ui::DemoStepNames() + " (default load).",
                                "STEP", "load");
  const QCommandLineOption export_path("export", "Where the demo's export step writes (default: "
                                       "beside the screenshot).", "FILE.xml");
  const QCommandLineOption plus_data("plus-data", "Where the plus-* screenshot steps find PLUS's "
                                     "fCal 2.0 test data (default ../shared/data).", "DIR",
                                     "../shared/data");
  const QCommandLineOption bench_live("bench-live", "Live-calibrate the simulated source in the "
                                      "Live tab, print frames shown, solves and latencies, exit.");
  const QCommandLineOption bench_phantom("bench-phantom", "--bench-live's phantom: cambridge "
                                         "or single-wall.", "P", "cambridge");
  const QCommandLineOption bench_seconds("bench-seconds", "--bench-live's scan length.", "S", "20");
  const QCommandLineOption bench_rate("bench-frame-rate", "--bench-live's frames/s.", "R", "30");
  const QCommandLineOption bench_size("bench-size", "--bench-live's image size.", "WxH", "820x616");
  parser.addOptions({demo, session, read_only, screenshot, step, export_path, plus_data,
                     bench_live, bench_phantom, bench_seconds, bench_rate, bench_size});
  parser.process(application);
  uscal::ui::LiveBenchOptions bench;
  if (parser.isSet(bench_live)) {
    bool seconds_ok = false, rate_ok = false, width_ok = false, height_ok = false;
    const QStringList size = parser.value(bench_size).split('x');
    bench.phantom = parser.value(bench_phantom);
    bench.seconds = parser.value(bench_seconds).toDouble(&seconds_ok);
    bench.frame_rate = parser.value(bench_rate).toDouble(&rate_ok);
    if (size.size() == 2) {
      bench.width = size[0].toInt(&width_ok);
      bench.height = size[1].toInt(&height_ok);
    }
    QString why;
    if (!seconds_ok) why = "--bench-seconds: '" + parser.value(bench_seconds) + "' is not a number";
    if (!rate_ok) why = "--bench-frame-rate: '" + parser.value(bench_rate) + "' is not a number";
    if (!width_ok || !height_ok) why = "--bench-size: '" + parser.value(bench_size) + "' is not WxH";
    if (!why.isEmpty() || !bench.IsValid(&why)) {
      std::fprintf(stderr, "uscal-studio: %s\n", qPrintable(why));
      return 2;
    }
  }

  const auto target = uscal::ui::ParseDemoStep(parser.value(step));
  if (!target) {
    std::fprintf(stderr, "uscal-studio: --screenshot-step: '%s' is not one of %s\n",
                 qPrintable(parser.value(step)), qPrintable(uscal::ui::DemoStepNames()));
    return 2;
  }
  uscal::ui::MainWindow window;
  // A screenshot or bench run starts from scratch: it neither restores nor overwrites the
  // user's autosave unless a session is named.
  using Outcome = uscal::ui::SessionKeeper::Outcome;
  Outcome outcome = Outcome::kStarted;
  if (session_argument || (!parser.isSet(screenshot) && !parser.isSet(bench_live))) {
    const QString path =
        session_argument ? QString::fromStdString(*session_argument) : DefaultSessionPath();
    outcome = window.OpenSession(path, parser.isSet(read_only) ? uscal::ui::WhenLocked::kOpenReadOnly
                                                               : uscal::ui::WhenLocked::kAsk);
    if (outcome == Outcome::kLocked) {
      std::fprintf(stderr, "uscal-studio: %s is open in %s; not opened\n", qPrintable(path),
                   qPrintable(uscal::ui::SessionKeeper::LockHolder(path)));
      return 1;
    }
    std::fprintf(stderr, "uscal-studio: session %s%s: %s\n", qPrintable(path),
                 window.session_read_only() ? " (read-only)" : "",
                 outcome == Outcome::kRestored ? "restoring" : "new");
  }
  window.show();

  if (parser.isSet(bench_live)) {
    auto* run = new uscal::ui::LiveBench(&window, bench, &window);
    QObject::connect(run, &uscal::ui::LiveBench::finished, &window,
                     [](int exit_code) { QApplication::exit(exit_code); });
    QTimer::singleShot(0, run, &uscal::ui::LiveBench::Start);
  } else if (parser.isSet(screenshot)) {
    const QString png = parser.value(screenshot);
    const QString xml = parser.isSet(export_path)
                            ? parser.value(export_path)
                            : QFileInfo(png).absolutePath() + "/demo_probe_from_image.xml";
    auto* workflow = new uscal::ui::DemoWorkflow(&window, *target, xml, &window);
    workflow->SetPlusDataFolder(parser.value(plus_data));
    QObject::connect(workflow, &uscal::ui::DemoWorkflow::finished, &window,
                     [&window, png](bool ok, const QString& message) {
                       const bool saved = window.grab().save(png);
                       std::fprintf(stderr, "uscal-studio: %s; screenshot %s %s\n", qPrintable(message),
                                    qPrintable(png), saved ? "written" : "NOT written");
                       QApplication::exit(ok && saved ? 0 : 1);
                     });
    QTimer::singleShot(0, workflow, &uscal::ui::DemoWorkflow::Start);
  } else if (parser.isSet(demo) && outcome == Outcome::kStarted) {
    window.LoadSimulatedScan();
  }
  return application.exec();
}
