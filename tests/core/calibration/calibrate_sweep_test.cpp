// The many-seed sweeps behind calibrate_test.cpp's few-seed checks (label slow).
#include <gtest/gtest.h>

#include "tests/core/calibration/calibration_cases.h"

namespace uscal {
namespace {

class MethodSweepTest : public ::testing::TestWithParam<testing::MethodCase> {};

TEST_P(MethodSweepTest, RecoveredWithinThePredictedPrecisionOverOneHundredSeeds) {
  testing::ExpectRecoveredWithinPrediction(GetParam(), 100, 100);
}

TEST_P(MethodSweepTest, RansacKeepsTheTruthOverTwentySeeds) {
  testing::ExpectRansacKeepsTheAnswer(GetParam(), 100, 20);
}

std::string CaseName(const ::testing::TestParamInfo<testing::MethodCase>& info) {
  std::string name = info.param.name + (info.param.moving_phantom ? "_moving" : "");
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, MethodSweepTest, ::testing::ValuesIn(testing::AllMethodCases()), CaseName);

}  // namespace
}  // namespace uscal
