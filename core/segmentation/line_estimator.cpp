#include "core/segmentation/line_estimator.h"

namespace uscal {

std::vector<ImageLine> LineEstimator::FitLeastSquares(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) return {};
  // Centred sums: slope = S_uv / S_uu, and the line passes through the centroid.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  double s_uu = 0, s_uv = 0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - centroid;
    s_uu += d.x() * d.x();
    s_uv += d.x() * d.y();
  }
  if (!(s_uu > 0)) return {};
  ImageLine line;
  line.origin = centroid;
  line.direction = Eigen::Vector2d(s_uu, s_uv).normalized();
  return {line};
}

}  // namespace uscal
