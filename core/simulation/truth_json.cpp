#include "core/simulation/truth_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/simulation/advice_following_operator.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {
namespace {

using nlohmann::json;

json MatrixJson(const Eigen::Matrix4d& m) {
  json values = json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) values.push_back(m(r, c));
  }
  return values;
}

// What an operator who follows advice heard and how it replied: the heard list makes the
// scan again (ReadSimulationTruth reads it back); the reactions explain it.
json OperatorJson(const SimulationOptions& o) {
  json heard = json::array();
  for (const HeardAdvice& advice : o.operator_advice) {
    json motions = json::array();
    for (const ProbeMotion motion : advice.motions) motions.push_back(ProbeMotionName(motion));
    heard.push_back({{"time_s", advice.time_s}, {"motions", motions}});
  }
  json reactions = json::array();
  const std::optional<AdviceFollowingOperator> person =
      OperatorFor(o.protocol, o.seed, o.operator_advice);
  for (const OperatorReaction& r : person->reactions()) {
    reactions.push_back({{"motion", ProbeMotionName(r.motion)},
                         {"advised_s", r.advised_s},
                         {"start_s", r.start_s},
                         {"full_s", r.full_s}});
  }
  return {{"heard", heard}, {"reactions", reactions}};
}

json VectorJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json MatricesJson(const std::vector<Eigen::Matrix4d>& matrices) {
  json list = json::array();
  for (const Eigen::Matrix4d& m : matrices) list.push_back(MatrixJson(m));
  return list;
}

// Readers: each names the file and the key in its one-line message.
class TruthReader {
 public:
  TruthReader(std::string path, const json& root) : path_(std::move(path)), root_(root) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    ThrowInputError(path_, 0, "key '" + key + "': " + what);
  }
  const json& Required(const json& object, const std::string& key) const {
    if (!object.is_object() || !object.contains(key)) Fail(key, "missing");
    return object.at(key);
  }
  double Number(const json& value, const std::string& key) const {
    if (!value.is_number()) Fail(key, "expected a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) Fail(key, "not a finite number");
    return number;
  }
  std::vector<double> Numbers(const json& value, const std::string& key, size_t count) const {
    if (!value.is_array() || value.size() != count) {
      Fail(key, "expected " + std::to_string(count) + " numbers");
    }
    std::vector<double> numbers;
    for (const json& item : value) numbers.push_back(Number(item, key));
    return numbers;
  }
  Eigen::Matrix4d Matrix(const json& value, const std::string& key) const {
    const std::vector<double> v = Numbers(value, key, 16);
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = v[i];
    return m;
  }
  std::vector<Eigen::Matrix4d> OptionalMatrices(const std::string& key) const {
    std::vector<Eigen::Matrix4d> matrices;
    if (!root_.contains(key)) return matrices;
    const json& list = root_.at(key);
    if (!list.is_array()) Fail(key, "expected a list of 16-number matrices");
    for (const json& item : list) matrices.push_back(Matrix(item, key));
    return matrices;
  }
  std::vector<int> OptionalFrames(const std::string& key) const {
    std::vector<int> frames;
    if (!root_.contains(key)) return frames;
    const json& list = root_.at(key);
    if (!list.is_array()) Fail(key, "expected a list of frame numbers");
    for (const json& item : list) {
      if (!item.is_number_integer()) Fail(key, "expected integer frame numbers");
      frames.push_back(item.get<int>());
    }
    return frames;
  }
  Eigen::Vector3d OptionalVector(const std::string& key) const {
    if (!root_.contains(key)) return Eigen::Vector3d::Zero();
    const std::vector<double> v = Numbers(root_.at(key), key, 3);
    return {v[0], v[1], v[2]};
  }

 private:
  std::string path_;
  const json& root_;
};


