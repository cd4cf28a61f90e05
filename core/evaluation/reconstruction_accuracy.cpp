#include "core/evaluation/reconstruction_accuracy.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/evaluation/reconstruct_point.h"
#include "core/util/errors.h"

namespace uscal {

ReconstructionAccuracyReport EvaluateReconstructionAccuracy(
    const TrackedPoints& views, const std::vector<KnownDistance>& distances,
    const ProbeFromImage& calibration) {
  std::map<std::string, std::vector<Eigen::Vector3d>> reconstructed;
  for (const TrackedPoint& p : views) {
    reconstructed[p.label].push_back(ReconstructInReference(p, calibration));
  }
  const auto views_of = [&reconstructed](const KnownDistance& known, const std::string& label)
      -> const std::vector<Eigen::Vector3d>& {
    const auto it = reconstructed.find(label);
    if (it == reconstructed.end()) {
      throw InputError((known.origin.empty() ? std::string("distances") : known.origin) +
                       ": label '" + label + "' has no view in the points");
    }
    return it->second;
  };
  ReconstructionAccuracyReport report;
  for (const KnownDistance& known : distances) {
    const std::vector<Eigen::Vector3d>& a = views_of(known, known.label_a);
    const std::vector<Eigen::Vector3d>& b = views_of(known, known.label_b);
    std::vector<double> errors;
    errors.reserve(a.size() * b.size());
    for (const Eigen::Vector3d& pa : a) {
      for (const Eigen::Vector3d& pb : b) errors.push_back((pa - pb).norm() - known.distance_mm);
    }
    report.errors_mm.insert(report.errors_mm.end(), errors.begin(), errors.end());
    report.pairs.push_back({known, static_cast<int>(a.size()), static_cast<int>(b.size()),
                            Summarize(errors)});
  }
  report.summary = Summarize(report.errors_mm);
  return report;
}

std::string ReconstructionAccuracyReport::BriefReport() const {
  char buffer[220];
  std::snprintf(buffer, sizeof(buffer),
                "reconstruction accuracy (distance errors): %lld estimates of %zu distances, "
                "mean %.2f mm, std %.2f mm, min %.2f mm, max %.2f mm\n",
                static_cast<long long>(summary.count), pairs.size(), summary.mean,
                summary.std_dev, summary.min, summary.max);
  return buffer;
}

std::string ReconstructionAccuracyReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[220];
  for (const PairResult& p : pairs) {
    std::snprintf(buffer, sizeof(buffer),
                  "  %s-%s (%.2f mm): %d x %d views, error mean %.2f mm, std %.2f mm, min "
                  "%.2f, max %.2f\n",
                  p.known.label_a.c_str(), p.known.label_b.c_str(), p.known.distance_mm,
                  p.views_a, p.views_b, p.errors.mean, p.errors.std_dev, p.errors.min,
                  p.errors.max);
    text += buffer;
  }
  return text;
}

nlohmann::json ReconstructionAccuracyReport::ToJson() const {
  nlohmann::json pairs_json = nlohmann::json::array();
  for (const PairResult& p : pairs) {
    pairs_json.push_back({{"label_a", p.known.label_a},
                          {"label_b", p.known.label_b},
                          {"distance_mm", p.known.distance_mm},
                          {"views_a", p.views_a},
                          {"views_b", p.views_b},
                          {"errors", p.errors.ToJson()}});
  }
  return {{"measure", "reconstruction_accuracy"},
          {"pairs", pairs_json},
          {"summary", summary.ToJson()}};
}

}  // namespace uscal
