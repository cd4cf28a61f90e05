#include "core/session/evaluation_component.h"

#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

bool EvaluationComponent::RequestEvaluate(const EvaluationOptions& options) {
  return job_.RequestRun(
      [options](JobControl* control) { return RunEvaluation(options, control); });
}

bool EvaluationComponent::RequestExportHtml(const std::string& path, const std::string& date) {
  if (!job_.report() || job_.busy()) {
    job_.ReportError("Exporting the report is not possible now: run an evaluation first.");
    return false;
  }
  try {
    WriteFileAtomically(path, job_.report()->ToHtml(date));
  } catch (const InputError& e) {
    job_.ReportError(e.what());
    return false;
  }
  exported_path_ = path;
  return true;
}

}  // namespace uscal
