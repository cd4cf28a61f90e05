// The session file's parts: JSON to and from each struct the document holds.
#include "core/session/session_json_parts.h"

#include "core/io/phantom_json.h"

namespace uscal::session_json {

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
  s.phantom = f.Named("phantom", ParsePhantom, AllPhantomNames());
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

}  // namespace uscal::session_json
