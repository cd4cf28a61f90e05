#include "core/session/live_run_marker.h"

#include <filesystem>

#include "core/session/session_json_parts.h"
#include "core/util/atomic_file.h"
#include "core/util/input_file.h"

namespace uscal {

using session_json::Fields;
using session_json::Json;

std::string LiveRunMarkerPath(const std::string& session_path) {
  std::string base = session_path;
  const std::string suffix = ".json";
  if (base.size() >= suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(),
                                                   suffix) == 0) {
    base.resize(base.size() - suffix.size());
  }
  return base + ".live.json";
}

std::string LiveRunMarkerJson(const LiveRunMarker& marker) {
  Json json = {{"recording", marker.recording},
               {"observations", marker.observations},
               {"phantom", PhantomName(marker.phantom)},
               {"target_mm", marker.target_mm}};
  if (marker.roi) json["roi"] = session_json::RoiToJson(*marker.roi);
  return json.dump(2) + "\n";
}

void WriteLiveRunMarker(const std::string& path, const LiveRunMarker& marker) {
  WriteFileAtomically(path, LiveRunMarkerJson(marker));
}

std::optional<LiveRunMarker> ReadLiveRunMarker(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  const Json json = Json::parse(ReadTextFile(path, InputKind::kJson), nullptr, false);
  if (json.is_discarded()) ThrowInputError(path, 0, "not JSON");
  const Fields fields(json, "", path);
  LiveRunMarker marker;
  marker.recording = fields.String("recording");
  if (marker.recording.empty()) fields.Fail("recording", "empty");
  marker.observations = fields.String("observations");
  marker.phantom = fields.Named("phantom", ParsePhantom, AllPhantomNames());
  marker.target_mm = fields.Number("target_mm");
  if (fields.Has("roi")) marker.roi = session_json::RoiFromJson(fields.Object("roi"));
  return marker;
}

void RemoveLiveRunMarker(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace uscal
