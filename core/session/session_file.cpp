#include "core/session/session_file.h"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/io/phantom_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

using Json = nlohmann::json;

// Typed access to one object of the file, naming the key's full path in every error.
class Fields {
 public:
  Fields(const Json& object, std::string path, const std::string& file)
      : object_(object), path_(std::move(path)), file_(file) {
    if (!object_.is_object()) Fail(path_.empty() ? "the file" : path_, "expected an object");
  }

  bool Has(const char* key) const { return object_.contains(key); }
  const Json& Get(const char* key) const {
    if (!object_.contains(key)) Fail(Key(key), "missing");
    return object_.at(key);
  }
  Fields Object(const char* key) const { return Fields(Get(key), Key(key), file_); }
  double Number(const char* key) const {
    const Json& value = Get(key);
    if (!value.is_number()) Fail(Key(key), "expected a number");
    return value.get<double>();
  }
  int Integer(const char* key, int low, int high) const {
    const Json& value = Get(key);
    if (!value.is_number_integer() || value.get<int64_t>() < low || value.get<int64_t>() > high) {
      Fail(Key(key), "expected an integer in [" + std::to_string(low) + ", " +
                         std::to_string(high) + "]");
    }
    return static_cast<int>(value.get<int64_t>());
  }
  uint64_t Unsigned(const char* key) const {
    const Json& value = Get(key);
    if (!value.is_number_unsigned()) Fail(Key(key), "expected a non-negative integer");
    return value.get<uint64_t>();
  }
  bool Boolean(const char* key) const {
    const Json& value = Get(key);
    if (!value.is_boolean()) Fail(Key(key), "expected true or false");
    return value.get<bool>();
  }
  std::string String(const char* key) const {
    const Json& value = Get(key);
    if (!value.is_string()) Fail(Key(key), "expected a string");
    return value.get<std::string>();
  }
  const Json& Array(const char* key) const {
    const Json& value = Get(key);
    if (!value.is_array()) Fail(Key(key), "expected an array");
    return value;
  }
  Eigen::Vector2d Point(const Json& value, const std::string& key) const {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
      Fail(key, "expected [u, v]");
    }
    return {value[0].get<double>(), value[1].get<double>()};
  }
  // An enumeration spelled by name; `parse` returns nullopt for an unknown name.
  template <typename Parse>
  auto Named(const char* key, Parse parse, const std::string& allowed) const {
    const std::string text = String(key);
    const auto value = parse(text);
    if (!value) Fail(Key(key), "'" + text + "' is not one of " + allowed);
    return *value;
  }

  std::string Key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    ThrowInputError(file_, 0, key + ": " + what);
  }

 private:
  const Json& object_;
  std::string path_;
  const std::string& file_;

 public:
  const std::string& file() const { return file_; }
};

Json SimulationToJson(const SimulationOptions& s) {
  return {{"phantom", PhantomName(s.phantom)},
          {"frames", s.frames},
          {"seed", s.seed},
          {"protocol", ProtocolName(s.protocol)},
          {"noise_position_mm", s.noise_position_mm},
          {"noise_rotation_deg", s.noise_rotation_deg},
          {"outlier_fraction", s.outlier_fraction},
          {"latency_s", s.latency_s},
          {"dropout_fraction", s.dropout_fraction},
          {"width", s.width},
          {"height", s.height},
          {"depth_mm", s.depth_mm},
          {"probe", ProbeGeometryName(s.probe)},
          {"moving_phantom", s.moving_phantom}};
}

SimulationOptions SimulationFromJson(const Fields& f) {
  SimulationOptions s;
  s.phantom = f.Named("phantom", ParseSimulatedPhantom, AllPhantomNames());
  s.frames = f.Integer("frames", 0, std::numeric_limits<int>::max());
  s.seed = f.Unsigned("seed");
  s.protocol = f.Named("protocol", ParseScanProtocol, AllProtocolNames());
  s.noise_position_mm = f.Number("noise_position_mm");
  s.noise_rotation_deg = f.Number("noise_rotation_deg");
  s.outlier_fraction = f.Number("outlier_fraction");
  s.latency_s = f.Number("latency_s");
  s.dropout_fraction = f.Number("dropout_fraction");
  s.width = f.Integer("width", 1, 1 << 16);
  s.height = f.Integer("height", 1, 1 << 16);
  s.depth_mm = f.Number("depth_mm");
  s.probe = f.Named("probe", ParseProbeGeometry, "linear|curvilinear");
  s.moving_phantom = f.Boolean("moving_phantom");
  std::string why;
  if (!s.IsValid(&why)) f.Fail(f.Key("simulation"), why);
  return s;
}

