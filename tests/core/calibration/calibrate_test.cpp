// The front doors on simulated scans at the simulator's default noise: a few seeds per
// method here (label unit); calibrate_sweep_test.cpp runs the long sweeps (label slow).
#include "core/calibration/calibrate.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/util/errors.h"
#include "tests/core/calibration/calibration_cases.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::AllMethodCases;
using testing::CalibrateCase;
using testing::MethodCase;
using testing::SimulationSettings;

class MethodTest : public ::testing::TestWithParam<MethodCase> {};

TEST_P(MethodTest, RecoversTheTruthWithinThePredictedPrecision) {
  testing::ExpectRecoveredWithinPrediction(GetParam(), 1, 5);
}

TEST_P(MethodTest, RansacKeepsTheTruthWithThirtyPercentOutliers) {
  testing::ExpectRansacKeepsTheAnswer(GetParam(), 1, 3);
}

// The degenerate protocols (cli.md: simulate --protocol): exit code 3 with the motion to add
// where the method needs it, a good calibration where it does not.
void ExpectProtocolOutcome(const MethodCase& c, ScanProtocol protocol, bool degenerate,
                           const std::vector<std::string>& must_say, const std::string& must_not_say) {
  SimulationSettings settings;
  settings.protocol = protocol;
  SimulatedScan scan;
  try {
    const CalibrationReport report = CalibrateCase(c, settings, CalibrationOptions(), &scan);
    EXPECT_FALSE(degenerate) << "no UnidentifiableError; got\n" << report.FullReport();
    EXPECT_LT(testing::CornerError(report.probe_from_image, scan), 3 * report.corner_precision_mm + 0.5);
  } catch (const UnidentifiableError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(degenerate) << message;
    EXPECT_NE(message.find("cannot determine"), std::string::npos) << message;
    for (const std::string& words : must_say) EXPECT_NE(message.find(words), std::string::npos) << message;
    if (!must_not_say.empty()) {
      EXPECT_EQ(message.find(must_not_say), std::string::npos) << message;
    }
  }
}

TEST_P(MethodTest, TranslationOnly) {
  ExpectProtocolOutcome(GetParam(), ScanProtocol::kTranslationOnly, GetParam().translation_only_degenerate,
                        {"tilt the probe", "rock the probe"}, "");
}

TEST_P(MethodTest, NoTilt) {
  ExpectProtocolOutcome(GetParam(), ScanProtocol::kNoTilt, GetParam().no_tilt_degenerate, {"tilt the probe"},
                        "twist");
}

std::string CaseName(const ::testing::TestParamInfo<MethodCase>& info) {
  std::string name = info.param.name + (info.param.moving_phantom ? "_moving" : "");
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, MethodTest, ::testing::ValuesIn(AllMethodCases()), CaseName);

TEST(CalibrateTest, CambridgeConditionNumbersFallAsInTable7) {
  const CalibrationReport report =
      CalibrateCase({"cambridge", Phantom::kCambridge}, SimulationSettings(), CalibrationOptions());
  const ConditionNumbers& k = report.condition_numbers;
  EXPECT_GT(k.all, 1e3 * k.identifiable) << "x, y, alpha of the plane are not identifiable";
  EXPECT_GT(k.identifiable, 10 * k.scaled);
  EXPECT_LT(k.scaled, 100);
}

TEST(CalibrateTest, DetmerAndLevenbergMarquardtAgree) {
  const MethodCase cross_wire{"cross-wire", Phantom::kCrossWire};
  CalibrationOptions options;
  const CalibrationReport lm = CalibrateCase(cross_wire, SimulationSettings(), options);
  options.solver = CalibrationSolver::kDetmer;
  const CalibrationReport detmer = CalibrateCase(cross_wire, SimulationSettings(), options);
  EXPECT_EQ(detmer.solver, CalibrationSolver::kDetmer);
  EXPECT_TRUE(detmer.converged);
  // The same objective (scatter around the target) over the same 8 + 3 parameters: the two
  // answers differ by far less than the data can tell apart.
  const Eigen::Vector3d corner_lm = lm.probe_from_image.PointInProbe(lm.corner.x(), lm.corner.y());
  const Eigen::Vector3d corner_detmer = detmer.probe_from_image.PointInProbe(lm.corner.x(), lm.corner.y());
  EXPECT_LT((corner_lm - corner_detmer).norm(), 0.01 * lm.corner_precision_mm);
  EXPECT_NEAR(detmer.rms_mm, lm.rms_mm, 1e-6);
}

