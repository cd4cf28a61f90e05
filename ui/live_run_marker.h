#pragma once
// What a live calibration in progress leaves beside the session (SESSION.live.json), so a
// studio killed mid-scan offers, at its next start with the same session, the calibration of
// what was kept: the recording (complete after every frame, devices/acquisition_component.h)
// and its observations (the lines CSV the live calibration appends to as it segments). Written
// atomically when a run starts, removed when the run ends normally.
#include <QString>
#include <optional>

#include "core/data/phantom.h"
#include "core/session/roi_shape.h"

namespace uscal::ui {

struct LiveRunMarker {
  QString recording;     // the .igs.mha being recorded
  QString observations;  // the lines CSV appended to ("" when not kept)
  Phantom phantom = Phantom::kCambridge;
  double target_mm = 0.5;
  std::optional<RoiShape> roi;  // the detector's rectangle; none: the middle 80 %
};

// "SESSION.live.json" beside `session_path`.
QString LiveRunMarkerPath(const QString& session_path);
// False (with `error`) when it cannot be written.
bool WriteLiveRunMarker(const QString& path, const LiveRunMarker& marker, QString* error);
// The marker at `path`; none when there is none, or it does not parse (it is then left for
// the user to look at, never acted on).
std::optional<LiveRunMarker> ReadLiveRunMarker(const QString& path);
void RemoveLiveRunMarker(const QString& path);

}  // namespace uscal::ui