Json RoiToJson(const RoiShape& roi) {
  Json json = {{"kind", RoiKindName(roi.kind)}};
  switch (roi.kind) {
    case RoiKind::kRectangle:
      json["x"] = roi.rectangle.x;
      json["y"] = roi.rectangle.y;
      json["width"] = roi.rectangle.width;
      json["height"] = roi.rectangle.height;
      break;
    case RoiKind::kPolygon:
      json["vertices"] = Json::array();
      for (const Eigen::Vector2d& p : roi.polygon) json["vertices"].push_back({p.x(), p.y()});
      break;
    case RoiKind::kSector:
      json["apex"] = {roi.sector.apex.x(), roi.sector.apex.y()};
      json["inner_radius"] = roi.sector.inner_radius;
      json["outer_radius"] = roi.sector.outer_radius;
      json["from_degrees"] = roi.sector.from_degrees;
      json["to_degrees"] = roi.sector.to_degrees;
      break;
  }
  return json;
}

RoiShape RoiFromJson(const Fields& f) {
  RoiShape roi;
  if (!ParseRoiKind(f.String("kind"), &roi.kind)) {
    f.Fail(f.Key("kind"), "expected rectangle, polygon or sector");
  }
  constexpr int kMaxPixels = 1 << 16;
  switch (roi.kind) {
    case RoiKind::kRectangle:
      roi.rectangle = {f.Integer("x", -kMaxPixels, kMaxPixels), f.Integer("y", -kMaxPixels, kMaxPixels),
                       f.Integer("width", 0, kMaxPixels), f.Integer("height", 0, kMaxPixels)};
      break;
    case RoiKind::kPolygon: {
      const Json& vertices = f.Array("vertices");
      for (size_t i = 0; i < vertices.size(); ++i) {
        roi.polygon.push_back(f.Point(vertices[i], f.Key("vertices[" + std::to_string(i) + "]")));
      }
      break;
    }
    case RoiKind::kSector:
      roi.sector = {f.Point(f.Get("apex"), f.Key("apex")), f.Number("inner_radius"),
                    f.Number("outer_radius"), f.Number("from_degrees"), f.Number("to_degrees")};
      break;
  }
  std::string why;
  if (!roi.IsValid(&why)) f.Fail(f.Key("kind"), why);
  return roi;
}

Json DetectorToJson(const LineDetectorOptions& o) {
  return {{"n", o.num_scan_lines},
          {"sigma", o.sigma},
          {"threshold", o.threshold},
          {"distance", o.distance},
          {"fraction", o.fraction},
          {"max_tilt_deg", o.max_tilt_deg}};
}

LineDetectorOptions DetectorFromJson(const Fields& f) {
  LineDetectorOptions o;
  o.num_scan_lines = f.Integer("n", 2, 1 << 16);
  o.sigma = f.Number("sigma");
  o.threshold = f.Number("threshold");
  o.distance = f.Number("distance");
  o.fraction = f.Number("fraction");
  // Sessions saved before the steepness limit existed have no key: the default keeps every line.
  if (f.Has("max_tilt_deg")) o.max_tilt_deg = f.Number("max_tilt_deg");
  return o;
}

// The suggestions' detector: what the user tunes (the rest keeps its defaults).
Json PointDetectorToJson(const PointTargetDetectorOptions& o) {
  return {{"sigma", o.sigma}, {"min_score", o.min_score}, {"min_roundness", o.min_roundness}};
}

PointTargetDetectorOptions PointDetectorFromJson(const Fields& f) {
  PointTargetDetectorOptions o;
  o.sigma = f.Number("sigma");
  o.min_score = f.Number("min_score");
  o.min_roundness = f.Number("min_roundness");
  std::string why;
  if (!o.IsValid(&why)) f.Fail("point_detector", why);
  return o;
}

Json LineToJson(const LineRecord& r) {
  Json json = {{"frame", r.frame}, {"accepted", r.accepted}, {"consensus", r.consensus},
               {"m", r.m},         {"reason", r.reason}};
  if (r.has_line) json["ends"] = {r.x1, r.y1, r.x2, r.y2};
  return json;
}

