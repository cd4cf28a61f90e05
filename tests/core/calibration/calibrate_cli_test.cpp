// `uscal calibrate` and `uscal pivot` end to end, as a user runs them (cli.md): simulate,
// write the points CSV (the true features plus click noise) or a sequence with its lines
// CSV, run the built binary, read back what it wrote, compare with the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/igstk_xml.h"
#include "core/io/lines_csv.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/util/atomic_file.h"
#include "tests/core/calibration/simulated_observations.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

SimulatedScan Scan(Phantom phantom, ScanProtocol protocol = ScanProtocol::kPaper) {
  testing::SimulationSettings settings;
  settings.phantom = phantom;
  settings.seed = 5;
  settings.protocol = protocol;
  return testing::SimulateForCalibration(settings);
}

void ExpectXmlMatchesTruth(const std::string& dir, const SimulatedScan& scan) {
  const PrecomputedTransform xml = ReadPrecomputedTransformXml(dir + "/cal.xml");
  const nlohmann::json report = nlohmann::json::parse(ReadWholeFile(dir + "/report.json"));
  const ProbeFromImage calibrated = ProbeFromImage::FromAffine(xml.affine);
  const double precision = report["corner_precision_mm"];
  EXPECT_LT(testing::CornerError(calibrated, scan), 3 * precision);
  EXPECT_NEAR(xml.estimation_error, report["rms_mm"].get<double>(), 1e-6);
  // The columns of A are the scaled image axes (formats.md 1.2).
  EXPECT_NEAR(xml.affine.col(0).norm(), scan.truth.probe_from_image.sx(), 0.01 * scan.truth.probe_from_image.sx());
}

