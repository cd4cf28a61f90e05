// `uscal evaluate` and `uscal reproduce` end to end, as a user runs them (cli.md): calibration
// files and points written with core/io, the built binary run, its output and files read back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/evaluation/point_views.h"
#include "core/io/igstk_xml.h"
#include "core/io/points_csv.h"
#include "core/util/atomic_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// One line on stderr that names `what`.
void ExpectOneLineNaming(const testing::CliRun& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

ProbeFromImage Calibration(double dz) {
  Eigen::Matrix3d r;
  r << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // image u -> probe y, v -> z, normal -> x
  return ProbeFromImage(r, Eigen::Vector3d(5, -10, 60 + dz), 0.0834, 0.0834);
}

class EvaluateCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    WriteCalibrationXml(Calibration(0), 0.5, "trial 1", dir_ + "/a.xml");
    WriteCalibrationXml(Calibration(1), 0.6, "trial 2", dir_ + "/b.xml");
    PointViewOptions options;
    options.views_per_point = 8;
    std::mt19937_64 rng(3);
    WritePointsCsv(SimulatePointViews(EightPinPhantom(Eigen::Vector3d(0, 0, -20)),
                                      Calibration(0), options, rng),
                   dir_ + "/pins.csv");
    options.views_per_point = 49;
    WritePointsCsv(SimulatePointViews({{"cross", Eigen::Vector3d(0, 0, -20)}}, Calibration(0),
                                      options, rng),
                   dir_ + "/cross.csv");
    std::ofstream(dir_ + "/dist.csv") << "label_a,label_b,distance_mm\n"
                                         "pin1,pin2,100\npin2,pin3,100\npin1,pin5,100\n";
  }
  std::string dir_;
};

TEST_F(EvaluateCliTest, PrecisionPrintsTable4AndWritesHtmlAndJson) {
  const testing::CliRun r = testing::RunUscal(dir_, "evaluate precision " + dir_ + "/a.xml " + dir_ +
                                         "/b.xml --html " + dir_ + "/p.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Shifted 1 mm along z: every image point moves 1 mm.
  EXPECT_NE(r.out.find("1 pairs, mean 1.00 mm, max 1.00 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("median 1.00 mm"), std::string::npos) << r.out;
  EXPECT_EQ(ReadWholeFile(dir_ + "/p.html").rfind("<!DOCTYPE html>", 0), 0u);
  const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(dir_ + "/p.json"));
  EXPECT_EQ(j["evaluation"]["calibration_precision"]["summary"]["count"], 1);
  EXPECT_EQ(j["calibrations"].size(), 2u);
}

TEST_F(EvaluateCliTest, ReconstructionAccuracyAndValidate) {
  const std::string common = " --calibration " + dir_ + "/a.xml --points ";
  testing::CliRun r = testing::RunUscal(dir_, "evaluate reconstruction" + common + dir_ + "/cross.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1176 pairs of views"), std::string::npos) << r.out;
  r = testing::RunUscal(dir_, "evaluate accuracy" + common + dir_ + "/pins.csv --distances " + dir_ +
                         "/dist.csv --json " + dir_ + "/acc.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(ReadWholeFile(dir_ + "/acc.json"))["evaluation"]
                ["reconstruction_accuracy"]["summary"]["count"],
            3 * 64);
  r = testing::RunUscal(dir_, "evaluate validate" + common + dir_ + "/cross.csv --target 0,0,-20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("validation (point, 49 points)"), std::string::npos) << r.out;
}

TEST_F(EvaluateCliTest, BadInputGivesExitTwoAndOneLine) {
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate precision " + dir_ + "/a.xml " + dir_ + "/none.xml"),
                      "none.xml");
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate precision " + dir_ + "/a.xml"), "at least two");
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate precision " + dir_ + "/a.xml " + dir_ +
                                         "/b.xml --corner 639"),
                      "--corner");
  std::ofstream(dir_ + "/bad_dist.csv") << "label_a,label_b,distance_mm\npin1,pin9,100\n";
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate accuracy --calibration " + dir_ + "/a.xml --points " +
                                         dir_ + "/pins.csv --distances " + dir_ + "/bad_dist.csv"),
                      "bad_dist.csv:2: label 'pin9'");
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate validate --calibration " + dir_ + "/a.xml --points " +
                                         dir_ + "/cross.csv"),
                      "no target position");
  ExpectOneLineNaming(testing::RunUscal(dir_, "evaluate validate --calibration " + dir_ + "/a.xml --points " +
                                         dir_ + "/cross.csv --phantom wire"),
                      "--phantom-def");
  // Nothing half-written is left behind by a failed run.
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/none.html"));
}

TEST(ReproduceCliTest, WritesTheTablesKeepingTheDiscussion) {
  const std::string dir = testing::TempDir("ReproduceCliTest");
  std::ofstream(dir + "/repro.md") << "# title\n\n## Discussion\nby hand\n";
  // No generated block yet: the file is started anew with the block; then the discussion
  // written after it survives the next run.
  testing::CliRun r = testing::RunUscal(dir, "reproduce prager1998 --trials 3 --out " + dir + "/repro.md");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Table 6."), std::string::npos);
  EXPECT_NE(r.out.find("elapsed_s: "), std::string::npos);
  std::ofstream(dir + "/repro.md", std::ios::app) << "\n## Discussion\nkept\n";
  r = testing::RunUscal(dir, "reproduce prager1998 --trials 3 --out " + dir + "/repro.md");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = ReadWholeFile(dir + "/repro.md");
  EXPECT_NE(md.find("kept"), std::string::npos);
  EXPECT_NE(md.find("--trials 3"), std::string::npos);
  ExpectOneLineNaming(testing::RunUscal(dir, "reproduce prager1998 --out /nonexistent/x.md"), "--out");
  ExpectOneLineNaming(testing::RunUscal(dir, "reproduce prager1998 --trials 1 --out " + dir + "/r.md"),
                      "trials");
}

}  // namespace
}  // namespace uscal
