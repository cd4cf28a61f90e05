#include "core/evaluation/validation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/errors.h"
#include "tests/core/evaluation/evaluation_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::AxisAlignedCalibration;
using testing::Translation;
using testing::LabelledView;
using testing::View;

ValidationTarget PointTarget(const Eigen::Vector3d& p) {
  ValidationTarget target;
  target.kind = ValidationTarget::Kind::kPoint;
  target.point_in_phantom = p;
  return target;
}

TEST(ValidationTest, PointTargetHandComputed) {
  // 0.5 mm/pixel: (26, 48) reconstructs to (13, 24, 0); the target (10, 20, 0) is 5 mm away
  // and sits at pixel (20, 40): in-plane error (6, 8) px, length 10.
  const ValidationReport r = ValidateCalibration({View(26, 48)}, AxisAlignedCalibration(0.5, 0.5),
                                                 PointTarget({10, 20, 0}), {});
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_NEAR(r.points[0].error_3d_mm, 5, 1e-12);
  ASSERT_TRUE(r.points[0].in_plane_error_px.has_value());
  EXPECT_MATRIX_NEAR(*r.points[0].in_plane_error_px, Eigen::Vector2d(6, 8), 1e-12);
  EXPECT_NEAR(r.in_plane_px.mean, 10, 1e-12);
}

TEST(ValidationTest, OutOfPlaneErrorCountsIn3dOnly) {
  const ValidationReport r = ValidateCalibration({View(10, 20)}, AxisAlignedCalibration(1, 1),
                                                 PointTarget({10, 20, 3}), {});
  EXPECT_NEAR(r.points[0].error_3d_mm, 3, 1e-12);
  EXPECT_MATRIX_NEAR(*r.points[0].in_plane_error_px, Eigen::Vector2d(0, 0), 1e-12);
}

TEST(ValidationTest, PhantomPoseAndPointerTipAreUsed) {
  TrackedPoint tracked = View(13, 24);
  tracked.tracker_from_phantom = Translation({0, 0, 5});  // target (10, 20, -5) in the phantom
  TrackedPoint pointer = View(13, 24);
  pointer.tip_in_tracker = Eigen::Vector3d(13, 24, 0);    // the tip touches the spot itself
  const ValidationReport r = ValidateCalibration(
      {tracked, pointer}, AxisAlignedCalibration(1, 1), PointTarget({10, 20, -5}), {});
  EXPECT_NEAR(r.points[0].error_3d_mm, 5, 1e-12);
  EXPECT_NEAR(r.points[1].error_3d_mm, 0, 1e-12);
}

TEST(ValidationTest, BestNinetyFivePercentAsPlus) {
  // Errors 1 .. 20 mm: round(0.95 * 20) = 19 best, mean 10, population std sqrt(30).
  TrackedPoints points;
  for (int k = 1; k <= 20; ++k) points.push_back(View(10 + k, 20));
  const ValidationReport r =
      ValidateCalibration(points, AxisAlignedCalibration(1, 1), PointTarget({10, 20, 0}), {});
  EXPECT_EQ(r.best_count, 19);
  EXPECT_NEAR(r.best_mean_mm, 10, 1e-12);
  EXPECT_NEAR(r.best_std_mm, std::sqrt(30.0), 1e-12);
  EXPECT_NEAR(r.error_3d.mean, 10.5, 1e-12);
  EXPECT_NEAR(r.error_3d.std_dev, std::sqrt(35.0), 1e-12);  // sigma_{n-1} of 1..20
}

// Image u along tracker y, v along z, the normal along x: the image is the plane x = probe x.
ProbeFromImage SideOnCalibration() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitY();
  r.col(1) = Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitX();
  return ProbeFromImage(r, Eigen::Vector3d::Zero(), 1, 1);
}

ValidationTarget XWire() {
  ValidationTarget target;
  target.kind = ValidationTarget::Kind::kWire;
  target.wires.name = "test";
  target.wires.wires = {{"x", {0, 0, 0}, {100, 0, 0}}, {"y", {0, 0, 0}, {0, 100, 0}}};
  return target;
}

TEST(ValidationTest, WireHandComputed) {
  // The probe at x = 7: pixel (3, 4) reconstructs to (7, 3, 4), 5 mm from the x wire, which
  // crosses the image at pixel (0, 0): in-plane error (3, 4).
  const ValidationReport r =
      ValidateCalibration({View(3, 4, {7, 0, 0}, "x")}, SideOnCalibration(), XWire(), {});
  EXPECT_NEAR(r.points[0].error_3d_mm, 5, 1e-12);
  ASSERT_TRUE(r.points[0].in_plane_error_px.has_value());
  EXPECT_MATRIX_NEAR(*r.points[0].in_plane_error_px, Eigen::Vector2d(3, 4), 1e-12);
}

TEST(ValidationTest, WireInTheImagePlaneHasNoCrossing) {
  // The y wire lies in the image plane x = 0: 3-D error only, with a warning.
  const ValidationReport r =
      ValidateCalibration({LabelledView(3, 4, "y")}, SideOnCalibration(), XWire(), {});
  EXPECT_NEAR(r.points[0].error_3d_mm, 4, 1e-12);
  EXPECT_FALSE(r.points[0].in_plane_error_px.has_value());
  EXPECT_EQ(r.warnings.size(), 1u);
}

TEST(ValidationTest, UnknownWireLabelIsAnInputError) {
  TrackedPoint p = LabelledView(3, 4, "q");
  p.frame = 12;
  try {
    ValidateCalibration({p}, SideOnCalibration(), XWire(), {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'q'"), std::string::npos) << e.what();
  }
}

TEST(ValidationTest, PlaneHandComputed) {
  // u along x, v along -z, normal along y; the probe at z = 10, 0.5 mm/pixel in v: pixel
  // (u, v) is (u, 0, 10 - v / 2). Pixel (5, 14) is 3 mm above the floor z = 0, whose trace
  // in the image is the row v = 20: in-plane error (0, -6) px.
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitY();
  ValidationTarget floor;
  floor.kind = ValidationTarget::Kind::kPlane;
  floor.plane_normal = {0, 0, 2};  // not normalised on purpose
  floor.plane_offset = 0;
  const ValidationReport report = ValidateCalibration(
      {View(5, 14, {0, 0, 10})}, ProbeFromImage(r, Eigen::Vector3d::Zero(), 1, 0.5), floor, {});
  EXPECT_NEAR(report.points[0].error_3d_mm, 3, 1e-12);
  ASSERT_TRUE(report.points[0].in_plane_error_px.has_value());
  EXPECT_MATRIX_NEAR(*report.points[0].in_plane_error_px, Eigen::Vector2d(0, -6), 1e-12);
}

TEST(ValidationTest, MissingGeometryIsAnInputError) {
  ValidationTarget no_position;
  EXPECT_THROW(ValidateCalibration({View(1, 1)}, AxisAlignedCalibration(1, 1), no_position, {}),
               InputError);
  EXPECT_THROW(ValidateCalibration({}, AxisAlignedCalibration(1, 1), PointTarget({0, 0, 0}), {}),
               InputError);
  ValidationOptions options;
  options.best_fraction = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
