#pragma once
// Evaluation in the studio (issue 8, "Evaluation in the GUI"): the measures of
// `uscal evaluate` on inputs the user chose (saved calibration files, the session's own
// calibration, points and distances CSVs), run off the owner's thread by RunEvaluation
// (core/evaluation/evaluation_run.h): the same function as the CLI, so the same tables and
// numbers. The report's histograms come from EvaluationHistograms, its HTML is exported
// atomically.
#include <string>

#include "core/evaluation/evaluation_run.h"
#include "core/session/report_job.h"

namespace uscal {

class EvaluationComponent {
 public:
  explicit EvaluationComponent(JobRunner* runner) : job_("EvaluationJob", runner) {}

  // Reads the files and evaluates in the background. False (rejected) while one runs; bad
  // options or files fail the job with one line naming the file.
  bool RequestEvaluate(const EvaluationOptions& options);
  bool RequestCancel() { return job_.RequestCancel(); }
  // Writes the last report's HTML (and nothing else: never a partial file). False with an
  // error when there is no report or the file cannot be written; `date` empty: now.
  bool RequestExportHtml(const std::string& path, const std::string& date = "");

  ReportJob<EvaluationReport>& job() { return job_; }
  const ReportJob<EvaluationReport>& job() const { return job_; }
  const std::optional<EvaluationReport>& report() const { return job_.report(); }
  const std::string& exported_path() const { return exported_path_; }

 private:
  ReportJob<EvaluationReport> job_;
  std::string exported_path_;
};

}  // namespace uscal
