#pragma once
// What a live calibration in progress leaves beside the session (SESSION.live.json), so a
// studio killed mid-scan offers, at its next start with the same session, the calibration of
// what was kept: the recording (complete after every frame, devices/acquisition_component.h)
// and its observations (the lines CSV the live calibration appends to as it segments).
// Written atomically when a run starts, removed when the run ends normally. A JSON object:
//   {"recording": PATH, "observations": PATH or "", "phantom": NAME, "target_mm": MM,
//    "roi": the session file's ROI object (formats.md) or absent for the default}
#include <optional>
#include <string>

#include "core/data/phantom.h"
#include "core/session/roi_shape.h"

namespace uscal {

struct LiveRunMarker {
  std::string recording;     // the .igs.mha being recorded
  std::string observations;  // the lines CSV appended to ("" when not kept)
  Phantom phantom = Phantom::kCambridge;
  double target_mm = 0.5;
  std::optional<RoiShape> roi;  // the detector's; none: the middle 80 % of the image
};

// "SESSION.live.json" beside `session_path` (".json" replaced).
std::string LiveRunMarkerPath(const std::string& session_path);
std::string LiveRunMarkerJson(const LiveRunMarker& marker);
// Atomically; InputError naming the path when it cannot be written.
void WriteLiveRunMarker(const std::string& path, const LiveRunMarker& marker);
// The marker at `path`; none when there is none. InputError (file, key, what is wrong) when
// it does not parse: it is then left for the user to look at, never acted on.
std::optional<LiveRunMarker> ReadLiveRunMarker(const std::string& path);
void RemoveLiveRunMarker(const std::string& path);

}  // namespace uscal
