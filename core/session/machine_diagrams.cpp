#include "core/session/machine_diagrams.h"

#include "core/session/calibration_session_component.h"
#include "core/session/live_calibration_component.h"

namespace uscal {

std::vector<MachineDiagram> SessionMachineDiagrams() {
  // Components are cheap to build and their tables are fixed at construction: the
  // diagram is the table the application runs.
  InlineJobRunner runner;
  const CalibrationSessionComponent session(&runner);
  const BatchJobComponent job("BatchJob", &runner);
  const auto& plane = session.plane().machine();
  const auto& points = session.points().machine();
  const LiveCalibrationComponent live(&runner);
  return {{"CalibrationSession", session.machine().ToDot(), session.machine().ToScxml()},
          {"PlaneWorkflow", plane.ToDot(), plane.ToScxml()},
          {"PointTargetWorkflow", points.ToDot(), points.ToScxml()},
          {"BatchJob", job.machine().ToDot(), job.machine().ToScxml()},
          {"LiveCalibration", live.machine().ToDot(), live.machine().ToScxml()}};
}

}  // namespace uscal
