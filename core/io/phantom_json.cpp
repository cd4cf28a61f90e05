#include "core/io/phantom_json.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/io/plus_config.h"
#include "core/io/text_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

using Json = nlohmann::json;

const Json& Member(const Json& object, const std::string& key, const std::string& where,
                   const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end()) ThrowInputError(path, 0, "missing key " + where + key);
  return *it;
}

std::string Text(const Json& value, const std::string& key, const std::string& path) {
  if (!value.is_string()) ThrowInputError(path, 0, key + ": expected a string");
  return value.get<std::string>();
}

Eigen::Vector3d Point(const Json& value, const std::string& key, const std::string& path) {
  if (!value.is_array() || value.size() != 3) {
    ThrowInputError(path, 0, key + ": expected 3 numbers [x, y, z]");
  }
  Eigen::Vector3d point;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) ThrowInputError(path, 0, key + ": expected 3 numbers [x, y, z]");
    point[i] = value[i].get<double>();
    if (!std::isfinite(point[i])) ThrowInputError(path, 0, key + ": number is not finite");
  }
  return point;
}

Json PointJson(const Eigen::Vector3d& point, const std::string& key, const std::string& path) {
  if (!point.allFinite()) ThrowInputError(path, 0, key + " is not finite");
  return Json::array({point.x(), point.y(), point.z()});
}

int WireIndex(const PhantomDefinition& phantom, const Json& value, const std::string& key,
              const std::string& path) {
  const std::string name = Text(value, key, path);
  for (size_t i = 0; i < phantom.wires.size(); ++i) {
    if (phantom.wires[i].name == name) return static_cast<int>(i);
  }
  ThrowInputError(path, 0, key + ": no wire is named '" + name + "'");
}

// "patterns": [["first", "diagonal", "last"], ...], N patterns by wire name.
void ReadPatterns(const Json& json, const std::string& path, PhantomDefinition* phantom) {
  const auto patterns = json.find("patterns");
  if (patterns == json.end()) return;
  if (!patterns->is_array())
    ThrowInputError(path, 0, "patterns: expected a list of [3 wire names]");
  for (size_t i = 0; i < patterns->size(); ++i) {
    const std::string key = "patterns[" + std::to_string(i) + "]";
    const Json& names = (*patterns)[i];
    if (!names.is_array() || names.size() != 3) {
      ThrowInputError(path, 0, key + ": expected 3 wire names (an N has 3 wires)");
    }
    NWirePattern pattern;
    for (int k = 0; k < 3; ++k) {
      pattern.wires[k] = WireIndex(*phantom, names[k], key + "[" + std::to_string(k) + "]", path);
    }
    const std::string problem = NWirePatternProblem(*phantom, pattern);
    if (!problem.empty()) ThrowInputError(path, 0, key + ": not an N pattern: " + problem);
    phantom->patterns.push_back(pattern);
  }
}

// "landmarks": [{"name": "#1", "position": [x, y, z]}, ...].
void ReadLandmarks(const Json& json, const std::string& path, PhantomDefinition* phantom) {
  const auto landmarks = json.find("landmarks");
  if (landmarks == json.end()) return;
  if (!landmarks->is_array()) ThrowInputError(path, 0, "landmarks: expected a list");
  std::set<std::string> names;
  for (size_t i = 0; i < landmarks->size(); ++i) {
    const std::string where = "landmarks[" + std::to_string(i) + "].";
    const Json& entry = (*landmarks)[i];
    if (!entry.is_object()) ThrowInputError(path, 0, where + ": expected an object");
    PhantomLandmark landmark;
    landmark.name = Text(Member(entry, "name", where, path), where + "name", path);
    landmark.position = Point(Member(entry, "position", where, path), where + "position", path);
    if (!names.insert(landmark.name).second) {
      ThrowInputError(path, 0, where + "name: landmark '" + landmark.name + "' given twice");
    }
    phantom->landmarks.push_back(std::move(landmark));
  }
}

}  // namespace

