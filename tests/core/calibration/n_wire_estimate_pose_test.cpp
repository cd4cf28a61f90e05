// `uscal calibrate --plus-config ... --estimate-pose`: the N-wire calibration with Prager's
// 14 unknowns (Prager 1998, Section 2.3: the eight of probe_from_image and the phantom's six),
// here a correction of the registered Phantom->Reference. On simulated scans with a wrong
// registration it recovers the calibration and the registration's error; on the fCal 2.0
// pair, whose probe hardly turns, the 14 unknowns are not determined and the command says so
// (exit 3) instead of returning a calibration that trades the image's offset for the
// phantom's.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/calibration/n_wire_calibration.h"
#include "core/io/igstk_xml.h"
#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/simulation/simulator.h"
#include "core/util/resource_paths.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// A registration error: 2 mm and 1.5 degrees, about an axis that varies with the seed.
Eigen::Matrix4d RegistrationError(uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0, 1);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(random), normal(random), normal(random));
  const Eigen::Vector3d shift = Eigen::Vector3d(normal(random), normal(random), normal(random));
  Eigen::Matrix4d error = Eigen::Matrix4d::Identity();
  error.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(1.5 * M_PI / 180, axis.normalized()).toRotationMatrix();
  error.topRightCorner<3, 1>() = 2.0 * shift.normalized();
  return error;
}

struct SimulatedNWireScan {
  TrackedPoints dots;  // with the registered (wrong) PhantomToTracker
  SimulationTruth truth;
  PhantomDefinition phantom;
  Eigen::Matrix4d true_phantom_from_registered = Eigen::Matrix4d::Identity();
};

// The simulator's scan of the shipped N-wire phantom (the paper protocol's wide motion, the
// tracker's noise), its dots with 0.3 px of noise, the phantom's pose off by RegistrationError.
SimulatedNWireScan SimulateNWireScan(uint64_t seed) {
  SimulatedNWireScan scan;
  scan.phantom = ReadPhantomDefinition(ResourcePath("phantoms/n-wire.json"));
  // Its wires come in Ns of three: side, diagonal, side.
  scan.phantom.patterns.clear();
  for (int first = 0; first + 2 < static_cast<int>(scan.phantom.wires.size()); first += 3) {
    scan.phantom.patterns.push_back({{first, first + 1, first + 2}});
  }
  SimulationOptions options;
  options.phantom = Phantom::kWire;
  options.phantom_definition = scan.phantom;
  options.frames = 150;
  options.seed = seed;
  options.render_images = false;
  const SimulatedScan simulated = Simulate(options);
  scan.truth = simulated.truth;
  scan.true_phantom_from_registered = RegistrationError(seed);
  const Eigen::Matrix4d registered =
      simulated.truth.tracker_from_phantom * scan.true_phantom_from_registered;
  std::mt19937_64 random(seed + 1000);
  std::normal_distribution<double> pixel_noise(0, 0.3);
  for (const FeatureTruth& feature : simulated.truth.features) {
    const auto tracker_from_probe =
        simulated.sequence.frames[feature.frame].Pose(kTrackerFromProbe);
    if (!tracker_from_probe) continue;
    for (size_t k = 0; k < feature.points.size(); ++k) {
      TrackedPoint dot;
      dot.frame = feature.frame;
      dot.label = feature.labels[k];
      dot.u = feature.points[k].x() + pixel_noise(random);
      dot.v = feature.points[k].y() + pixel_noise(random);
      dot.tracker_from_probe = *tracker_from_probe;
      dot.tracker_from_phantom = registered;
      scan.dots.push_back(dot);
    }
  }
  return scan;
}

// Largest distance (mm) between where two calibrations put the image's corners.
double CornerError(const Matrix34& a, const Matrix34& b, int width, int height) {
  double worst = 0;
  for (const double u : {0.0, width - 1.0}) {
    for (const double v : {0.0, height - 1.0}) {
      const Eigen::Vector4d corner(u, v, 0, 1);
      worst = std::max(worst, (a * corner - b * corner).norm());
    }
  }
  return worst;
}

NWireCalibrationOptions PointToWire(const SimulationTruth& truth, bool estimate_pose) {
  NWireCalibrationOptions options;
  options.cost = NWireCost::kPointToWire;
  options.estimate_pose = estimate_pose;
  options.calibration.image_width = truth.width;
  options.calibration.image_height = truth.height;
  return options;
}