// The truth without its scan_id, the content the id is a hash of.
json TruthJson(const SimulationTruth& truth) {
  const SimulationOptions& o = truth.options;
  json root;
  root["phantom"] = PhantomName(truth.phantom);
  root["seed"] = truth.seed;
  root["probe_from_image"] = MatrixJson(truth.probe_from_image.Matrix4());
  root["sx"] = truth.probe_from_image.sx();
  root["sy"] = truth.probe_from_image.sy();
  root["tracker_from_phantom"] = MatrixJson(truth.tracker_from_phantom);
  root["image_size"] = json::array({truth.width, truth.height});
  root["noise"] = {{"protocol", ProtocolName(o.protocol)},
                   {"frames", o.FrameCount()},
                   {"noise_position_mm", o.noise_position_mm},
                   {"noise_rotation_deg", o.noise_rotation_deg},
                   {"outlier_fraction", o.outlier_fraction},
                   {"latency_s", o.latency_s},
                   {"dropout_fraction", o.dropout_fraction},
                   {"frame_rate_hz", o.frame_rate_hz},
                   {"depth_mm", o.depth_mm},
                   {"probe", ProbeGeometryName(o.probe)},
                   {"moving_phantom", o.moving_phantom},
                   {"phantom_definition", o.phantom_definition.name}};
  // Only when asked for: the protocol's ranges otherwise.
  using Range = std::pair<const char*, double>;
  for (const auto& [key, range] : {Range{"tilt_range_deg", o.tilt_range_deg},
                                   Range{"rock_range_deg", o.rock_range_deg},
                                   Range{"twist_range_deg", o.twist_range_deg}}) {
    if (range >= 0) root["noise"][key] = range;
  }
  if (o.depth_range_fraction >= 0) root["noise"]["depth_range_fraction"] = o.depth_range_fraction;
  if (FollowsAdvice(o.protocol)) root["operator"] = OperatorJson(o);
  json features = json::array();
  for (const FeatureTruth& f : truth.features) {
    json points = json::array();
    for (const Eigen::Vector2d& p : f.points) points.push_back(json::array({p.x(), p.y()}));
    features.push_back({{"frame", f.frame}, {"points", points}, {"labels", f.labels}});
  }
  root["features"] = features;
  root["outlier_frames"] = truth.outlier_frames;
  root["dropout_frames"] = truth.dropout_frames;
  if (truth.phantom == Phantom::kPointer || truth.phantom == Phantom::kPivot) {
    root["tip_in_stylus"] = VectorJson(truth.tip_in_stylus);
  }
  if (truth.phantom == Phantom::kPivot) {
    root["pivot_in_tracker"] = VectorJson(truth.pivot_in_tracker);
  }
  root["true_tracker_from_probe"] = MatricesJson(truth.true_tracker_from_probe);
  if (o.moving_phantom) root["true_tracker_from_phantom"] = MatricesJson(truth.true_tracker_from_phantom);
  if (!truth.true_tracker_from_stylus.empty()) {
    root["true_tracker_from_stylus"] = MatricesJson(truth.true_tracker_from_stylus);
  }
  return root;
}

// 64-bit FNV-1a (Fowler, Noll and Vo): a fingerprint of content, not a cryptographic hash.
std::string Fingerprint(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::vector<HeardAdvice> ReadHeardAdvice(const TruthReader& in, const json& person) {
  if (!person.is_object()) in.Fail("operator", "expected an object");
  const json& heard = in.Required(person, "heard");
  if (!heard.is_array()) in.Fail("operator.heard", "expected a list");
  std::vector<HeardAdvice> history;
  for (const json& entry : heard) {
    HeardAdvice advice;
    advice.time_s = in.Number(in.Required(entry, "time_s"), "operator.heard.time_s");
    const json& motions = in.Required(entry, "motions");
    if (!motions.is_array()) in.Fail("operator.heard.motions", "expected a list");
    for (const json& name : motions) {
      const std::optional<ProbeMotion> motion =
          name.is_string() ? ParseProbeMotion(name.get<std::string>()) : std::nullopt;
      if (!motion) in.Fail("operator.heard.motions", "expected tilt, rock, twist, depth, lateral");
      advice.motions.push_back(*motion);
    }
    history.push_back(advice);
  }
  return history;
}

}  // namespace

std::string ScanIdOf(const SimulationTruth& truth) { return Fingerprint(TruthJson(truth).dump(1)); }

std::string OperatorLogJson(const SimulationOptions& options) {
  return FollowsAdvice(options.protocol) ? OperatorJson(options).dump() : "null";
}

std::string SimulationTruthJson(const SimulationTruth& truth) {
  json root = TruthJson(truth);
  root["scan_id"] = Fingerprint(root.dump(1));
  return root.dump(1) + "\n";
}

void WriteSequenceWithTruth(TrackedSequence* sequence, json truth,
                            const std::string& sequence_path, const SequenceWriteOptions& options) {
  const std::string id = Fingerprint(truth.dump(1));
  truth["scan_id"] = id;
  auto& header = sequence->extra_header;
  header.erase(std::remove_if(header.begin(), header.end(),
                              [](const auto& field) { return field.first == kScanIdHeaderKey; }),
               header.end());
  header.emplace_back(kScanIdHeaderKey, id);
  AtomicFileWriter truth_file(TruthPathForSequence(sequence_path));
  truth_file.Write(truth.dump(1) + "\n");
  WriteSequenceMetafile(*sequence, sequence_path, options);
  truth_file.Commit();
}

