// uscal-studio: the desktop application (cli.md):
//   uscal-studio [--demo] [--session FILE] [--screenshot FILE.png [--screenshot-step STEP]]
// --demo opens on the embedded default, a simulated Cambridge scan (no files, no hardware).
// --session FILE opens that session if it exists and autosaves into it on every change
// (default: the user's data folder). --screenshot walks the demo to STEP, writes a PNG of
// the window and exits.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>

#include "app/version.h"
#include "core/util/resource_paths.h"
#include "ui/data_source_widget.h"
#include "ui/demo_workflow.h"
#include "ui/main_window.h"
#include "ui/surface_format.h"

namespace {

QString DefaultSessionPath() {
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(folder);
  return folder + "/autosave-session.json";
}

}  // namespace

int main(int argc, char** argv) {
  if (uscal::app::PrintVersionIfAsked(argc, argv, "uscal-studio")) return 0;  // no display needed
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
  const QCommandLineOption demo("demo", "Open on the embedded simulated Cambridge scan.");
  const QCommandLineOption session("session", "Open FILE if it exists; autosave into it.", "FILE");
  const QCommandLineOption screenshot("screenshot", "Write a PNG of the window and exit.", "FILE.png");
  const QCommandLineOption step("screenshot-step",
                                "Demo step to picture: " + uscal::ui::DemoStepNames() + " (default load).",
                                "STEP", "load");
  const QCommandLineOption export_path("export", "Where the demo's export step writes (default: "
                                       "beside the screenshot).", "FILE.xml");
  parser.addOptions({demo, session, screenshot, step, export_path});
  parser.process(application);

  const auto target = uscal::ui::ParseDemoStep(parser.value(step));
  if (!target) {
    std::fprintf(stderr, "uscal-studio: --screenshot-step: '%s' is not one of %s\n",
                 qPrintable(parser.value(step)), qPrintable(uscal::ui::DemoStepNames()));
    return 2;
  }
  uscal::ui::MainWindow window;
  const QString session_path = parser.isSet(session) ? parser.value(session) : DefaultSessionPath();
  window.controller()->session().SetAutosavePath(session_path.toStdString());
  if (parser.isSet(session) && QFileInfo::exists(session_path)) {
    window.controller()->session().RequestOpenSession(session_path.toStdString());
  }
  window.show();

  if (parser.isSet(screenshot)) {
    const QString png = parser.value(screenshot);
    const QString xml = parser.isSet(export_path)
                            ? parser.value(export_path)
                            : QFileInfo(png).absolutePath() + "/demo_probe_from_image.xml";
    auto* workflow = new uscal::ui::DemoWorkflow(&window, *target, xml, &window);
    QObject::connect(workflow, &uscal::ui::DemoWorkflow::finished, &window,
                     [&window, png](bool ok, const QString& message) {
                       const bool saved = window.grab().save(png);
                       std::fprintf(stderr, "uscal-studio: %s; screenshot %s %s\n", qPrintable(message),
                                    qPrintable(png), saved ? "written" : "NOT written");
                       QApplication::exit(ok && saved ? 0 : 1);
                     });
    QTimer::singleShot(0, workflow, &uscal::ui::DemoWorkflow::Start);
  } else if (parser.isSet(demo) && window.controller()->session().state() == uscal::SessionState::kNoData) {
    window.data_source()->LoadSimulated();
  }
  return application.exec();
}