LineRecord LineFromJson(const Fields& f) {
  LineRecord r;
  r.frame = f.Integer("frame", 0, std::numeric_limits<int>::max());
  r.accepted = f.Boolean("accepted");
  r.consensus = f.Integer("consensus", 0, 1 << 16);
  r.m = f.Integer("m", 0, 1 << 16);
  r.reason = f.String("reason");
  if (f.Has("ends")) {
    const Json& ends = f.Array("ends");
    if (ends.size() != 4 || !ends[0].is_number() || !ends[1].is_number() ||
        !ends[2].is_number() || !ends[3].is_number()) {
      f.Fail(f.Key("ends"), "expected [x1, y1, x2, y2]");
    }
    r.has_line = true;
    r.x1 = ends[0].get<double>();
    r.y1 = ends[1].get<double>();
    r.x2 = ends[2].get<double>();
    r.y2 = ends[3].get<double>();
  }
  return r;
}

Json CalibrationOptionsToJson(const CalibrationOptions& o) {
  return {{"solver", SolverName(o.solver)},
          {"ransac", o.use_ransac},
          {"ransac_threshold_mm", o.ransac.max_error},
          {"ransac_max_trials", o.ransac.max_trials},
          {"ransac_seed", o.ransac.seed},
          {"max_iterations", o.max_iterations}};
}

CalibrationOptions CalibrationOptionsFromJson(const Fields& f) {
  CalibrationOptions o;
  o.solver = f.Named("solver", ParseSolver, "lm|closed-form|detmer");
  o.use_ransac = f.Boolean("ransac");
  o.ransac.max_error = f.Number("ransac_threshold_mm");
  o.ransac.max_trials = f.Integer("ransac_max_trials", 1, std::numeric_limits<int>::max());
  o.ransac.seed = f.Unsigned("ransac_seed");
  o.max_iterations = f.Integer("max_iterations", 1, std::numeric_limits<int>::max());
  return o;
}

Json ResultToJson(const SessionCalibration& r) {
  Json matrix = Json::array();
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) matrix.push_back(r.probe_from_image(row, col));
  }
  return {{"probe_from_image", matrix}, {"rms_mm", r.rms_mm}, {"imported_from", r.imported_from}};
}

SessionCalibration ResultFromJson(const Fields& f) {
  SessionCalibration r;
  const Json& matrix = f.Array("probe_from_image");
  if (matrix.size() != 16) f.Fail(f.Key("probe_from_image"), "expected 16 numbers (row-major 4x4)");
  for (int i = 0; i < 16; ++i) {
    if (!matrix[i].is_number()) f.Fail(f.Key("probe_from_image"), "expected 16 numbers");
    r.probe_from_image(i / 4, i % 4) = matrix[i].get<double>();
  }
  r.rms_mm = f.Number("rms_mm");
  r.imported_from = f.String("imported_from");
  return r;
}

Json AnnotationToJson(int frame, const FrameAnnotation& annotation) {
  Json points = Json::array();
  for (const AnnotatedPoint& p : annotation.points) {
    points.push_back({{"label", p.label}, {"u", p.u}, {"v", p.v}, {"suggested", p.from_suggestion}});
  }
  return {{"frame", frame}, {"skipped", annotation.skipped}, {"points", points}};
}

// One entry of `annotations`: the frame, and its points or skipped.
std::pair<int, FrameAnnotation> AnnotationFromJson(const Fields& f) {
  const int frame = f.Integer("frame", 0, std::numeric_limits<int>::max());
  FrameAnnotation annotation;
  const Json& points = f.Array("points");
  for (size_t i = 0; i < points.size(); ++i) {
    const Fields point(points[i], f.Key("points[" + std::to_string(i) + "]"), f.file());
    const std::string label = point.String("label");
    if (annotation.Find(label) != nullptr) point.Fail(point.Key("label"), "a second point with label '" + label + "'");
    annotation.Place({label, point.Number("u"), point.Number("v"), point.Boolean("suggested")});
  }
  // Skipped last: Place() un-skips.
  annotation.skipped = f.Boolean("skipped");
  if (annotation.skipped && !annotation.points.empty()) f.Fail(f.Key("skipped"), "a skipped frame has no points");
  return {frame, annotation};
}

}  // namespace

