#pragma once
// What to do next, in words, for the session's phantom and state (issue 18): the Results and
// Residuals tabs say it while they have nothing to show. Plane phantoms detect lines, point
// targets are annotated; the steps are those of the window (1 data, 2 lines or annotation,
// 3 calibrate, 4 export).
#include <QString>

#include "core/session/calibration_session_component.h"

namespace uscal::ui {

// `calibration_failed`: the last calibration attempt failed (its message is shown apart).
QString NextStepText(const CalibrationSessionComponent& session, bool calibration_failed);

}  // namespace uscal::ui
