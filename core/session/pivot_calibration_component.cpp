#include "core/session/pivot_calibration_component.h"

#include "core/io/tool_poses.h"

namespace uscal {

bool PivotCalibrationComponent::RequestCalibrateFile(const PivotInput& input,
                                                     const PivotOptions& options) {
  return job_.RequestRun([input, options](JobControl* control) {
    ReportProgress(control, "reading the poses", 0, 2);
    const std::vector<Eigen::Matrix4d> poses = ReadToolPoses(input.path, input.tool);
    ReportProgress(control, "calibrating the pivot", 1, 2);
    return CalibratePivot(poses, options, input.path);
  });
}

bool PivotCalibrationComponent::RequestCalibratePoses(
    std::vector<Eigen::Matrix4d> tracker_from_tool, const std::string& source,
    const PivotOptions& options) {
  return job_.RequestRun(
      [poses = std::move(tracker_from_tool), source, options](JobControl* control) {
        ReportProgress(control, "calibrating the pivot", 0, 1);
        return CalibratePivot(poses, options, source);
      });
}

}  // namespace uscal