TEST(CalibrateCliTest, CrossWireFromPointsMatchesTheTruth) {
  const std::string dir = testing::TempDir("CalibrateCliCrossWire");
  const SimulatedScan scan = Scan(Phantom::kCrossWire);
  WritePointsCsv(testing::PointsFromScan(scan, testing::kClickNoisePixels, 7), dir + "/points.csv");
  const testing::CliRun run = testing::RunUscal(dir, "calibrate --phantom cross-wire --points " + dir + "/points.csv --width 640 --height 480"
                                      " --out " + dir + "/cal.xml --report " + dir + "/report.json --html " + dir +
                                      "/report.html");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Condition numbers"), std::string::npos) << run.out;
  ExpectXmlMatchesTruth(dir, scan);
  // The printable report: the same RMS as the report JSON, and the image-plane error map.
  const std::string html = ReadWholeFile(dir + "/report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("Image-plane error map"), std::string::npos);
  const nlohmann::json report = nlohmann::json::parse(ReadWholeFile(dir + "/report.json"));
  char rms[32];
  std::snprintf(rms, sizeof rms, "%.3f mm", report["rms_mm"].get<double>());
  EXPECT_NE(html.find(rms), std::string::npos) << rms;
}

TEST(CalibrateCliTest, AnUnwritableHtmlPathWritesNothing) {
  const std::string dir = testing::TempDir("CalibrateCliUnwritableHtml");
  const SimulatedScan scan = Scan(Phantom::kCrossWire);
  WritePointsCsv(testing::PointsFromScan(scan, testing::kClickNoisePixels, 7), dir + "/points.csv");
  const testing::CliRun run = testing::RunUscal(dir, "calibrate --phantom cross-wire --points " + dir + "/points.csv --width 640 --height 480"
                                      " --out " + dir + "/cal.xml --html /nonexistent-folder/report.html");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("/nonexistent-folder/report.html"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/cal.xml"));
}

// A Cambridge scan with its lines as detected (the true ends plus noise), calibrated by the
// CLI from --sequence and --lines; `probe_pose`: what the recording names the probe's pose.
void ExpectSequenceAndLinesMatchTheTruth(const std::string& test, const std::string& probe_pose) {
  const std::string dir = testing::TempDir(test);
  SimulatedScan scan = Scan(Phantom::kCambridge);
  LineRecords lines;
  for (const PlaneObservation& o : PlaneObservationsFromPoints(testing::PointsFromScan(scan, 0.5, 7), "sim")) {
    LineRecord line;
    line.frame = o.frame;
    line.accepted = line.has_line = true;
    line.x1 = o.points[0].x(), line.y1 = o.points[0].y(), line.x2 = o.points[1].x(), line.y2 = o.points[1].y();
    line.consensus = line.m = 20;
    lines.push_back(line);
  }
  WriteLinesCsv(lines, dir + "/lines.csv");
  for (TrackedFrame& frame : scan.sequence.frames) {
    auto pose = frame.transforms.extract(kTrackerFromProbe.PlusName());
    ASSERT_FALSE(pose.empty());
    pose.key() = probe_pose;
    frame.transforms.insert(std::move(pose));
  }
  WriteSequenceMetafile(scan.sequence, dir + "/scan.igs.mha");
  const testing::CliRun run = testing::RunUscal(dir, "calibrate --phantom cambridge --sequence " + dir + "/scan.igs.mha --lines " + dir +
                                          "/lines.csv --ransac --out " + dir + "/cal.xml --report " + dir + "/report.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ExpectXmlMatchesTruth(dir, scan);
}

TEST(CalibrateCliTest, CambridgeFromSequenceAndLinesMatchesTheTruth) {
  ExpectSequenceAndLinesMatchTheTruth("CalibrateCliCambridge", "ProbeToTracker");
}

// Before: a recording made with `record --probe-device ProbeToReference` had no frame with a
// ProbeToTracker, so no line had a pose. The recorded name is taken.
TEST(CalibrateCliTest, ARecordingOfProbeToReferenceIsCalibratedFromIt) {
  ExpectSequenceAndLinesMatchTheTruth("CalibrateCliProbeToReference", "ProbeToReference");
}

TEST(CalibrateCliTest, TranslationOnlyExitsWithThreeAndSaysWhatToDo) {
  const std::string dir = testing::TempDir("CalibrateCliDegenerate");
  const SimulatedScan scan = Scan(Phantom::kCrossWire, ScanProtocol::kTranslationOnly);
  WritePointsCsv(testing::PointsFromScan(scan, testing::kClickNoisePixels, 7), dir + "/points.csv");
  const testing::CliRun run = testing::RunUscal(dir, "calibrate --phantom cross-wire --points " + dir + "/points.csv --out " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "not one line: " << run.err;
  EXPECT_NE(run.err.find("tilt the probe"), std::string::npos) << run.err;
  EXPECT_FALSE(std::ifstream(dir + "/cal.xml").good()) << "no calibration written";
}

// The wall's near-edge echo (docs/calibration.md): its half-width is estimated and reported;
// a covariance that is not one of the two is refused.
TEST(CalibrateCliTest, NearEdgeEchoIsEstimatedAndReported) {
  const std::string dir = testing::TempDir("CalibrateCliNearEdgeEcho");
  const SimulatedScan scan = Scan(Phantom::kSingleWall);
  WritePointsCsv(testing::PointsFromScan(scan, testing::kClickNoisePixels, 7), dir + "/points.csv");
  const std::string command = "calibrate --phantom single-wall --points " + dir +
                              "/points.csv --width 640 --height 480 --out " + dir + "/cal.xml";
  testing::CliRun run =
      testing::RunUscal(dir, command + " --near-edge-echo --report " + dir + "/report.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("effective elevational half-width"), std::string::npos) << run.out;
  const nlohmann::json report = nlohmann::json::parse(ReadWholeFile(dir + "/report.json"));
  // True features: no offset, so h is near 0 within a few of its standard deviations.
  const double h = report["near_edge_echo"]["half_width_mm"];
  const double sd = report["near_edge_echo"]["half_width_std_mm"];
  EXPECT_GT(sd, 0);
  EXPECT_LT(std::abs(h), 4 * sd);
  run = testing::RunUscal(dir, command + " --covariance banana");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--covariance"), std::string::npos) << run.err;
}

TEST(CalibrateCliTest, BadInputExitsWithTwo) {
  const std::string dir = testing::TempDir("CalibrateCliBadInput");
  testing::CliRun run = testing::RunUscal(dir, "calibrate --phantom cross-wire --points " + dir + "/missing.csv --out " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  run = testing::RunUscal(dir, "calibrate --phantom banana --points x.csv --out " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--phantom"), std::string::npos) << run.err;
  run = testing::RunUscal(dir, "calibrate --phantom wire --points x.csv --out " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 2) << run.err;
}

TEST(PivotCliTest, PosesCsvGivesTheTip) {
  const std::string dir = testing::TempDir("PivotCli");
  const SimulatedScan scan = Scan(Phantom::kPivot);
  std::string csv = "# tracker_from_tool\n";
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) csv += std::string(r + c > 0 ? "," : "") + "ToolToTracker_" + std::to_string(r) + std::to_string(c);
  }
  csv += "\n";
  for (const Eigen::Matrix4d& pose : testing::StylusPoses(scan)) {
    char buffer[64];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        std::snprintf(buffer, sizeof(buffer), "%s%.17g", r + c > 0 ? "," : "", pose(r, c));
        csv += buffer;
      }
    }
    csv += "\n";
  }
  WriteFileAtomically(dir + "/poses.csv", csv);
  const testing::CliRun run = testing::RunUscal(dir, "pivot --poses " + dir + "/poses.csv --out " + dir + "/tip.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json tip = nlohmann::json::parse(ReadWholeFile(dir + "/tip.json"));
  const Eigen::Vector3d tip_in_tool(tip["tip_in_tool"][0], tip["tip_in_tool"][1], tip["tip_in_tool"][2]);
  EXPECT_LT((tip_in_tool - scan.truth.tip_in_stylus).norm(), 3.0);
  EXPECT_TRUE(tip["rms_mm"].is_number());
  // The same poses from the sequence's StylusToTracker.
  WriteSequenceMetafile(scan.sequence, dir + "/pivot.igs.mha");
  const testing::CliRun from_sequence = testing::RunUscal(dir, "pivot --sequence " + dir + "/pivot.igs.mha --out " + dir + "/tip2.json");
  ASSERT_EQ(from_sequence.exit_code, 0) << from_sequence.err;
  EXPECT_EQ(nlohmann::json::parse(ReadWholeFile(dir + "/tip2.json"))["tip_in_tool"], tip["tip_in_tool"]);
}

}  // namespace
}  // namespace uscal