TEST(CalibrateTest, ClosedFormSolverIsTheStartOfLevenbergMarquardt) {
  const MethodCase cambridge{"cambridge", Phantom::kCambridge};
  CalibrationOptions options;
  options.solver = CalibrationSolver::kClosedForm;
  const CalibrationReport closed = CalibrateCase(cambridge, SimulationSettings(), options);
  const CalibrationReport lm = CalibrateCase(cambridge, SimulationSettings(), CalibrationOptions());
  EXPECT_EQ(closed.iterations, 0);
  EXPECT_GE(closed.rms_mm, lm.rms_mm - 1e-9) << "LM minimises the RMS the closed form starts from";
}

TEST(CalibrateTest, ReportTextAndJsonCarryTheContractKeys) {
  const CalibrationReport report =
      CalibrateCase({"cross-wire", Phantom::kCrossWire}, SimulationSettings(), CalibrationOptions());
  const nlohmann::json j = nlohmann::json::parse(report.ToJson());
  for (const char* key : {"method", "solver", "probe_from_image", "sx", "sy", "x", "y", "z", "alpha", "beta", "gamma",
                          "rms_mm", "iterations", "condition_numbers", "frames_used", "frames_rejected",
                          "corner_precision_mm", "warnings"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["method"], "cross-wire");
  EXPECT_EQ(j["probe_from_image"].size(), 16u);
  EXPECT_TRUE(j["condition_numbers"].contains("scaled"));
  const std::string text = report.FullReport();
  for (const char* part : {"sx", "mm/pixel", "alpha", "degrees", "probe_from_image", "RMS", "Iterations",
                           "Condition numbers", "corner", "Inliers", "Warnings"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  }
  EXPECT_FALSE(report.BriefReport().empty());
}

TEST(CalibrateTest, BadInputIsAnInputError) {
  testing::SimulationSettings settings;
  const SimulatedScan scan = testing::SimulateForCalibration(settings);
  TrackedPoints points = testing::PointsFromScan(scan, 0.5, 1);
  CalibrationOptions options;
  options.source = "points.csv";
  points[3].tracker_from_probe(0, 0) = 5;  // not a rotation
  try {
    CalibratePointTarget(points, options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("row 4"), std::string::npos) << e.what();
  }
  points = testing::PointsFromScan(scan, 0.5, 1);
  EXPECT_THROW(CalibratePointer(points, options), InputError) << "no TipInTracker";
  points[0].label = "nowhere";
  EXPECT_THROW(CalibrateWirePhantom(points, BuiltInThreeWirePhantom(), options), InputError);
  points = testing::PointsFromScan(scan, 0.5, 1);
  EXPECT_THROW(CalibratePointTarget(TrackedPoints(points.begin(), points.begin() + 3), options), UnidentifiableError);
}

TEST(CalibrationOptionsTest, DefaultsAndValidation) {
  const CalibrationOptions defaults;
  std::string why;
  EXPECT_TRUE(defaults.IsValid(&why));
  EXPECT_EQ(defaults.solver, CalibrationSolver::kLevenbergMarquardt);
  EXPECT_FALSE(defaults.use_ransac);
  EXPECT_EQ(defaults.ransac.max_error, 4.0);
  EXPECT_EQ(defaults.max_scaled_condition, 1e3);
  EXPECT_EQ(DefaultRansacThreshold(CalibrationMethod::kPlane), 2.0);
  EXPECT_EQ(defaults.warn_scaled_condition, 100);
  CalibrationOptions bad;
  bad.max_iterations = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  bad = CalibrationOptions();
  bad.method = CalibrationMethod::kPlane;
  bad.solver = CalibrationSolver::kDetmer;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_EQ(ParseSolver("closed-form"), CalibrationSolver::kClosedForm);
  EXPECT_FALSE(ParseSolver("gauss").has_value());
}

}  // namespace
}  // namespace uscal
