#include "core/simulation/truth_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

SimulationTruth SmallTruth(Phantom phantom) {
  SimulationOptions o;
  o.phantom = phantom;
  o.frames = 30;
  o.render_images = false;
  o.outlier_fraction = 0.1;
  o.moving_phantom = phantom == Phantom::kThreeWire;
  return Simulate(o).truth;
}

TEST(TruthJson, HasTheContractKeys) {
  const nlohmann::json root = nlohmann::json::parse(SimulationTruthJson(SmallTruth(Phantom::kThreeWire)));
  for (const char* key : {"phantom", "seed", "probe_from_image", "sx", "sy",
                          "tracker_from_phantom", "image_size", "noise", "features"}) {
    EXPECT_TRUE(root.contains(key)) << key;
  }
  EXPECT_EQ(root["phantom"], "three-wire");
  EXPECT_EQ(root["probe_from_image"].size(), 16u);
  EXPECT_EQ(root["image_size"], nlohmann::json::array({640, 480}));
  EXPECT_EQ(root["features"].size(), 30u);
  EXPECT_EQ(root["features"][0]["frame"], 0);
  EXPECT_DOUBLE_EQ(root["noise"]["noise_position_mm"].get<double>(), 0.8);
  EXPECT_NEAR(root["sx"].get<double>(), 40.0 / 480, 1e-15);
}

TEST(TruthJson, RoundTripsEveryPhantom) {
  const std::string dir = testing::TempDir("TruthJson_RoundTrips");
  for (Phantom phantom : {Phantom::kCrossWire, Phantom::kThreeWire,
                                   Phantom::kCambridge, Phantom::kPointer,
                                   Phantom::kPivot}) {
    const SimulationTruth truth = SmallTruth(phantom);
    const std::string path = dir + "/" + PhantomName(phantom) + ".truth.json";
    WriteSimulationTruth(truth, path);
    const SimulationTruth back = ReadSimulationTruth(path);
    EXPECT_EQ(back.phantom, phantom);
    EXPECT_EQ(back.seed, truth.seed);
    EXPECT_MATRIX_NEAR(back.probe_from_image.Matrix4(), truth.probe_from_image.Matrix4(), 1e-12);
    EXPECT_MATRIX_NEAR(back.tracker_from_phantom, truth.tracker_from_phantom, 0);
    EXPECT_EQ(back.width, truth.width);
    EXPECT_EQ(back.height, truth.height);
    EXPECT_EQ(back.outlier_frames, truth.outlier_frames);
    EXPECT_DOUBLE_EQ(back.options.outlier_fraction, 0.1);
    EXPECT_EQ(back.options.moving_phantom, truth.options.moving_phantom);
    ASSERT_EQ(back.features.size(), truth.features.size());
    for (size_t i = 0; i < truth.features.size(); ++i) {
      EXPECT_EQ(back.features[i].labels, truth.features[i].labels);
      ASSERT_EQ(back.features[i].points.size(), truth.features[i].points.size());
      for (size_t k = 0; k < truth.features[i].points.size(); ++k) {
        EXPECT_EQ(back.features[i].points[k], truth.features[i].points[k]);  // 17 digits
      }
    }
    ASSERT_EQ(back.true_tracker_from_probe.size(), truth.true_tracker_from_probe.size());
    ASSERT_EQ(back.true_tracker_from_stylus.size(), truth.true_tracker_from_stylus.size());
    EXPECT_EQ(back.tip_in_stylus, truth.tip_in_stylus);
    EXPECT_EQ(back.pivot_in_tracker, truth.pivot_in_tracker);
    EXPECT_EQ(back.options.tilt_range_deg, -1) << "the protocol's range, not written";
  }
  SimulationTruth narrowed = SmallTruth(Phantom::kCambridge);
  narrowed.options.tilt_range_deg = 12.5;
  narrowed.options.twist_range_deg = 0;
  WriteSimulationTruth(narrowed, dir + "/narrowed.truth.json");
  const SimulationTruth back = ReadSimulationTruth(dir + "/narrowed.truth.json");
  EXPECT_EQ(back.options.tilt_range_deg, 12.5);
  EXPECT_EQ(back.options.rock_range_deg, -1);
  EXPECT_EQ(back.options.twist_range_deg, 0);
}