std::string SessionToJson(const SessionDocument& d) {
  Json json;
  json["format"] = kSessionFormat;
  json["version"] = kSessionVersion;
  Json source = {{"kind", d.source.kind == DataSourceKind::kSimulated ? "simulated" : "sequence"}};
  if (d.source.kind == DataSourceKind::kSimulated) {
    source["simulation"] = SimulationToJson(d.source.simulation);
  } else {
    source["path"] = d.source.sequence_path;
  }
  json["source"] = source;
  json["phantom"] = PhantomName(d.phantom);
  if (d.roi) json["roi"] = RoiToJson(*d.roi);
  json["line_detector"] = DetectorToJson(d.line_detector);
  json["point_detector"] = PointDetectorToJson(d.point_detector);
  json["sample_frame"] = d.sample_frame;
  json["lines"] = Json::array();
  for (const LineRecord& r : d.lines) json["lines"].push_back(LineToJson(r));
  json["accepted_by_hand"] = Json::array();
  for (const auto& [frame, accepted] : d.accepted_by_hand) {
    json["accepted_by_hand"].push_back({{"frame", frame}, {"accepted", accepted}});
  }
  json["annotations"] = Json::array();
  for (const auto& [frame, annotation] : d.annotations) {
    if (!annotation.empty()) json["annotations"].push_back(AnnotationToJson(frame, annotation));
  }
  const AnnotationHistory& history = d.annotation_history;
  if (!history.commands().empty()) {
    Json commands = Json::array();
    for (const AnnotationHistory::Command& c : history.commands()) {
      commands.push_back({{"before", AnnotationToJson(c.frame, c.before)},
                          {"after", AnnotationToJson(c.frame, c.after)}});
    }
    json["annotation_history"] = {{"done", history.done()}, {"commands", commands}};
  }
  json["wire_ranges"] = Json::array();
  for (const auto& [first_frame, wire] : d.wire_ranges) {
    json["wire_ranges"].push_back({{"first_frame", first_frame}, {"wire", wire}});
  }
  if (d.tip_in_stylus) {
    json["tip_in_stylus"] = {d.tip_in_stylus->x(), d.tip_in_stylus->y(), d.tip_in_stylus->z()};
  }
  if (d.phantom_definition) {
    const std::string text = PhantomDefinitionText(*d.phantom_definition, d.phantom_definition_path);
    json["phantom_definition"] = {{"path", d.phantom_definition_path}, {"definition", Json::parse(text)}};
  }
  json["calibration"] = CalibrationOptionsToJson(d.calibration);
  if (d.result) json["result"] = ResultToJson(*d.result);
  json["exported_path"] = d.exported_path;
  json["state"] = d.state;
  return json.dump(1) + "\n";
}

