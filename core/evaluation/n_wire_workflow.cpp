#include "core/evaluation/n_wire_workflow.h"

#include "core/util/errors.h"

namespace uscal {

bool NWireWorkflowOptions::IsValid(std::string* why) const {
  if (method && !method->IsValid(why)) return false;
  return base.IsValid(why) && selection.IsValid(why);
}

NWireWorkflowReport RunNWireWorkflow(const TrackedPoints& calibration_dots,
                                     const TrackedPoints* validation_dots,
                                     const PhantomDefinition& phantom,
                                     const NWireWorkflowOptions& options,
                                     const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("N-wire calibration options: " + why);
  NWireWorkflowReport report;
  if (options.method) {
    report.method = *options.method;
  } else {
    report.selection =
        SelectNWireCalibration(calibration_dots, phantom, DefaultNWireCandidates(options.base),
                               options.selection, control);
    if (Cancelled(control)) return report;
    report.method = report.selection->candidates[report.selection->chosen].options;
  }
  ReportProgress(control, "calibrating", 0, 0);
  report.calibration = CalibrateNWirePhantom(calibration_dots, phantom, report.method, control);
  const Eigen::Matrix4d calibration = report.calibration.report.probe_from_image.Matrix4();
  report.on_calibration = ValidateNWire(calibration_dots, phantom, calibration);
  if (validation_dots != nullptr)
    report.validation = ValidateNWire(*validation_dots, phantom, calibration);
  return report;
}

std::string NWireWorkflowReport::FullReport() const {
  std::string text;
  if (selection) text += selection->FullReport() + "\n";
  text += "method: " + method.Name() + "\n";
  text += calibration.report.FullReport();
  if (!calibration.rejected_frames.empty()) {
    text += "frames rejected (a dot beyond " +
            std::to_string(static_cast<int>(method.frame_rejection_sigmas)) + " x RMS):";
    for (int frame : calibration.rejected_frames) text += " " + std::to_string(frame);
    text += "\n";
  }
  text += "\non the calibration recording: " + on_calibration.BriefReport();
  if (validation) text += "on the validation recording:\n  " + validation->FullReport();
  return text;
}

}  // namespace uscal
