// The operator protocols (simulation_options.h): the first third of the scan keeps the poor
// motion exactly, then the rotations fade in over a twentieth of the scan and the scan moves
// as the paper protocol does.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/geometry/fixed_angles.h"
#include "core/simulation/simulator.h"

namespace uscal {
namespace {

// Largest rotation angle (degrees) of frames [first, last) relative to frame `first`.
double LargestTurnDeg(const SimulationTruth& truth, int first, int last) {
  const Eigen::Matrix3d start = truth.true_tracker_from_probe[first].topLeftCorner<3, 3>();
  double largest = 0;
  for (int f = first; f < last; ++f) {
    const Eigen::Matrix3d r = truth.true_tracker_from_probe[f].topLeftCorner<3, 3>();
    largest = std::max(largest, Degrees(Eigen::AngleAxisd(start.transpose() * r).angle()));
  }
  return largest;
}

SimulationTruth Scan(ScanProtocol protocol) {
  SimulationOptions options;
  options.phantom = Phantom::kCambridge;
  options.frames = 300;
  options.protocol = protocol;
  options.render_images = false;
  return Simulate(options).truth;
}

TEST(OperatorProtocolTest, TranslationFirstKeepsTheOrientationThenTurnsLikeThePaperProtocol) {
  const SimulationTruth truth = Scan(ScanProtocol::kOperatorTranslationFirst);
  EXPECT_LT(LargestTurnDeg(truth, 0, 100), 1e-6);
  EXPECT_GT(LargestTurnDeg(truth, 100, 300), 30);
}

TEST(OperatorProtocolTest, NoTiltFirstOnlyTwistsThenTurnsLikeThePaperProtocol) {
  const SimulationTruth poor = Scan(ScanProtocol::kOperatorNoTiltFirst);
  const SimulationTruth no_tilt = Scan(ScanProtocol::kNoTilt);
  // The first third is the no-tilt motion itself (same seed, same signals).
  for (int f = 0; f < 100; ++f) {
    EXPECT_LT((poor.true_tracker_from_probe[f] - no_tilt.true_tracker_from_probe[f]).norm(), 1e-9)
        << "frame " << f;
  }
  EXPECT_GT(LargestTurnDeg(poor, 115, 300), LargestTurnDeg(no_tilt, 115, 300));
}

}  // namespace
}  // namespace uscal