PhantomDefinition ParsePhantomDefinition(std::string_view text, const std::string& path) {
  // --phantom-def takes a PLUS device-set configuration as well (its <PhantomDefinition>).
  if (LooksLikePlusConfiguration(text)) return ReadPlusPhantomDefinition(text, path);
  Json json;
  try {
    json = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 2: ...":
    // keep the part after the prefix, which says what and where.
    std::string what = e.what();
    const size_t colon = what.find("parse error");
    ThrowInputError(path, LineOfOffset(text, static_cast<std::ptrdiff_t>(e.byte)), "not valid JSON: " + (colon == std::string::npos ? what : what.substr(colon)));
  } catch (const Json::exception& e) {
    // Valid syntax the parser still refuses: a number beyond a double ("1e999999",
    // out_of_range.406; found by fuzzing). Its message has no position.
    const std::string what = e.what();
    const size_t bracket = what.find("] ");
    ThrowInputError(path, 0, "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
  if (!json.is_object()) ThrowInputError(path, 0, "expected a JSON object { \"name\": ..., \"wires\": [...] }");
  PhantomDefinition phantom;
  phantom.name = Text(Member(json, "name", "", path), "name", path);
  if (json.contains("units")) {
    phantom.units = Text(json["units"], "units", path);
    if (phantom.units != "mm") ThrowInputError(path, 0, "units: '" + phantom.units + "' is not supported (mm)");
  }
  const Json& wires = Member(json, "wires", "", path);
  if (!wires.is_array() || wires.empty()) ThrowInputError(path, 0, "wires: expected a non-empty list");
  std::set<std::string> names;
  for (size_t i = 0; i < wires.size(); ++i) {
    const std::string where = "wires[" + std::to_string(i) + "].";
    if (!wires[i].is_object()) ThrowInputError(path, 0, "wires[" + std::to_string(i) + "]: expected an object");
    Wire wire;
    wire.name = Text(Member(wires[i], "name", where, path), where + "name", path);
    wire.from = Point(Member(wires[i], "from", where, path), where + "from", path);
    wire.to = Point(Member(wires[i], "to", where, path), where + "to", path);
    if (!names.insert(wire.name).second) ThrowInputError(path, 0, where + "name: wire '" + wire.name + "' given twice");
    if ((wire.to - wire.from).norm() == 0) ThrowInputError(path, 0, where + "to: equals from (a wire needs two points)");
    phantom.wires.push_back(std::move(wire));
  }
  ReadPatterns(json, path, &phantom);
  ReadLandmarks(json, path, &phantom);
  return phantom;
}

PhantomDefinition ReadPhantomDefinition(const std::string& path) {
  return ParsePhantomDefinition(ReadWholeFile(path), path);
}

std::string PhantomDefinitionText(const PhantomDefinition& phantom, const std::string& path) {
  if (phantom.units != "mm") ThrowInputError(path, 0, "units '" + phantom.units + "' cannot be written (mm)");
  Json wires = Json::array();
  for (const Wire& wire : phantom.wires) {
    wires.push_back({{"name", wire.name},
                     {"from", PointJson(wire.from, "wire " + wire.name + " from", path)},
                     {"to", PointJson(wire.to, "wire " + wire.name + " to", path)}});
  }
  Json json = {{"name", phantom.name}, {"units", phantom.units}, {"wires", wires}};
  if (!phantom.patterns.empty()) {
    Json patterns = Json::array();
    for (const NWirePattern& pattern : phantom.patterns) {
      Json names = Json::array();
      for (const int index : pattern.wires) names.push_back(phantom.wires.at(index).name);
      patterns.push_back(names);
    }
    json["patterns"] = patterns;
  }
  if (!phantom.landmarks.empty()) {
    Json landmarks = Json::array();
    for (const PhantomLandmark& landmark : phantom.landmarks) {
      landmarks.push_back(
          {{"name", landmark.name},
           {"position", PointJson(landmark.position, "landmark " + landmark.name, path)}});
    }
    json["landmarks"] = landmarks;
  }
  try {
    return json.dump(2) + "\n";
  } catch (const Json::type_error& e) {  // text that is not UTF-8
    ThrowInputError(path, 0, std::string("cannot write: ") + e.what());
  }
}

void WritePhantomDefinition(const PhantomDefinition& phantom, const std::string& path) {
  WriteFileAtomically(path, PhantomDefinitionText(phantom, path));
}

}  // namespace uscal