void WriteSimulatedScan(SimulatedScan* scan, const std::string& sequence_path,
                        const SequenceWriteOptions& options) {
  WriteSequenceWithTruth(&scan->sequence, TruthJson(scan->truth), sequence_path, options);
}

void CheckSameScan(const std::string& sequence_path, const std::string& truth_path) {
  json root;
  try {
    root = json::parse(ReadTextFile(truth_path, InputKind::kJson));
  } catch (const json::parse_error& e) {
    ThrowInputError(truth_path, 0, std::string("not JSON: ") + e.what());
  }
  const auto id = root.is_object() ? root.find("scan_id") : root.end();
  if (id == root.end()) return;  // no id to check
  const std::string truth_id = id->is_string() ? id->get<std::string>() : "";
  const TrackedSequence header = SequenceMetafileReader(sequence_path).sequence_header();
  std::string sequence_id;
  for (const auto& [key, value] : header.extra_header) {
    if (key == kScanIdHeaderKey) sequence_id = value;
  }
  if (truth_id != sequence_id) {
    ThrowInputError(truth_path, 0,
                    "scan_id '" + truth_id + "' is not the UscalScanId '" + sequence_id + "' of " +
                        sequence_path + ": the two files are from different runs of uscal simulate");
  }
}

SimulationTruth ReadSimulationTruthOf(const std::string& sequence_path) {
  const std::string truth_path = TruthPathForSequence(sequence_path);
  CheckSameScan(sequence_path, truth_path);
  return ReadSimulationTruth(truth_path);
}

void WriteSimulationTruth(const SimulationTruth& truth, const std::string& path) {
  WriteFileAtomically(path, SimulationTruthJson(truth));
}

