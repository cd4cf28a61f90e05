// An infinite condition number (a parameter not identified at all) is written as the string
// "inf" in the JSON reports, not as null (docs/formats-conventions.md).
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "core/calibration/calibration_report.h"
#include "core/calibration/pivot_calibration.h"

namespace uscal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ReportJsonInfinityTest, CalibrationReportWritesInf) {
  CalibrationReport report;
  report.condition_numbers = {kInf, 4867, 87.5};
  const nlohmann::json j = nlohmann::json::parse(report.ToJson());
  EXPECT_EQ(j["condition_numbers"]["all"], "inf");
  EXPECT_EQ(j["condition_numbers"]["identifiable"], 4867);
  EXPECT_EQ(j["condition_numbers"]["scaled"], 87.5);
}

TEST(ReportJsonInfinityTest, PivotReportWritesInf) {
  PivotReport report;
  report.condition_number = kInf;
  EXPECT_EQ(nlohmann::json::parse(report.ToJson())["condition_number"], "inf");
  report.condition_number = 12.5;
  EXPECT_EQ(nlohmann::json::parse(report.ToJson())["condition_number"], 12.5);
}

}  // namespace
}  // namespace uscal
