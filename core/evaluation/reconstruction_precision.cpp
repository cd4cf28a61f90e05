#include "core/evaluation/reconstruction_precision.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/evaluation/reconstruct_point.h"
#include "core/evaluation/streaming_summary.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

// The largest distance between two points of a cloud is at most its bounding box's diagonal.
double BoundingDiagonal(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0;
  Eigen::Vector3d low = points.front(), high = points.front();
  for (const Eigen::Vector3d& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return (high - low).norm();
}

int64_t PairCount(size_t views) {
  const auto n = static_cast<int64_t>(views);
  return n * (n - 1) / 2;
}

template <typename Visit>
void ForEachPair(const std::vector<Eigen::Vector3d>& points, Visit visit) {
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = i + 1; j < points.size(); ++j) visit((points[i] - points[j]).norm());
  }
}

}  // namespace

std::vector<double> PairDistances(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> distances;
  distances.reserve(static_cast<size_t>(PairCount(points.size())));
  ForEachPair(points, [&](double d) { distances.push_back(d); });
  return distances;
}

ReconstructionPrecisionReport EvaluateReconstructionPrecision(const TrackedPoints& views,
                                                              const ProbeFromImage& calibration) {
  return EvaluateReconstructionPrecision(
      [&views](const std::function<void(const TrackedPoint&)>& visit) {
        for (const TrackedPoint& p : views) visit(p);
      },
      calibration);
}

ReconstructionPrecisionReport EvaluateReconstructionPrecision(const ViewStream& for_each_view,
                                                              const ProbeFromImage& calibration) {
  ReconstructionPrecisionReport report;
  int64_t rows = 0;
  for_each_view([&](const TrackedPoint& p) {
    ++rows;
    auto it = std::find_if(report.targets.begin(), report.targets.end(),
                           [&p](const auto& target) { return target.label == p.label; });
    if (it == report.targets.end()) {
      report.targets.emplace_back();
      it = report.targets.end() - 1;
      it->label = p.label;
    }
    it->reconstructed.push_back(ReconstructInReference(p, calibration));
  });
  double max_distance = 0;
  int64_t pairs = 0;
  for (const auto& target : report.targets) {
    max_distance = std::max(max_distance, BoundingDiagonal(target.reconstructed));
    pairs += PairCount(target.reconstructed.size());
  }
  if (pairs == 0) {
    throw InputError(
        "reconstruction precision needs at least two views of one target (rows with the same "
        "label); got " +
        std::to_string(rows) + " rows");
  }
  StreamingSummary pooled(max_distance, pairs);
  for (auto& target : report.targets) {
    StreamingSummary own(BoundingDiagonal(target.reconstructed),
                         PairCount(target.reconstructed.size()));
    ForEachPair(target.reconstructed, [&](double d) {
      own.Add(d);
      pooled.Add(d);
    });
    target.summary = own.Summary();
    target.cloud = AnalysePointCloud(target.reconstructed);
  }
  report.summary = pooled.Summary();
  report.histogram = pooled.Rebinned(24);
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
