#pragma once
// Pivot calibration of a stylus in the studio (issue 8, "Pointer and pivot"): the poses of a
// tool turned about a fixed point, from a recorded sequence (its <Tool>ToTracker transforms),
// a poses CSV, or poses already in memory (live acquisition), calibrated off the owner's
// thread by CalibratePivot (core/calibration/pivot_calibration.h, Detmer 1994 App. eq. 1-6):
// the tip in the tool frame, the pivot in the tracker frame, the RMS and Detmer 1994's per-axis
// statistics. The tip feeds the pointer method (CalibrationSessionComponent).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/pivot_calibration.h"
#include "core/session/report_job.h"

namespace uscal {

struct PivotInput {
  std::string path;             // a poses CSV (*.csv) or a tracked sequence (.igs.mha/.mhd)
  std::string tool = "Stylus";  // a sequence's <tool>ToTracker transform
};

class PivotCalibrationComponent {
 public:
  explicit PivotCalibrationComponent(JobRunner* runner) : job_("PivotJob", runner) {}

  // Reads and calibrates in the background. False (rejected) while a calibration runs.
  bool RequestCalibrateFile(const PivotInput& input, const PivotOptions& options);
  bool RequestCalibratePoses(std::vector<Eigen::Matrix4d> tracker_from_tool,
                             const std::string& source, const PivotOptions& options);
  bool RequestCancel() { return job_.RequestCancel(); }

  ReportJob<PivotReport>& job() { return job_; }
  const ReportJob<PivotReport>& job() const { return job_; }
  const std::optional<PivotReport>& report() const { return job_.report(); }

 private:
  ReportJob<PivotReport> job_;
};

}  // namespace uscal
