#include "core/evaluation/n_wire_validation.h"

#include <gtest/gtest.h>

#include "core/io/plus_calibration_results.h"
#include "core/io/plus_transform.h"
#include "core/util/errors.h"
#include "tests/core/evaluation/fcal_phantom.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// A plane cutting a planar N at any angle crosses the three wires in collinear points, and
// the ratio of the middle one along them is the diagonal's ratio between the side wires.
TEST(NWireGeometryTest, MiddleWirePointIsWhereThePlaneCutsTheDiagonal) {
  const PhantomDefinition phantom = testing::FcalPhantom20();
  const NWireIntersections at = DiagonalIntersections(phantom, phantom.patterns[0]);
  EXPECT_LT((at.diagonal_at_first - Eigen::Vector3d(30, 50, 20)).norm(), 1e-12);
  EXPECT_LT((at.diagonal_at_last - Eigen::Vector3d(60, -10, 20)).norm(), 1e-12);
  // The plane through (0, y0, 0) with normal (sin t, cos t, 0.3): where does each wire cross?
  for (double tilt : {0.0, 0.2, -0.35}) {
    const Eigen::Vector3d normal(std::sin(tilt), std::cos(tilt), 0.3);
    const double y0 = 17;
    const auto crossing = [&](const Wire& w) {
      const Eigen::Vector3d d = w.to - w.from;
      const double s = normal.dot(Eigen::Vector3d(0, y0, 0) - w.from) / normal.dot(d);
      return Eigen::Vector3d(w.from + s * d);
    };
    const Eigen::Vector3d a = crossing(phantom.wires[0]), b = crossing(phantom.wires[1]),
                          c = crossing(phantom.wires[2]);
    // Pixels: any similarity of the plane's points (here: 12.5 pixels per mm of x and z).
    const auto pixel = [](const Eigen::Vector3d& p) {
      return Eigen::Vector2d(12.5 * p.x() + 3, 12.5 * p.z() - 7);
    };
    const Eigen::Vector3d middle = MiddleWirePoint(at, pixel(a), pixel(b), pixel(c));
    EXPECT_LT((middle - b).norm(), 1e-9) << "tilt " << tilt;
  }
}

TEST(NWireGeometryTest, ParallelDiagonalAndPhantomsWithoutPatternsAreRefused) {
  PhantomDefinition phantom = testing::FcalPhantom20();
  phantom.wires[1].to = phantom.wires[1].from + (phantom.wires[0].to - phantom.wires[0].from);
  EXPECT_THROW(DiagonalIntersections(phantom, phantom.patterns[0]), InputError);
  EXPECT_THROW(MiddleWirePoints({}, BuiltInThreeWirePhantom()), InputError);
}

// PLUS's own matrix on PLUS's own validation dots gives PLUS's figures: the measure is
// PLUS's, to the digits the results file prints.
TEST(NWireValidationTest, ReproducesPlusValidationErrorOnTheSharedRecording) {
  USCAL_REQUIRE_SHARED_DATA(results_path, "FreehandCalibration3NWires_fCal2.0.results.xml");
  const std::string config =
      testing::SharedDataPath("PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml");
  const PlusCalibrationResults results = ReadPlusCalibrationResults(results_path);
  const Eigen::Matrix4d reference_from_phantom =
      ReadPlusTransformXml(config, "Phantom", "Reference").matrix;
  const TrackedPoints dots = PlusResultsPoints(results.validation_frames, reference_from_phantom);
  const PhantomDefinition phantom = testing::FcalPhantom20();
  // PLUS's matrix as it is: its image axes are not exactly perpendicular.
  const NWireValidationReport report = ValidateNWire(dots, phantom, results.probe_from_image);
  EXPECT_EQ(report.frames, 103);
  EXPECT_EQ(report.middle_wire.points.size(), 309u);
  EXPECT_NEAR(report.mean_mm(), results.validation_mean_mm, 5e-4);
  EXPECT_NEAR(report.std_mm(), results.validation_std_mm, 5e-4);
  ASSERT_EQ(report.wires.size(), 9u);
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(report.wires[i].wire, phantom.wires[i].name);
    const PlusWireError2d& theirs = results.wire_errors_2d[i];
    EXPECT_EQ(theirs.wire, phantom.wires[i].name);
    EXPECT_NEAR(report.wires[i].mean_px.x(), theirs.validation_mean_px.x(), 0.05) << theirs.wire;
    EXPECT_NEAR(report.wires[i].mean_px.y(), theirs.validation_mean_px.y(), 0.05) << theirs.wire;
    EXPECT_NEAR(report.wires[i].std_px.x(), theirs.validation_std_px.x(), 0.05) << theirs.wire;
    EXPECT_NEAR(report.wires[i].std_px.y(), theirs.validation_std_px.y(), 0.05) << theirs.wire;
  }
}

}  // namespace
}  // namespace uscal
