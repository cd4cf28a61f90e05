#pragma once
// The parts of the session file (session_file.h), one converter pair per struct, and the
// typed access to a JSON object they read with. Used by session_file*.cpp and by the live
// calibration's run marker (live_run_marker.h), which stores its ROI as the session does.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "core/session/session_document.h"
#include "core/util/errors.h"

namespace uscal::session_json {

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

Json SimulationToJson(const SimulationOptions& s);
SimulationOptions SimulationFromJson(const Fields& f);
Json RoiToJson(const RoiShape& roi);
RoiShape RoiFromJson(const Fields& f);
Json DetectorToJson(const LineDetectorOptions& o);
LineDetectorOptions DetectorFromJson(const Fields& f);
Json PointDetectorToJson(const PointTargetDetectorOptions& o);
PointTargetDetectorOptions PointDetectorFromJson(const Fields& f);
Json LineToJson(const LineRecord& r);
LineRecord LineFromJson(const Fields& f);
Json CalibrationOptionsToJson(const CalibrationOptions& o);
CalibrationOptions CalibrationOptionsFromJson(const Fields& f);
Json ResultToJson(const SessionCalibration& r);
SessionCalibration ResultFromJson(const Fields& f);
Json AnnotationToJson(int frame, const FrameAnnotation& annotation);
std::pair<int, FrameAnnotation> AnnotationFromJson(const Fields& f);

}  // namespace uscal::session_json
