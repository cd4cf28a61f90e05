#include "core/session/session_file.h"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/io/phantom_json.h"
#include "core/io/plus_config.h"
#include "core/session/session_json_parts.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

using session_json::Json;
using session_json::Fields;
using session_json::SimulationToJson;
using session_json::SimulationFromJson;
using session_json::RoiToJson;
using session_json::RoiFromJson;
using session_json::DetectorToJson;
using session_json::DetectorFromJson;
using session_json::PointDetectorToJson;
using session_json::PointDetectorFromJson;
using session_json::LineToJson;
using session_json::LineFromJson;
using session_json::CalibrationOptionsToJson;
using session_json::CalibrationOptionsFromJson;
using session_json::ResultToJson;
using session_json::ResultFromJson;
using session_json::AnnotationToJson;
using session_json::AnnotationFromJson;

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
    if (!d.plus_configuration.empty()) json["phantom_definition"]["plus_configuration"] = d.plus_configuration;
  }
  if (d.wires_segmented) json["wires_segmented"] = true;
  if (!d.validation_path.empty()) json["validation_path"] = d.validation_path;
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
  d.phantom = root.Named("phantom", ParsePhantom, AllPhantomNames());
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
    if (definition.Has("plus_configuration")) {
      d.plus_configuration = definition.String("plus_configuration");
      // Its own checks, naming the session's key.
      ParsePlusConfiguration(d.plus_configuration, file + ": phantom_definition.plus_configuration");
    }
  }
  if (root.Has("wires_segmented")) d.wires_segmented = root.Boolean("wires_segmented");
  if (root.Has("validation_path")) d.validation_path = root.String("validation_path");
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
