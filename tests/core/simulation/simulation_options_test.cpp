#include "core/simulation/simulation_options.h"

#include <gtest/gtest.h>

#include "core/simulation/demo_scans.h"

namespace uscal {
namespace {

TEST(SimulationOptions, NamesRoundTrip) {
  for (Phantom p : {Phantom::kCrossWire, Phantom::kThreeWire,
                             Phantom::kWire, Phantom::kSingleWall,
                             Phantom::kCambridge, Phantom::kPointer,
                             Phantom::kPivot}) {
    EXPECT_EQ(ParsePhantom(PhantomName(p)), p) << PhantomName(p);
  }
  for (ScanProtocol p : {ScanProtocol::kPaper, ScanProtocol::kMinimal,
                         ScanProtocol::kTranslationOnly, ScanProtocol::kNoTilt,
                         ScanProtocol::kOperatorTranslationFirst,
                         ScanProtocol::kOperatorNoTiltFirst, ScanProtocol::kOperatorFollowsAdvice,
                         ScanProtocol::kOperatorNoTiltFollowsAdvice}) {
    EXPECT_EQ(ParseScanProtocol(ProtocolName(p)), p) << ProtocolName(p);
  }
  EXPECT_EQ(ParseProbeGeometry("linear"), ProbeGeometry::kLinear);
  EXPECT_EQ(ParseProbeGeometry("curvilinear"), ProbeGeometry::kCurvilinear);
  EXPECT_FALSE(ParsePhantom("Cambridge"));
  EXPECT_FALSE(ParseScanProtocol(""));
  EXPECT_FALSE(ParseProbeGeometry("sector"));
  EXPECT_EQ(AllPhantomNames(), "cross-wire|three-wire|wire|single-wall|cambridge|pointer|pivot");
  EXPECT_EQ(AllProtocolNames(), "paper|minimal|translation-only|no-tilt|"
                                "operator-translation-first|operator-no-tilt-first|"
                                "operator-follows-advice|operator-no-tilt-follows-advice");
}

TEST(SimulationOptions, DefaultsArePinned) {
  const SimulationOptions o;
  EXPECT_EQ(o.phantom, Phantom::kCambridge);
  EXPECT_EQ(o.protocol, ScanProtocol::kPaper);
  EXPECT_EQ(o.seed, 1u);
  EXPECT_DOUBLE_EQ(o.noise_position_mm, 0.8);
  EXPECT_DOUBLE_EQ(o.noise_rotation_deg, 0.15);
  EXPECT_DOUBLE_EQ(o.outlier_fraction, 0);
  EXPECT_DOUBLE_EQ(o.latency_s, 0);
  EXPECT_DOUBLE_EQ(o.dropout_fraction, 0);
  EXPECT_DOUBLE_EQ(o.frame_rate_hz, 10);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  EXPECT_DOUBLE_EQ(o.depth_mm, 40);
  EXPECT_EQ(o.probe, ProbeGeometry::kLinear);
  EXPECT_FALSE(o.moving_phantom);
  EXPECT_TRUE(o.render_images);
  EXPECT_EQ(o.phantom_definition.wires.size(), 3u);
  // Prager 1998, Table 2.
  EXPECT_EQ(o.FrameCount(), 530);
  EXPECT_EQ(DefaultFrameCount(Phantom::kCrossWire), 53);
  EXPECT_EQ(DefaultFrameCount(Phantom::kThreeWire), 193);
  EXPECT_EQ(DefaultFrameCount(Phantom::kSingleWall), 578);
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
}

TEST(SimulationOptions, RejectsBadSettingsWithAReason) {
  const auto rejected = [](const SimulationOptions& o) {
    std::string why;
    const bool valid = o.IsValid(&why);
    EXPECT_EQ(valid, why.empty()) << why;
    return !valid;
  };
  SimulationOptions o;
  o.frames = -1;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.noise_position_mm = -0.1;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.noise_rotation_deg = std::nan("");
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.outlier_fraction = 1.5;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.dropout_fraction = 1;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.latency_s = 2;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.width = 8;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.depth_mm = 0;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.frames = 100000;  // 100000 x 640 x 480 bytes is too much to hold
  EXPECT_TRUE(rejected(o));
  o.render_images = false;
  EXPECT_FALSE(rejected(o));
  o = SimulationOptions();
  o.phantom = Phantom::kPivot;
  o.moving_phantom = true;
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.phantom = Phantom::kWire;
  o.phantom_definition.wires.clear();
  EXPECT_TRUE(rejected(o));
  o.phantom_definition.wires = {{"short", Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0, 0)}};
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.twist_range_deg = 0;
  EXPECT_FALSE(rejected(o)) << "a twist range of 0 is a scan without twist";
  o.twist_range_deg = 181;
  EXPECT_TRUE(rejected(o));
  o.twist_range_deg = std::nan("");
  EXPECT_TRUE(rejected(o));
  o = SimulationOptions();
  o.phantom = Phantom::kPivot;
  o.tilt_range_deg = 20;
  EXPECT_TRUE(rejected(o)) << "the pivot's stylus has its own motion";
}

TEST(DemoOptions, AreSmallAndValid) {
  for (Phantom p : {Phantom::kCrossWire, Phantom::kThreeWire,
                             Phantom::kWire, Phantom::kSingleWall,
                             Phantom::kCambridge, Phantom::kPointer,
                             Phantom::kPivot}) {
    const SimulationOptions o = DemoOptions(p);
    std::string why;
    EXPECT_TRUE(o.IsValid(&why)) << why;
    EXPECT_EQ(o.phantom, p);
    EXPECT_GE(o.FrameCount(), 40);
    EXPECT_LE(o.FrameCount(), 200);
  }
}

}  // namespace
}  // namespace uscal
