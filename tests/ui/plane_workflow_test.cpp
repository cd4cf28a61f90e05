// The whole plane workflow through the window, from the demo to an exported XML, checked
// against the command line on the same simulated data: `uscal simulate`, `uscal
// detect-lines`, `uscal calibrate` must give the matrix the GUI exported, and `uscal info`
// must read the GUI's file back with that matrix.
#include <gtest/gtest.h>

#include <QPushButton>

#include "core/io/igstk_xml.h"
#include "core/session/session_file.h"
#include "devices/igtl_framer.h"
#include "devices/tcp_connection.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"
#include "ui/export_panel.h"
#include "ui/scene3d_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;
using testing::RunUscal;

// The matrix lines `uscal info` prints for a calibration (after "probe_from_image").
std::string MatrixLines(const std::string& info) {
  const size_t start = info.find("\nprobe_from_image (");
  EXPECT_NE(start, std::string::npos) << info;
  return start == std::string::npos ? "" : info.substr(start);
}

// Connects to 127.0.0.1:port as Slicer's OpenIGTLinkIF would and returns the first TRANSFORM
// (its device name, its matrix); an empty name when none came within 5 s.
std::pair<std::string, Eigen::Matrix4d> FirstTransformFrom(int port) {
  std::string error;
  const auto connection = TcpConnection::Connect("127.0.0.1", port, 2, &error);
  EXPECT_NE(connection, nullptr) << error;
  const DeviceThread never_stopped;
  IgtlFramer framer(1 << 20);
  std::vector<unsigned char> chunk(4096);
  size_t received = 0;
  while (connection && connection->ReadSome(chunk.data(), chunk.size(), 5, never_stopped, &received,
                                            &error) == TcpConnection::ReadResult::kOk) {
    framer.Append(chunk.data(), received);
    while (auto event = framer.Next()) {
      const auto* message = std::get_if<IgtlFramedMessage>(&*event);
      if (message == nullptr || message->header.type != "TRANSFORM") continue;
      const IgtlContent content = DecodeIgtlMessage(message->header, message->body);
      return {content.device, std::get<IgtlTransform>(content.value).matrix};
    }
  }
  return {"", Eigen::Matrix4d::Zero()};
}

TEST(PlaneWorkflowTest, DemoToExportedXmlMatchesTheCommandLine) {
  const std::string dir = ::uscal::testing::TempDir("gui_plane_workflow");
  const QString gui_xml = QString::fromStdString(dir + "/gui_probe_from_image.xml");
  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  // 1. The default data source: the simulated Cambridge scan (seed 1, demo size).
  QTest::mouseClick(Find<QPushButton>(window, "simulateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded));
  // 2-3. The default ROI and parameters; detect all frames.
  QTest::mouseClick(Find<QPushButton>(window, "detectAllButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kFeaturesReady))
      << window.controller()->session().last_error();
  // 4. Calibrate (off the GUI thread), then the results and the 3-D view have it.
  QTest::mouseClick(Find<QPushButton>(window, "calibrateButton"), Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated))
      << window.controller()->session().last_error();
  EXPECT_FALSE(window.controller()->session().calibration().Scene().scan_planes.empty());
  // "Send to Slicer": an OpenIGTLink client gets ImageToProbe, the calibration's matrix.
  SendToSlicerWidget* slicer = window.findChild<SendToSlicerWidget*>();
  ASSERT_TRUE(Find<QPushButton>(window, "sendToSlicerButton")->isEnabled());
  ASSERT_TRUE(slicer->StartSending(0));
  const auto [device, matrix] = FirstTransformFrom(slicer->sending_port());
  EXPECT_EQ(device, "ImageToProbe");
  EXPECT_MATRIX_NEAR(matrix, window.controller()->session().document().result->probe_from_image,
                     1e-5);
  slicer->StopSending();
  // 5. Export (the file dialog is the only part skipped).
  ASSERT_TRUE(Find<ExportPanel>(window, "exportPanel")->ExportTo(gui_xml));
  EXPECT_EQ(window.controller()->session().state(), SessionState::kExported);
  // The autosave writes in the background: the newest state lands shortly after.
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return ReadSessionFile(dir + "/session.json").state == "Exported"; }, 10000));

  // The same data through the command line.
  const CalibrationSessionComponent& session = window.controller()->session();
  const SimulationOptions& simulated = session.document().source.simulation;
  const RectangleRoi& roi = session.document().roi->rectangle;
  const QString seq = QString::fromStdString(dir + "/demo.igs.mha");
  const QString lines = QString::fromStdString(dir + "/demo_lines.csv");
  const QString cli_xml = QString::fromStdString(dir + "/cli_probe_from_image.xml");
  RunUscal({"simulate", "--phantom", "cambridge", "--frames", QString::number(simulated.frames),
            "--seed", QString::number(simulated.seed), "--out", seq});
  RunUscal({"detect-lines", seq, "--roi",
            QString("%1,%2,%3,%4").arg(roi.x).arg(roi.y).arg(roi.width).arg(roi.height), "--out",
            lines});
  RunUscal({"calibrate", "--phantom", "cambridge", "--sequence", seq, "--lines", lines, "--out",
            cli_xml});

  const PrecomputedTransform gui = ReadPrecomputedTransformXml(gui_xml.toStdString());
  const PrecomputedTransform cli = ReadPrecomputedTransformXml(cli_xml.toStdString());
  EXPECT_MATRIX_NEAR(gui.affine, cli.affine, 1e-9);
  EXPECT_NEAR(gui.estimation_error, cli.estimation_error, 1e-9);
  EXPECT_MATRIX_NEAR(gui.affine, session.calibration().report()->probe_from_image.Affine(), 1e-9);
  // `uscal info` reads the GUI's file back with the CLI's matrix.
  EXPECT_EQ(MatrixLines(RunUscal({"info", gui_xml})), MatrixLines(RunUscal({"info", cli_xml})));
}

}  // namespace
}  // namespace uscal::ui
