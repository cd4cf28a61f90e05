#include "core/evaluation/reconstruction_precision.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/evaluation/calibration_precision.h"
#include "core/evaluation/reconstruct_point.h"
#include "core/util/errors.h"

namespace uscal {

std::vector<std::pair<std::string, TrackedPoints>> GroupByLabel(const TrackedPoints& points) {
  std::vector<std::pair<std::string, TrackedPoints>> groups;
  for (const TrackedPoint& p : points) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&p](const auto& group) { return group.first == p.label; });
    if (it == groups.end()) {
      groups.emplace_back(p.label, TrackedPoints{});
      it = groups.end() - 1;
    }
    it->second.push_back(p);
  }
  return groups;
}

ReconstructionPrecisionReport EvaluateReconstructionPrecision(const TrackedPoints& views,
                                                              const ProbeFromImage& calibration) {
  ReconstructionPrecisionReport report;
  for (const auto& [label, group] : GroupByLabel(views)) {
    ReconstructionPrecisionReport::Target target;
    target.label = label;
    for (const TrackedPoint& p : group) {
      target.reconstructed.push_back(ReconstructInReference(p, calibration));
    }
    target.distances_mm = AllPairDistances(
        target.reconstructed,
        [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); });
    target.summary = Summarize(target.distances_mm);
    target.cloud = AnalysePointCloud(target.reconstructed);
    report.distances_mm.insert(report.distances_mm.end(), target.distances_mm.begin(),
                               target.distances_mm.end());
    report.targets.push_back(std::move(target));
  }
  if (report.distances_mm.empty()) {
    throw InputError(
        "reconstruction precision needs at least two views of one target (rows with the same "
        "label); got " +
        std::to_string(views.size()) + " rows");
  }
  report.summary = Summarize(report.distances_mm);
  return report;
}

std::string ReconstructionPrecisionReport::BriefReport() const {
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer),
                "reconstruction precision |Delta T x|: %lld pairs of views, mean %.2f mm, "
                "max %.2f mm\n",
                static_cast<long long>(summary.count), summary.mean, summary.max);
  return buffer;
}

std::string ReconstructionPrecisionReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[200];
  for (const Target& t : targets) {
    std::snprintf(buffer, sizeof(buffer),
                  "target '%s': %zu views, %lld pairs, mean %.2f mm, max %.2f mm\n",
                  t.label.c_str(), t.reconstructed.size(),
                  static_cast<long long>(t.summary.count), t.summary.mean, t.summary.max);
    text += buffer;
    text += t.cloud.FullReport();
  }
  return text;
}

nlohmann::json ReconstructionPrecisionReport::ToJson() const {
  nlohmann::json targets_json = nlohmann::json::array();
  for (const Target& t : targets) {
    nlohmann::json points = nlohmann::json::array();
    for (const Eigen::Vector3d& p : t.reconstructed) points.push_back({p.x(), p.y(), p.z()});
    targets_json.push_back({{"label", t.label},
                            {"reconstructed_mm", points},
                            {"summary", t.summary.ToJson()},
                            {"cloud", t.cloud.ToJson()}});
  }
  return {{"measure", "reconstruction_precision"},
          {"targets", targets_json},
          {"summary", summary.ToJson()}};
}

}  // namespace uscal
