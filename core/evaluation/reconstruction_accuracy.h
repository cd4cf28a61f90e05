#pragma once
// Reconstruction accuracy, Prager 1998 Table 6 (Fig. 10-11): points whose separations are known
// (pins measured with metrology equipment), each seen from several views. Every known
// distance is estimated with all combinations of the views of its two points (8 views each
// give 64 estimates), and the error is the estimate minus the true distance (signed: a
// calibration that stretches lengths shows a positive mean).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/data/tracked_point.h"
#include "core/evaluation/sample_statistics.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

// A row of the distances CSV (docs/evaluation.md): two point labels and their true
// separation in mm.
struct KnownDistance {
  std::string label_a;
  std::string label_b;
  double distance_mm = 0;
  std::string origin;  // "file:line" when read from a file, for error messages
};

struct ReconstructionAccuracyReport {
  struct PairResult {
    KnownDistance known;
    int views_a = 0;
    int views_b = 0;
    SampleSummary errors;  // of the views_a * views_b estimates
  };
  std::vector<PairResult> pairs;
  std::vector<double> errors_mm;  // signed, all pairs and view combinations
  SampleSummary summary;          // Table 6: count, mean, std (n-1), min, max

  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json ToJson() const;
};

// Throws InputError (naming the distance's origin) when a label has no view in the points.
ReconstructionAccuracyReport EvaluateReconstructionAccuracy(
    const TrackedPoints& views, const std::vector<KnownDistance>& distances,
    const ProbeFromImage& calibration);

}  // namespace uscal