TEST(NWireEstimatePoseTest, RecoversTheCalibrationAndTheRegistrationErrorOverSeeds) {
  constexpr int kSeeds = 12;
  double worst_with = 0, best_without = 1e9, worst_pose_mm = 0;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const SimulatedNWireScan scan = SimulateNWireScan(seed);
    ASSERT_GT(scan.dots.size(), 300u) << "seed " << seed;
    const Matrix34 truth = scan.truth.probe_from_image.Affine();
    const NWireCalibrationResult with =
        CalibrateNWirePhantom(scan.dots, scan.phantom, PointToWire(scan.truth, true));
    const NWireCalibrationResult without =
        CalibrateNWirePhantom(scan.dots, scan.phantom, PointToWire(scan.truth, false));
    const int w = scan.truth.width, h = scan.truth.height;
    worst_with = std::max(worst_with, CornerError(with.report.probe_from_image.Affine(), truth, w, h));
    best_without =
        std::min(best_without, CornerError(without.report.probe_from_image.Affine(), truth, w, h));
    // The correction found against the error made, at the phantom's wires (its origin).
    const Eigen::Matrix4d residual =
        with.phantom_from_registered_phantom.inverse() * scan.true_phantom_from_registered;
    worst_pose_mm = std::max(worst_pose_mm, residual.topRightCorner<3, 1>().norm());
    EXPECT_TRUE(without.phantom_from_registered_phantom.isIdentity());
  }
  RecordProperty("worst_corner_error_with_pose_mm", std::to_string(worst_with));
  RecordProperty("best_corner_error_without_pose_mm", std::to_string(best_without));
  // The tracker's 0.8 mm noise limits both; the 2 mm registration error biases only the
  // calibration that trusts the registration.
  EXPECT_LT(worst_with, 1.5);
  EXPECT_GT(best_without, worst_with);
  EXPECT_LT(worst_pose_mm, 1.0) << "the 2 mm registration error is recovered";
}

// A PLUS device set with the phantom only (what --plus-config needs with --points).
std::string PlusDeviceSetText(const PhantomDefinition& phantom) {
  std::ostringstream xml;
  xml << "<PlusConfiguration version=\"2.1\">\n  <PhantomDefinition>\n"
      << "    <Description Name=\"" << phantom.name << "\" Type=\"Multi-N\" />\n    <Geometry>\n";
  for (const NWirePattern& pattern : phantom.patterns) {
    xml << "      <Pattern Type=\"NWire\">\n";
    for (const int index : pattern.wires) {
      const Wire& wire = phantom.wires[index];
      xml << "        <Wire Name=\"" << wire.name << "\" EndPointFront=\"" << wire.from.x() << " "
          << wire.from.y() << " " << wire.from.z() << "\" EndPointBack=\"" << wire.to.x() << " "
          << wire.to.y() << " " << wire.to.z() << "\" />\n";
    }
    xml << "      </Pattern>\n";
  }
  xml << "    </Geometry>\n  </PhantomDefinition>\n</PlusConfiguration>\n";
  return xml.str();
}

TEST(NWireEstimatePoseTest, CommandCorrectsAWrongRegistrationOnASimulatedScan) {
  const std::string dir = testing::TempDir("NWireEstimatePoseCli");
  const SimulatedNWireScan scan = SimulateNWireScan(7);
  WritePointsCsv(scan.dots, dir + "/dots.csv");
  std::ofstream(dir + "/device_set.xml") << PlusDeviceSetText(scan.phantom);
  const std::string common = "calibrate --plus-config " + dir + "/device_set.xml --points " +
                             dir + "/dots.csv --cost point-to-wire --width " +
                             std::to_string(scan.truth.width) + " --height " +
                             std::to_string(scan.truth.height);
  const testing::CliRun with =
      testing::RunUscal(dir, common + " --estimate-pose --out " + dir + "/with.xml");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const testing::CliRun without = testing::RunUscal(dir, common + " --out " + dir + "/without.xml");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_NE(with.out.find("point-to-wire+pose"), std::string::npos) << with.out;
  const Matrix34 truth = scan.truth.probe_from_image.Affine();
  const int w = scan.truth.width, h = scan.truth.height;
  const double error_with =
      CornerError(ReadPrecomputedTransformXml(dir + "/with.xml").affine, truth, w, h);
  const double error_without =
      CornerError(ReadPrecomputedTransformXml(dir + "/without.xml").affine, truth, w, h);
  EXPECT_LT(error_with, 1.5);
  EXPECT_LT(error_with, error_without);
}

TEST(NWireEstimatePoseTest, CommandRefusesTheFcalPairWhoseMotionCannotDetermineThePose) {
  USCAL_REQUIRE_SHARED_DATA(config, "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const std::string dir = testing::TempDir("NWireEstimatePoseFcal");
  const testing::CliRun run = testing::RunUscal(
      dir, "calibrate --plus-config " + config + " --sequence " +
               testing::SharedDataPath("fCal_Test_Calibration_3NWires_fCal2.0.igs.mha") +
               " --validation " +
               testing::SharedDataPath("fCal_Test_Validation_3NWires_fCal2.0.igs.mha") +
               " --estimate-pose --out " + dir + "/cal.xml");
  EXPECT_EQ(run.exit_code, 3) << run.out << run.err;
  // The parameters the motion leaves free, and the motion that would fix them.
  EXPECT_NE(run.err.find("phantom x"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("tilt range was"), std::string::npos) << run.err;
  EXPECT_FALSE(std::ifstream(dir + "/cal.xml").good()) << "no partial output";
  // Without --estimate-pose the same pair calibrates (the registration is trusted).
  const testing::CliRun trusted = testing::RunUscal(
      dir, "calibrate --plus-config " + config + " --sequence " +
               testing::SharedDataPath("fCal_Test_Calibration_3NWires_fCal2.0.igs.mha") +
               " --out " + dir + "/cal.xml");
  EXPECT_EQ(trusted.exit_code, 0) << trusted.err;
}

}  // namespace
}  // namespace uscal