SimulationTruth ReadSimulationTruth(const std::string& path) {
  const std::string text = ReadTextFile(path, InputKind::kJson);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number beyond a double
    ThrowInputError(path, 0, std::string("not valid JSON (") + e.what() + ")");
  }
  const TruthReader in(path, root);
  if (!root.is_object()) in.Fail("(root)", "expected a JSON object");
  SimulationTruth truth;
  const json& phantom = in.Required(root, "phantom");
  const auto parsed = phantom.is_string() ? ParsePhantom(phantom.get<std::string>())
                                          : std::nullopt;
  if (!parsed) in.Fail("phantom", "expected one of " + AllPhantomNames());
  truth.phantom = *parsed;
  const json& seed = in.Required(root, "seed");
  if (!seed.is_number_unsigned()) in.Fail("seed", "expected a non-negative integer");
  truth.seed = seed.get<uint64_t>();
  const Eigen::Matrix4d probe_from_image =
      in.Matrix(in.Required(root, "probe_from_image"), "probe_from_image");
  truth.probe_from_image = ProbeFromImage::FromAffine(probe_from_image.topRows<3>());
  const double sx = in.Number(in.Required(root, "sx"), "sx");
  const double sy = in.Number(in.Required(root, "sy"), "sy");
  if (std::abs(sx - truth.probe_from_image.sx()) > 1e-9 * sx ||
      std::abs(sy - truth.probe_from_image.sy()) > 1e-9 * sy) {
    in.Fail("sx", "sx, sy disagree with the column norms of probe_from_image");
  }
  truth.tracker_from_phantom =
      in.Matrix(in.Required(root, "tracker_from_phantom"), "tracker_from_phantom");
  const std::vector<double> size = in.Numbers(in.Required(root, "image_size"), "image_size", 2);
  if (size[0] < 0 || size[1] < 0 || size[0] != std::floor(size[0]) ||
      size[1] != std::floor(size[1]) || size[0] > 1e5 || size[1] > 1e5) {
    in.Fail("image_size", "expected two non-negative integers");
  }
  truth.width = static_cast<int>(size[0]);
  truth.height = static_cast<int>(size[1]);

  SimulationOptions& o = truth.options;
  o.phantom = truth.phantom;
  o.seed = truth.seed;
  o.width = truth.width;
  o.height = truth.height;
  const json& noise = in.Required(root, "noise");
  if (!noise.is_object()) in.Fail("noise", "expected an object");
  const auto number = [&](const char* key, double* value) {
    if (noise.contains(key)) *value = in.Number(noise.at(key), std::string("noise.") + key);
  };
  number("noise_position_mm", &o.noise_position_mm);
  number("noise_rotation_deg", &o.noise_rotation_deg);
  number("outlier_fraction", &o.outlier_fraction);
  number("latency_s", &o.latency_s);
  number("dropout_fraction", &o.dropout_fraction);
  number("frame_rate_hz", &o.frame_rate_hz);
  number("depth_mm", &o.depth_mm);
  number("tilt_range_deg", &o.tilt_range_deg);
  number("rock_range_deg", &o.rock_range_deg);
  number("twist_range_deg", &o.twist_range_deg);
  number("depth_range_fraction", &o.depth_range_fraction);
  if (noise.contains("protocol")) {
    const json& value = noise.at("protocol");
    const auto protocol = value.is_string() ? ParseScanProtocol(value.get<std::string>())
                                            : std::nullopt;
    if (!protocol) in.Fail("noise.protocol", "expected one of " + AllProtocolNames());
    o.protocol = *protocol;
  }
  if (root.contains("operator")) o.operator_advice = ReadHeardAdvice(in, root.at("operator"));
  if (noise.contains("probe")) {
    const json& value = noise.at("probe");
    const auto probe = value.is_string() ? ParseProbeGeometry(value.get<std::string>())
                                         : std::nullopt;
    if (!probe) in.Fail("noise.probe", "expected linear or curvilinear");
    o.probe = *probe;
  }
  if (noise.contains("moving_phantom")) {
    if (!noise.at("moving_phantom").is_boolean()) in.Fail("noise.moving_phantom", "expected true or false");
    o.moving_phantom = noise.at("moving_phantom").get<bool>();
  }

  const json& features = in.Required(root, "features");
  if (!features.is_array()) in.Fail("features", "expected a list");
  for (const json& entry : features) {
    FeatureTruth f;
    const json& frame = in.Required(entry, "frame");
    if (!frame.is_number_integer() || frame.get<int64_t>() < 0) {
      in.Fail("features.frame", "expected a non-negative integer");
    }
    f.frame = frame.get<int>();
    const json& points = in.Required(entry, "points");
    if (!points.is_array()) in.Fail("features.points", "expected a list of [u, v]");
    for (const json& point : points) {
      const std::vector<double> uv = in.Numbers(point, "features.points", 2);
      f.points.emplace_back(uv[0], uv[1]);
    }
    if (entry.contains("labels")) {
      const json& labels = entry.at("labels");
      if (!labels.is_array() || labels.size() != f.points.size()) {
        in.Fail("features.labels", "expected one label per point");
      }
      for (const json& label : labels) {
        if (!label.is_string()) in.Fail("features.labels", "expected strings");
        f.labels.push_back(label.get<std::string>());
      }
    } else {
      f.labels.assign(f.points.size(), "");
    }
    truth.features.push_back(std::move(f));
  }
  o.frames = static_cast<int>(truth.features.size());
  truth.outlier_frames = in.OptionalFrames("outlier_frames");
  truth.dropout_frames = in.OptionalFrames("dropout_frames");
  truth.tip_in_stylus = in.OptionalVector("tip_in_stylus");
  truth.pivot_in_tracker = in.OptionalVector("pivot_in_tracker");
  truth.true_tracker_from_probe = in.OptionalMatrices("true_tracker_from_probe");
  truth.true_tracker_from_phantom = in.OptionalMatrices("true_tracker_from_phantom");
  truth.true_tracker_from_stylus = in.OptionalMatrices("true_tracker_from_stylus");
  if (truth.true_tracker_from_phantom.empty()) {
    truth.true_tracker_from_phantom.assign(truth.features.size(), truth.tracker_from_phantom);
  }
  return truth;
}

std::string PathBesideSequence(const std::string& sequence_path, const std::string& suffix) {
  for (const char* extension : {".igs.mha", ".igs.mhd", ".igs.nrrd", ".mha", ".mhd", ".nrrd"}) {
    const std::string ending(extension);
    if (sequence_path.size() > ending.size() &&
        sequence_path.compare(sequence_path.size() - ending.size(), ending.size(), ending) == 0) {
      return sequence_path.substr(0, sequence_path.size() - ending.size()) + suffix;
    }
  }
  return sequence_path + suffix;
}

std::string TruthPathForSequence(const std::string& sequence_path) {
  return PathBesideSequence(sequence_path, ".truth.json");
}

}  // namespace uscal
