// The ground truth is exact: every true feature, mapped through the true calibration and the
// true (noise-free) pose, lands on the phantom's geometry to 1e-9 mm (Prager 1998, eq. 3, 7, 8;
// Yaniv 2011, App. B), for every phantom, protocol, probe and moving or fixed phantom.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <tuple>

#include "core/simulation/simulator.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

constexpr double kExact_mm = 1e-9;

Eigen::Vector3d PointInTracker(const SimulationTruth& truth, int frame, const Eigen::Vector2d& uv) {
  const Eigen::Matrix4d tracker_from_image =
      truth.true_tracker_from_probe[frame] * truth.probe_from_image.Matrix4();
  return (tracker_from_image * Eigen::Vector4d(uv.x(), uv.y(), 0, 1)).head<3>();
}

Eigen::Vector3d PointInPhantom(const SimulationTruth& truth, int frame, const Eigen::Vector2d& uv) {
  const Eigen::Matrix4d& tracker_from_phantom = truth.true_tracker_from_phantom[frame];
  return tracker_from_phantom.topLeftCorner<3, 3>().transpose() *
         (PointInTracker(truth, frame, uv) - tracker_from_phantom.topRightCorner<3, 1>());
}

double DistanceToWire(const Wire& wire, const Eigen::Vector3d& p, double* along) {
  const Eigen::Vector3d d = wire.to - wire.from;
  *along = (p - wire.from).dot(d) / d.squaredNorm();
  return (p - wire.from).cross(d).norm() / d.norm();
}

using GeometryCase = std::tuple<Phantom, ScanProtocol, ProbeGeometry, bool>;

class SimulatorGeometry : public ::testing::TestWithParam<GeometryCase> {};

TEST_P(SimulatorGeometry, TrueFeaturesLandOnThePhantom) {
  const auto [phantom, protocol, probe, moving] = GetParam();
  if (moving && (phantom == Phantom::kPointer || phantom == Phantom::kPivot)) {
    GTEST_SKIP() << "a moving phantom does not apply to the pointer or the pivot";
  }
  int features_checked = 0;
  for (uint64_t seed : {1u, 2u, 3u}) {
    SimulationOptions options;
    options.phantom = phantom;
    options.protocol = protocol;
    options.probe = probe;
    options.moving_phantom = moving;
    options.seed = seed;
    options.render_images = false;
    options.latency_s = 0.05;  // the truth is the pose at the image's time, not the reading's
    const SimulatedScan scan = Simulate(options);
    const SimulationTruth& truth = scan.truth;
    const int n = options.FrameCount();
    ASSERT_EQ(static_cast<int>(scan.sequence.frames.size()), n);
    ASSERT_EQ(static_cast<int>(truth.features.size()), n);
    ASSERT_EQ(static_cast<int>(truth.true_tracker_from_phantom.size()), n);
    EXPECT_LT(std::abs(Degrees(truth.probe_from_image.Parameters().angles.beta)), 60);

    if (phantom == Phantom::kPivot) {
      ASSERT_EQ(static_cast<int>(truth.true_tracker_from_stylus.size()), n);
      for (int i = 0; i < n; ++i) {
        const Eigen::Matrix4d& pose = truth.true_tracker_from_stylus[i];
        const Eigen::Vector3d tip =
            pose.topLeftCorner<3, 3>() * truth.tip_in_stylus + pose.topRightCorner<3, 1>();
        EXPECT_LE((tip - truth.pivot_in_tracker).norm(), kExact_mm) << "frame " << i;
        EXPECT_TRUE(truth.features[i].points.empty());
        ++features_checked;
      }
      continue;
    }
    ASSERT_EQ(static_cast<int>(truth.true_tracker_from_probe.size()), n);
    int frames_with_features = 0;
    for (int i = 0; i < n; ++i) {
      const FeatureTruth& f = truth.features[i];
      EXPECT_EQ(f.frame, i);
      ASSERT_EQ(f.points.size(), f.labels.size());
      frames_with_features += f.points.empty() ? 0 : 1;
      for (size_t k = 0; k < f.points.size(); ++k) {
        const Eigen::Vector2d& uv = f.points[k];
        EXPECT_GE(uv.x(), -0.5);
        EXPECT_LE(uv.x(), options.width - 0.5);
        EXPECT_GE(uv.y(), -0.5);
        EXPECT_LE(uv.y(), options.height - 0.5);
        const Eigen::Vector3d p = PointInPhantom(truth, i, uv);
        ++features_checked;
        switch (phantom) {
          case Phantom::kCrossWire:
            EXPECT_LE(p.norm(), kExact_mm) << "frame " << i;  // the crossing is the origin
            break;
          case Phantom::kThreeWire:
          case Phantom::kWire: {
            const Wire* wire = options.phantom_definition.FindWire(f.labels[k]);
            ASSERT_NE(wire, nullptr) << "label '" << f.labels[k] << "'";
            double along = 0;
            EXPECT_LE(DistanceToWire(*wire, p, &along), kExact_mm) << "frame " << i;
            EXPECT_GE(along, 0);
            EXPECT_LE(along, 1);
            break;
          }
          case Phantom::kSingleWall:
          case Phantom::kCambridge:
            EXPECT_LE(std::abs(p.z()), kExact_mm) << "frame " << i;
            break;
          case Phantom::kPointer: {
            const Eigen::Matrix4d& stylus = truth.true_tracker_from_stylus[i];
            const Eigen::Vector3d tip =
                stylus.topLeftCorner<3, 3>() * truth.tip_in_stylus + stylus.topRightCorner<3, 1>();
            EXPECT_LE((PointInTracker(truth, i, uv) - tip).norm(), kExact_mm) << "frame " << i;
            break;
          }
          case Phantom::kPivot:
            break;
        }
      }
      if (phantom == Phantom::kSingleWall || phantom == Phantom::kCambridge) {
        EXPECT_EQ(f.points.size(), 2u) << "frame " << i << ": the line must cross the image";
        // The probe face stays above the plane (it cannot go through the floor or the bar):
        // 2 mm along the beam, at most 69 degrees from the vertical.
        for (double u : {0.0, options.width - 1.0}) {
          EXPECT_GT(PointInPhantom(truth, i, {u, 0}).z(), 2.0 * std::cos(Radians(69)) - 1e-9)
              << "frame " << i;
        }
      }
    }
    // The probe sees the target in (almost) every frame; the cross-wire misses ~1 in 25.
    EXPECT_GE(frames_with_features, 0.88 * n) << PhantomName(phantom);
  }
  EXPECT_GT(features_checked, 0);
}