SessionDocument SessionFromJson(const std::string& text, const std::string& file) {
  const Json json = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) ThrowInputError(file, 0, "not valid JSON (is it a uscal session file?)");
  const Fields root(json, "", file);
  if (!root.Has("format") || !root.Get("format").is_string() ||
      root.String("format") != kSessionFormat) {
    root.Fail("format", std::string("missing or not \"") + kSessionFormat +
                            "\": this is not a uscal session file");
  }
  const int version = root.Integer("version", 1, std::numeric_limits<int>::max());
  if (version > kSessionVersion) {
    root.Fail("version", "written by a newer uscal (version " + std::to_string(version) + ")");
  }
  SessionDocument d;
  const Fields source = root.Object("source");
  const std::string kind = source.String("kind");
  if (kind == "simulated") {
    d.source.kind = DataSourceKind::kSimulated;
    d.source.simulation = SimulationFromJson(source.Object("simulation"));
  } else if (kind == "sequence") {
    d.source.kind = DataSourceKind::kSequenceFile;
    d.source.sequence_path = source.String("path");
  } else {
    source.Fail(source.Key("kind"), "expected simulated or sequence");
  }
  d.phantom = root.Named("phantom", ParseSimulatedPhantom, AllPhantomNames());
  if (root.Has("roi")) d.roi = RoiFromJson(root.Object("roi"));
  d.line_detector = DetectorFromJson(root.Object("line_detector"));
  // Sessions saved before the suggestions could be tuned have no key: the defaults.
  if (root.Has("point_detector")) {
    d.point_detector = PointDetectorFromJson(root.Object("point_detector"));
  }
  d.sample_frame = root.Integer("sample_frame", 0, std::numeric_limits<int>::max());
  const Json& lines = root.Array("lines");
  for (size_t i = 0; i < lines.size(); ++i) {
    d.lines.push_back(LineFromJson(Fields(lines[i], "lines[" + std::to_string(i) + "]", file)));
  }
  const Json& by_hand = root.Array("accepted_by_hand");
  for (size_t i = 0; i < by_hand.size(); ++i) {
    const Fields entry(by_hand[i], "accepted_by_hand[" + std::to_string(i) + "]", file);
    d.accepted_by_hand[entry.Integer("frame", 0, std::numeric_limits<int>::max())] =
        entry.Boolean("accepted");
  }
  // Version 1 files (before annotation) have none of the next three keys.
  if (root.Has("annotations")) {
    const Json& annotations = root.Array("annotations");
    for (size_t i = 0; i < annotations.size(); ++i) {
      auto [frame, annotation] =
          AnnotationFromJson(Fields(annotations[i], "annotations[" + std::to_string(i) + "]", file));
      if (d.annotations.count(frame) == 1) {
        root.Fail("annotations[" + std::to_string(i) + "].frame", "frame " + std::to_string(frame) + " twice");
      }
      d.annotations[frame] = std::move(annotation);
    }
  }
  if (root.Has("annotation_history")) {
    const Fields history = root.Object("annotation_history");
    const Json& commands = history.Array("commands");
    std::vector<AnnotationHistory::Command> read;
    for (size_t i = 0; i < commands.size(); ++i) {
      const Fields command(commands[i], history.Key("commands[" + std::to_string(i) + "]"), file);
      auto [frame, before] = AnnotationFromJson(command.Object("before"));
      auto [after_frame, after] = AnnotationFromJson(command.Object("after"));
      if (after_frame != frame) command.Fail(command.Key("after.frame"), "not the frame of before");
      read.push_back({frame, std::move(before), std::move(after)});
    }
    const auto restored = AnnotationHistory::Restore(std::move(read), history.Unsigned("done"));
    if (!restored) history.Fail(history.Key("done"), "more than the commands");
    // Written with the annotations in one file: a history that does not end at them was
    // edited by hand.
    if (!restored->Fits(d.annotations)) {
      history.Fail(root.Key("annotation_history"),
                   "does not end at the annotations (remove it to open the session without undo)");
    }
    d.annotation_history = *restored;
  }
  if (root.Has("wire_ranges")) {
    const Json& ranges = root.Array("wire_ranges");
    for (size_t i = 0; i < ranges.size(); ++i) {
      const Fields range(ranges[i], "wire_ranges[" + std::to_string(i) + "]", file);
      d.wire_ranges[range.Integer("first_frame", 0, std::numeric_limits<int>::max())] = range.String("wire");
    }
  }
  if (root.Has("tip_in_stylus")) {
    const Json& tip = root.Array("tip_in_stylus");
    if (tip.size() != 3 || !tip[0].is_number() || !tip[1].is_number() || !tip[2].is_number()) {
      root.Fail("tip_in_stylus", "expected [x, y, z] in mm");
    }
    d.tip_in_stylus = Eigen::Vector3d(tip[0].get<double>(), tip[1].get<double>(), tip[2].get<double>());
  }
  if (root.Has("phantom_definition")) {
    const Fields definition = root.Object("phantom_definition");
    d.phantom_definition_path = definition.String("path");
    // Errors name the session file and the key; the definition's own checks apply.
    d.phantom_definition = ParsePhantomDefinition(definition.Get("definition").dump(),
                                                  file + ": phantom_definition.definition");
  }
  d.calibration = CalibrationOptionsFromJson(root.Object("calibration"));
  if (root.Has("result")) d.result = ResultFromJson(root.Object("result"));
  d.exported_path = root.String("exported_path");
  d.state = root.String("state");
  return d;
}

void WriteSessionFile(const SessionDocument& document, const std::string& path) {
  WriteFileAtomically(path, SessionToJson(document));
}

SessionDocument ReadSessionFile(const std::string& path) {
  return SessionFromJson(ReadTextFile(path, InputKind::kJson), path);
}

}  // namespace uscal
