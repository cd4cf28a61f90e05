// `uscal serve-calibration` as Slicer meets it: the built binary serving on 127.0.0.1 (a free
// port), pyigtl (PyPI, an implementation independent of ours) as the client. The transform
// must arrive under its name with the calibration's matrix, and again, changed, when a new
// calibration is written over the file. Bounded: the server stops after --duration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <sstream>

#include "core/io/calibration_file.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/devices/slow/pyigtl_peer.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

CalibrationRecord Calibration(double angle, double tx) {
  CalibrationRecord calibration;
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(angle, Eigen::Vector3d(0.2, -1, 0.5).normalized()).toRotationMatrix();
  calibration.probe_from_image.leftCols<3>() =
      rotation * Eigen::Vector3d(0.11, 0.12, 1).asDiagonal();
  calibration.probe_from_image.col(3) = Eigen::Vector3d(tx, -7.25, 31.5);
  calibration.error_mm = 0.4;
  return calibration;
}

Eigen::Matrix4d Homogeneous(const CalibrationRecord& calibration) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = calibration.probe_from_image;
  return m;
}

// "<device> m00 ... m33" -> the device and the matrix.
std::pair<std::string, Eigen::Matrix4d> ParseLine(const std::string& line) {
  std::istringstream in(line);
  std::pair<std::string, Eigen::Matrix4d> result;
  in >> result.first;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) in >> result.second(r, c);
  }
  return result;
}

TEST(ServeCalibrationTest, PyigtlReceivesImageToProbeAndItsUpdateWhenTheFileChanges) {
  std::string why;
  const std::string python = testing::PyigtlPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const std::string dir = testing::TempDir("serve_calibration");
  const CalibrationRecord first = Calibration(0.3, 12.5), second = Calibration(-0.7, -40.0);
  WriteCalibrationFile(first, CalibrationFormat::kIgstk, dir + "/cal.xml");
  WriteCalibrationFile(second, CalibrationFormat::kIgstk, dir + "/next.xml");

  const std::string command = std::string(USCAL_BINARY_DIR) + "/app/uscal serve-calibration " +
                              "--igtl-server 0 --duration 8 " + dir + "/cal.xml 2>" + dir +
                              "/err.txt";
  std::FILE* server = ::popen(command.c_str(), "r");
  ASSERT_NE(server, nullptr);
  char line[512] = {0};
  int port = 0;
  ASSERT_NE(std::fgets(line, sizeof(line), server), nullptr);
  ASSERT_EQ(std::sscanf(line, "listening on 127.0.0.1:%d", &port), 1) << line;

  const std::string client_command =
      python + " " + USCAL_SOURCE_DIR + "/tests/devices/slow/pyigtl_transform_client.py " +
      std::to_string(port) + " ImageToProbe " + dir + "/cal.xml " + dir + "/next.xml";
  std::FILE* client = ::popen(client_command.c_str(), "r");
  ASSERT_NE(client, nullptr);
  std::vector<std::string> received;
  while (std::fgets(line, sizeof(line), client) != nullptr) received.push_back(line);
  EXPECT_EQ(::pclose(client), 0);
  ::pclose(server);  // ends after --duration

  ASSERT_EQ(received.size(), 2u) << (received.empty() ? "" : received.back());
  const auto [name1, matrix1] = ParseLine(received[0]);
  const auto [name2, matrix2] = ParseLine(received[1]);
  EXPECT_EQ(name1, "ImageToProbe");
  EXPECT_EQ(name2, "ImageToProbe");
  // float32 on the wire.
  EXPECT_MATRIX_NEAR(matrix1, Homogeneous(first), 1e-5);
  EXPECT_MATRIX_NEAR(matrix2, Homogeneous(second), 1e-5);
}

TEST(ServeCalibrationTest, ABadFileOrAPortInUseIsOneLineAndExitCode2) {
  const std::string dir = testing::TempDir("serve_calibration_bad");
  testing::CliRun run =
      testing::RunUscal(dir, "serve-calibration --igtl-server 0 " + dir + "/none.xml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("none.xml"), std::string::npos) << run.err;
  WriteCalibrationFile(Calibration(0, 0), CalibrationFormat::kIgstk, dir + "/cal.xml");
  const testing::IgtlTestServer taken;  // listening on 127.0.0.1
  const std::string port = std::to_string(taken.port());
  run = testing::RunUscal(dir, "serve-calibration --igtl-server " + port + " " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cannot listen on 127.0.0.1:" + port + ": Address already in use"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace uscal