void ExpectOneLineError(const std::string& dir, const std::string& name, const std::string& text,
                        const std::string& expected) {
  const std::string path = dir + "/" + name;
  WriteFileAtomically(path, text);
  try {
    ReadSimulationTruth(path);
    ADD_FAILURE() << name << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(TruthJson, MalformedFilesGiveOneClearLine) {
  const std::string dir = testing::TempDir("TruthJson_Malformed");
  const std::string good = SimulationTruthJson(SmallTruth(Phantom::kCambridge));
  ExpectOneLineError(dir, "truncated.json", good.substr(0, good.size() / 2), "not valid JSON");
  ExpectOneLineError(dir, "empty.json", "", "not valid JSON");
  ExpectOneLineError(dir, "array.json", "[1, 2]", "expected a JSON object");
  nlohmann::json root = nlohmann::json::parse(good);
  const auto with = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json copy = root;
    change(copy);
    return copy.dump();
  };
  ExpectOneLineError(dir, "no_features.json", with([](auto& j) { j.erase("features"); }),
                     "'features': missing");
  ExpectOneLineError(dir, "short_matrix.json",
                     with([](auto& j) { j["probe_from_image"].erase(0); }),
                     "'probe_from_image': expected 16 numbers");
  ExpectOneLineError(dir, "text_matrix.json",
                     with([](auto& j) { j["tracker_from_phantom"][3] = "x"; }),
                     "'tracker_from_phantom': expected a number");
  ExpectOneLineError(dir, "bad_phantom.json", with([](auto& j) { j["phantom"] = "bead"; }),
                     "'phantom': expected one of");
  ExpectOneLineError(dir, "negative_seed.json", with([](auto& j) { j["seed"] = -3; }),
                     "'seed'");
  ExpectOneLineError(dir, "bad_size.json", with([](auto& j) { j["image_size"] = {640.5, 480}; }),
                     "'image_size'");
  ExpectOneLineError(dir, "bad_point.json",
                     with([](auto& j) { j["features"][0]["points"] = {{1, 2, 3}}; }),
                     "'features.points': expected 2 numbers");
  ExpectOneLineError(dir, "bad_labels.json",
                     with([](auto& j) { j["features"][0]["labels"] = {"a", "b", "c"}; }),
                     "'features.labels'");
  ExpectOneLineError(dir, "bad_scale.json", with([](auto& j) { j["sx"] = 1.0; }), "'sx'");
  try {
    ReadSimulationTruth(dir + "/absent.json");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json"), std::string::npos);
  }
}

// Before: a kill between simulate's two renames left a new sequence beside an old truth, and
// nothing told them apart. Now both carry one scan id, checked when read together.
TEST(TruthJson, SequenceAndTruthCarryOneScanIdCheckedWhenReadTogether) {
  const std::string dir = testing::TempDir("TruthJson_ScanId");
  SimulationOptions o;
  o.phantom = Phantom::kPivot;
  o.frames = 20;
  SimulatedScan scan = Simulate(o);
  WriteSimulatedScan(&scan, dir + "/s.igs.mha");
  EXPECT_EQ(ReadSimulationTruthOf(dir + "/s.igs.mha").seed, scan.truth.seed);
  const std::string id = ScanIdOf(scan.truth);
  EXPECT_EQ(id.size(), 16u);
  const nlohmann::json truth = nlohmann::json::parse(ReadWholeFile(TruthPathForSequence(dir + "/s.igs.mha")));
  EXPECT_EQ(truth["scan_id"], id);
  EXPECT_NE(ReadWholeFile(dir + "/s.igs.mha").find("UscalScanId = " + id + "\n"), std::string::npos);
  // Same options, same id (same bytes); another seed, another id.
  EXPECT_EQ(ScanIdOf(Simulate(o).truth), id);
  o.seed = 2;
  const SimulatedScan other = Simulate(o);
  EXPECT_NE(ScanIdOf(other.truth), id);
  // The truth of another run beside this sequence: refused, naming the truth.
  WriteSimulationTruth(other.truth, TruthPathForSequence(dir + "/s.igs.mha"));
  try {
    ReadSimulationTruthOf(dir + "/s.igs.mha");
    ADD_FAILURE() << "a truth of another run was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(dir + "/s.truth.json: scan_id '", 0), 0u) << message;
    EXPECT_NE(message.find("from different runs of uscal simulate"), std::string::npos) << message;
  }
}

TEST(TruthJson, PathBesideTheSequence) {
  EXPECT_EQ(TruthPathForSequence("out/S.igs.mha"), "out/S.truth.json");
  EXPECT_EQ(TruthPathForSequence("S.igs.mhd"), "S.truth.json");
  EXPECT_EQ(TruthPathForSequence("demo.mha"), "demo.truth.json");
  EXPECT_EQ(TruthPathForSequence("demo"), "demo.truth.json");
}

}  // namespace
}  // namespace uscal