std::string CaseName(const ::testing::TestParamInfo<GeometryCase>& info) {
  std::string name = std::string(PhantomName(std::get<0>(info.param))) + "_" +
                     ProtocolName(std::get<1>(info.param)) + "_" +
                     ProbeGeometryName(std::get<2>(info.param)) +
                     (std::get<3>(info.param) ? "_moving" : "_fixed");
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    AllPhantoms, SimulatorGeometry,
    ::testing::Combine(::testing::Values(Phantom::kCrossWire, Phantom::kThreeWire,
                                         Phantom::kWire, Phantom::kSingleWall,
                                         Phantom::kCambridge, Phantom::kPointer,
                                         Phantom::kPivot),
                       ::testing::Values(ScanProtocol::kPaper, ScanProtocol::kMinimal,
                                         ScanProtocol::kTranslationOnly, ScanProtocol::kNoTilt),
                       ::testing::Values(ProbeGeometry::kLinear, ProbeGeometry::kCurvilinear),
                       ::testing::Bool()),
    CaseName);

// An N-wire phantom from a definition (formats.md 2.3): three layers of N-shaped wires.
TEST(SimulatorGeometry, NWirePhantomDotsAreLabelledAndOnTheirWires) {
  SimulationOptions options;
  options.phantom = Phantom::kWire;
  options.render_images = false;
  options.phantom_definition.name = "n-wire";
  options.phantom_definition.wires.clear();
  for (int layer = 0; layer < 3; ++layer) {
    const double z = 10.0 * layer;
    const std::string prefix = "layer" + std::to_string(layer) + "_";
    options.phantom_definition.wires.push_back(
        {prefix + "left", Eigen::Vector3d(-20, -60, z), Eigen::Vector3d(-20, 60, z)});
    options.phantom_definition.wires.push_back(
        {prefix + "diagonal", Eigen::Vector3d(-20, 60, z), Eigen::Vector3d(20, -60, z)});
    options.phantom_definition.wires.push_back(
        {prefix + "right", Eigen::Vector3d(20, -60, z), Eigen::Vector3d(20, 60, z)});
  }
  const SimulatedScan scan = Simulate(options);
  int dots = 0, multi = 0;
  for (const FeatureTruth& f : scan.truth.features) {
    for (size_t k = 0; k < f.points.size(); ++k) {
      const Wire* wire = options.phantom_definition.FindWire(f.labels[k]);
      ASSERT_NE(wire, nullptr);
      double along = 0;
      EXPECT_LE(DistanceToWire(*wire, PointInPhantom(scan.truth, f.frame, f.points[k]), &along),
                kExact_mm);
      ++dots;
    }
    multi += f.points.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(dots, options.FrameCount());
  EXPECT_GT(multi, options.FrameCount() / 2) << "an N-wire image usually shows several dots";
}

}  // namespace
}  // namespace uscal
