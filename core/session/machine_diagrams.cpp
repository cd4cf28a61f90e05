#include "core/session/machine_diagrams.h"

#include "core/session/calibration_session_component.h"

namespace uscal {

std::vector<MachineDiagram> SessionMachineDiagrams() {
  // Components are cheap to build and their tables are fixed at construction: the
  // diagram is the table the application runs.
  InlineJobRunner runner;
  const CalibrationSessionComponent session(&runner);
  const BatchJobComponent job("BatchJob", &runner);
  return {{"CalibrationSession", session.machine().ToDot(), session.machine().ToScxml()},
          {"BatchJob", job.machine().ToDot(), job.machine().ToScxml()}};
}

}  // namespace uscal
