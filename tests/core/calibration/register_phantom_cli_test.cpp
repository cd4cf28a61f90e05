// `uscal simulate --phantom stylus-landmarks` and `uscal register-phantom` end to end, as a
// user runs them, on the landmarks of PLUS's fCal 2.0 device set.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/plus_config.h"
#include "core/util/atomic_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";

Eigen::Matrix4d MatrixOf(const nlohmann::json& numbers) {
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = numbers.at(i).get<double>();
  return m;
}

TEST(RegisterPhantomCliTest, RecoversTheSimulatedRegistrationAndWritesTheDeviceSet) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("RegisterPhantomCli");
  const testing::CliRun simulated =
      testing::RunUscal(dir, "simulate --phantom stylus-landmarks --plus-config " + config +
                                 " --seed 4 --noise-pos 0.3 --noise-rot 0.1"
                                 " --out " +
                                 dir + "/touch.igs.mha");
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const testing::CliRun run =
      testing::RunUscal(dir, "register-phantom --plus-config " + config + " --sequence " + dir +
                                 "/touch.igs.mha --tip " + dir + "/touch.truth.json --out " + dir +
                                 "/reg.json --plus-config-out " + dir + "/registered.xml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("FRE"), std::string::npos) << run.out;
  const nlohmann::json truth = nlohmann::json::parse(ReadWholeFile(dir + "/touch.truth.json"));
  const nlohmann::json reg = nlohmann::json::parse(ReadWholeFile(dir + "/reg.json"));
  const Eigen::Matrix4d expected = MatrixOf(truth["reference_from_phantom"]);
  const Eigen::Matrix4d found = MatrixOf(reg["reference_from_phantom"]);
  const double predicted = reg["predicted_tre_at_centroid_mm"].get<double>();
  EXPECT_GT(predicted, 0);
  EXPECT_LT((found.topRightCorner<3, 1>() - expected.topRightCorner<3, 1>()).norm(), 5 * predicted);
  EXPECT_EQ(reg["landmarks"].size(), 8u);
  // The device set written reads back with the new Phantom->Reference and its FRE as Error.
  const PlusConfiguration written = ReadPlusConfiguration(dir + "/registered.xml");
  ASSERT_TRUE(written.ReferenceFromPhantom());
  EXPECT_LT((*written.ReferenceFromPhantom() - found).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(written.FindTransform("Phantom", "Reference")->error_mm, reg["fre_mm"].get<double>(),
              1e-5);
}

// simulate's sequence and truth carry one scan id (issue 21), the stylus-landmarks pair too;
// register-phantom reads them together, so a truth of another run is refused.
TEST(RegisterPhantomCliTest, ATruthOfAnotherRunIsRefused) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("RegisterPhantomCliScanId");
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(testing::RunUscal(dir, "simulate --phantom stylus-landmarks --plus-config " + config +
                                         " --seed " + (run[0] == 'a' ? "4" : "5") + " --out " +
                                         dir + "/" + run + ".igs.mha")
                  .exit_code,
              0);
  }
  const nlohmann::json truth = nlohmann::json::parse(ReadWholeFile(dir + "/a.truth.json"));
  ASSERT_TRUE(truth.contains("scan_id"));
  EXPECT_NE(ReadWholeFile(dir + "/a.igs.mha")
                .find("UscalScanId = " + truth["scan_id"].get<std::string>() + "\n"),
            std::string::npos);
  const testing::CliRun run = testing::RunUscal(
      dir, "register-phantom --plus-config " + config + " --sequence " + dir +
               "/a.igs.mha --tip " + dir + "/b.truth.json --out " + dir + "/reg.json");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find(dir + "/b.truth.json: scan_id"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("different runs of uscal simulate"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/reg.json"));
}

// Three landmarks on a line, or two, cannot fix the phantom's rotation: exit code 3, no output.
TEST(RegisterPhantomCliTest, DegenerateLandmarksExitWithCode3) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("RegisterPhantomCliDegenerate");
  std::string text = ReadWholeFile(config);
  const size_t begin = text.find("<Landmarks>"), end = text.find("</Landmarks>");
  ASSERT_NE(begin, std::string::npos);
  const std::string collinear =
      "<Landmarks><Landmark Name=\"a\" Position=\"0 0 0\"/><Landmark Name=\"b\" Position=\"50 0 "
      "0\"/>"
      "<Landmark Name=\"c\" Position=\"100 0 0\"/>";
  const std::string two =
      "<Landmarks><Landmark Name=\"a\" Position=\"0 0 0\"/><Landmark Name=\"b\" Position=\"50 0 "
      "0\"/>";
  for (const std::string& landmarks : {collinear, two}) {
    std::string changed = text;
    changed.replace(begin, end - begin, landmarks);
    WriteFileAtomically(dir + "/config.xml", changed);
    ASSERT_EQ(testing::RunUscal(dir, "simulate --phantom stylus-landmarks --plus-config " + dir +
                                         "/config.xml --out " + dir + "/touch.igs.mha")
                  .exit_code,
              0);
    const testing::CliRun run = testing::RunUscal(
        dir, "register-phantom --plus-config " + dir + "/config.xml --sequence " + dir +
                 "/touch.igs.mha --tip " + dir + "/touch.truth.json --out " + dir + "/reg.json");
    EXPECT_EQ(run.exit_code, 3) << run.err;
    EXPECT_NE(run.err.find("landmarks"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/reg.json"));
  }
}

}  // namespace
}  // namespace uscal
