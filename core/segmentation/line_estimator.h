#pragma once
// A straight line in a B-scan and the estimator that fits it, for Ransac<LineEstimator>
// (core/robust/ransac.h) in Prager's line detector (Prager 1998, Appendix).
//
// Each edge point comes from its own vertical scan line, so its u is exact (the column that
// was sampled) and all the error is in v. Hence the residual is the vertical distance ("no
// more than a distance d above or below the line", Prager 1998 Appendix) and the least-squares
// fit regresses v on u: with errors in v only, that is the maximum-likelihood line, whereas
// an orthogonal (total least squares) fit would spread the v error into u and tilt steep
// lines. A vertical line cannot come out of this detector (one point per column), so the
// model is always a function v(u).
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace uscal {

struct ImageLine {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();        // a point on the line, pixels
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();    // unit length, direction.x() > 0

  double slope() const { return direction.y() / direction.x(); }
  double VAt(double u) const { return origin.y() + (u - origin.x()) * slope(); }
};

// The methods Ransac calls nC2 times per frame are inline (in this header), so the compiler
// can fold them into its loop.
struct LineEstimator {
  using Datum = Eigen::Vector2d;  // (u, v) of an edge point
  using Model = ImageLine;
  static constexpr int kMinNumSamples = 2;

  // Through the two points of a minimal sample; the least-squares v-on-u line through a
  // larger one. Empty when all the points share one column.
  std::vector<Model> Estimate(const std::vector<Datum>& sample) const {
    if (sample.size() != 2) return FitLeastSquares(sample);
    const Eigen::Vector2d d = sample[1] - sample[0];
    if (d.x() == 0) return {};
    ImageLine line;
    line.origin = sample[0];
    line.direction = (d.x() > 0 ? d : Eigen::Vector2d(-d)).normalized();
    return {line};
  }

  // Vertical distances |v - line(u)|, pixels.
  void Residuals(const std::vector<Datum>& data, const Model& model,
                 std::vector<double>* residuals) const {
    const size_t n = data.size();
    residuals->resize(n);
    const double slope = model.slope();
    const double u0 = model.origin.x(), v0 = model.origin.y();
    // Interleaved (u, v) pairs read through one pointer, so the loop vectorises.
    const double* uv = data.empty() ? nullptr : data[0].data();
    double* out = residuals->data();
    for (size_t i = 0; i < n; ++i) out[i] = std::abs(uv[2 * i + 1] - v0 - (uv[2 * i] - u0) * slope);
  }

  // Least squares of v on u (the refinement on a consensus set); empty for fewer than two
  // points or when all share one column.
  static std::vector<Model> FitLeastSquares(const std::vector<Datum>& points);
};

}  // namespace uscal
