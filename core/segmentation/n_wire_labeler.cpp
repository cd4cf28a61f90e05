#include "core/segmentation/n_wire_labeler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

namespace uscal {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Slack on the middle dot's ratio: the dot centres are measured to about a pixel on lines of
// a few hundred pixels.
constexpr double kRatioSlack = 0.05;
// The middle dots' distances in the image may differ from the crossing points' by this much:
// the pixel spacing is approximate (and differs along u and v), the wires are not perfect.
constexpr double kDistanceSlackFraction = 0.15;
constexpr double kDistanceSlack_mm = 1.0;
// The triplets kept for the search of K lines, brightest first (bounds its cost on noisy frames).
constexpr size_t kMaxTriplets = 60;

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Angle between two lines in the image, 0..pi/2.
double LineAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double cosine = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, cosine));
}

NWireGeometry MakeGeometry(const PhantomDefinition& phantom, const NWirePattern& pattern) {
  const Wire& first = phantom.wires[pattern.wires[0]];
  const Wire& middle = phantom.wires[pattern.wires[1]];
  const Wire& last = phantom.wires[pattern.wires[2]];
  const Eigen::Vector3d along = (first.to - first.from).normalized();
  Eigen::Vector3d across = last.from - first.from;
  across -= across.dot(along) * along;
  NWireGeometry g;
  g.outer_distance_mm = across.norm();
  across.normalize();
  g.normal = along.cross(across).normalized();
  g.origin = first.from;
  g.diagonal_from = middle.from;
  g.diagonal_to = middle.to;
  g.distance_from_mm = (middle.from - first.from).dot(across);
  g.distance_to_mm = (middle.to - first.from).dot(across);
  g.ratio_low = std::min(g.distance_from_mm, g.distance_to_mm) / g.outer_distance_mm;
  g.ratio_high = std::max(g.distance_from_mm, g.distance_to_mm) / g.outer_distance_mm;
  return g;
}

}  // namespace

Eigen::Vector3d NWireGeometry::MiddleWirePoint(double ratio) const {
  const double t =
      (ratio * outer_distance_mm - distance_from_mm) / (distance_to_mm - distance_from_mm);
  return diagonal_from + t * (diagonal_to - diagonal_from);
}

std::string WireSegmentation::BriefReport() const {
  char text[160];
  if (ok()) {
    std::snprintf(text, sizeof(text), "ok: %zu dots, %zu candidates, geometry %.2f mm", dots.size(),
                  candidates.size(), geometry_error_mm);
  } else {
    std::snprintf(text, sizeof(text), "%s: %zu candidates, %zu triplets", status.c_str(),
                  candidates.size(), triplets.size());
  }
  return text;
}

NWireLabeler::NWireLabeler(const PhantomDefinition& phantom,
                           const PlusSegmentationParameters& parameters)
    : phantom_(phantom), parameters_(parameters) {
  if (phantom.patterns.empty()) {
    throw std::invalid_argument(
        "phantom '" + phantom.name +
        "' has no N patterns: automatic wire segmentation needs N-wire patterns");
  }
  for (const NWirePattern& pattern : phantom.patterns) {
    const std::string problem = NWirePatternProblem(phantom, pattern);
    if (!problem.empty()) throw std::invalid_argument("phantom '" + phantom.name + "': " + problem);
    geometry_.push_back(MakeGeometry(phantom, pattern));
  }
  const double spacing = parameters.approximate_spacing_mm_per_pixel;
  const double error = parameters.max_line_pair_distance_error_percent / 100;
  double min_distance = std::numeric_limits<double>::max(), max_distance = 0;
  min_pair_angle_ = kPi / 2;
  max_pair_angle_ = 0;
  for (size_t i = 0; i < geometry_.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const double distance =
          std::abs(geometry_[i].normal.dot(geometry_[j].origin - geometry_[i].origin));
      min_distance = std::min(min_distance, distance);
      max_distance = std::max(max_distance, distance);
      const double angle =
          std::acos(std::min(1.0, std::abs(geometry_[i].normal.dot(geometry_[j].normal))));
      min_pair_angle_ = std::min(min_pair_angle_, angle);
      max_pair_angle_ = std::max(max_pair_angle_, angle);
    }
  }
  // As PLUS rounds them (FidLabeling::FindPattern).
  min_pair_distance_px_ = std::floor(min_distance * (1 - error) / spacing + 0.5);
  max_pair_distance_px_ = std::floor(max_distance * (1 + error) / spacing + 0.5);
  double shortest = std::numeric_limits<double>::max(), longest = 0;
  for (const NWireGeometry& g : geometry_) {
    shortest = std::min(shortest, g.outer_distance_mm);
    longest = std::max(longest, g.outer_distance_mm);
  }
  // The image crosses the outer wires at most 65 degrees from square (1 / cos 65 = 2.4).
  min_line_length_px_ = shortest * (1 - error) / spacing;
  max_line_length_px_ = longest * 2.4 * (1 + error) / spacing;
}

std::vector<DotTriplet> NWireLabeler::FindTriplets(const std::vector<DotCandidate>& c) const {
  const double collinear_px = parameters_.collinear_points_max_distance_from_line_mm /
                              parameters_.approximate_spacing_mm_per_pixel;
  const double min_theta = parameters_.min_theta_degrees * kPi / 180;
  const double max_theta = parameters_.max_theta_degrees * kPi / 180;
  const int n = static_cast<int>(c.size());
  std::vector<DotTriplet> triplets;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        // The ends are the two farthest apart.
        std::array<int, 3> t = {i, j, k};
        const double dij = (c[i].position - c[j].position).squaredNorm();
        const double dik = (c[i].position - c[k].position).squaredNorm();
        const double djk = (c[j].position - c[k].position).squaredNorm();
        if (dij >= dik && dij >= djk) t = {i, k, j};
        if (djk >= dij && djk >= dik) t = {j, i, k};
        const Eigen::Vector2d a = c[t[0]].position, m = c[t[1]].position, b = c[t[2]].position;
        const double length = (b - a).norm();
        if (length < min_line_length_px_ || length > max_line_length_px_) continue;
        const Eigen::Vector2d direction = (b - a) / length;
        if (std::abs(Cross2(direction, m - a)) > collinear_px) continue;
        const double along = (m - a).dot(direction) / length;
        // Angle from the image's horizontal, -90..90 degrees.
        double theta = std::atan2(direction.y(), direction.x());
        if (theta > kPi / 2) theta -= kPi;
        if (theta <= -kPi / 2) theta += kPi;
        if (theta < min_theta || theta > max_theta) continue;
        bool feasible = false;
        for (const NWireGeometry& g : geometry_) {
          for (const double ratio : {along, 1 - along}) {
            feasible |= ratio >= g.ratio_low - kRatioSlack && ratio <= g.ratio_high + kRatioSlack;
          }
        }
        if (!feasible) continue;
        triplets.push_back({t, c[i].intensity + c[j].intensity + c[k].intensity});
      }
    }
  }
  std::sort(triplets.begin(), triplets.end(),
            [](const DotTriplet& x, const DotTriplet& y) { return x.intensity > y.intensity; });
  if (triplets.size() > kMaxTriplets) triplets.resize(kMaxTriplets);
  return triplets;
}

bool NWireLabeler::PairFits(const std::vector<DotCandidate>& c, const DotTriplet& a,
                            const DotTriplet& b) const {
  for (int x : a.dots) {
    for (int y : b.dots) {
      if (x == y) return false;
    }
  }
  const Eigen::Vector2d a0 = c[a.dots[0]].position, a1 = c[a.dots[2]].position;
  const Eigen::Vector2d b0 = c[b.dots[0]].position, b1 = c[b.dots[2]].position;
  const double angle = LineAngle(a1 - a0, b1 - b0);
  const double tolerance = parameters_.angle_tolerance_degrees * kPi / 180;
  if (angle < tolerance) {
    // Parallel: the distance of the planes, and not shifted along the lines too far (PLUS).
    const Eigen::Vector2d direction = (a1 - a0).normalized();
    const double distance = std::abs(Cross2((b1 - b0).normalized(), a0 - b0));
    if (distance < min_pair_distance_px_ || distance > max_pair_distance_px_) return false;
    const double shift = direction.dot(0.5 * (b0 + b1) - 0.5 * (a0 + a1));
    const double max_shift_px = std::floor(
        parameters_.max_line_shift_mm / parameters_.approximate_spacing_mm_per_pixel + 0.5);
    return std::abs(shift) <= max_shift_px;
  }
  return angle >= min_pair_angle_ - tolerance && angle <= max_pair_angle_ + tolerance;
}

double NWireLabeler::GeometryError(const std::vector<DotCandidate>& c,
                                   const std::vector<const DotTriplet*>& lines,
                                   std::vector<std::array<int, 3>>* ordered) const {
  ordered->clear();
  std::vector<Eigen::Vector3d> crossings;
  std::vector<Eigen::Vector2d> middles;
  for (size_t k = 0; k < lines.size(); ++k) {
    std::array<int, 3> dots = lines[k]->dots;
    // PLUS's order within a pattern: the rightmost dot is the first wire.
    if (c[dots[2]].position.x() > c[dots[0]].position.x()) std::swap(dots[0], dots[2]);
    const Eigen::Vector2d first = c[dots[0]].position, middle = c[dots[1]].position,
                          last = c[dots[2]].position;
    const double ratio = (middle - first).norm() / (last - first).norm();
    const NWireGeometry& g = geometry_[k];
    if (ratio < g.ratio_low - kRatioSlack || ratio > g.ratio_high + kRatioSlack) return -1;
    crossings.push_back(g.MiddleWirePoint(std::clamp(ratio, g.ratio_low, g.ratio_high)));
    middles.push_back(middle);
    ordered->push_back(dots);
  }
  double sum = 0;
  int pairs = 0;
  const double spacing = parameters_.approximate_spacing_mm_per_pixel;
  for (size_t i = 0; i < lines.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const double in_phantom = (crossings[i] - crossings[j]).norm();
      const double in_image = (middles[i] - middles[j]).norm() * spacing;
      const double misfit = in_image - in_phantom;
      if (std::abs(misfit) > kDistanceSlackFraction * in_phantom + kDistanceSlack_mm) return -1;
      sum += misfit * misfit;
      ++pairs;
    }
  }
  return pairs > 0 ? std::sqrt(sum / pairs) : 0;
}

void NWireLabeler::Label(WireSegmentation* result) const {
  const std::vector<DotCandidate>& c = result->candidates;
  const size_t patterns = geometry_.size();
  result->triplets.clear();
  result->accepted_triplets.clear();
  result->dots.clear();
  if (c.size() < 3 * patterns) {
    result->status = "too_few_dots";
    return;
  }
  result->triplets = FindTriplets(c);
  const std::vector<DotTriplet>& triplets = result->triplets;
  if (triplets.size() < patterns) {
    result->status = "too_few_lines";
    return;
  }
  // Every set of K triplets whose pairs fit, depth first; the lines of a set in pattern order
  // from the top of the image down (PLUS sorts by the middle of the line's ends).
  double best_score = std::numeric_limits<double>::max();
  std::vector<int> best_set, chosen;
  std::vector<std::array<int, 3>> best_order, order;
  std::function<void(size_t)> search = [&](size_t from) {
    if (chosen.size() == patterns) {
      std::vector<int> sorted = chosen;
      auto middle_y = [&](int t) {
        return c[triplets[t].dots[0]].position.y() + c[triplets[t].dots[2]].position.y();
      };
      std::sort(sorted.begin(), sorted.end(),
                [&](int x, int y) { return middle_y(x) < middle_y(y); });
      std::vector<const DotTriplet*> lines;
      double intensity = 0;
      for (int t : sorted) {
        lines.push_back(&triplets[t]);
        intensity += triplets[t].intensity;
      }
      const double error = GeometryError(c, lines, &order);
      if (error < 0) return;
      // Several patterns: the best fit to the geometry; one: the brightest.
      const double score = patterns > 1 ? error : -intensity;
      if (score < best_score) {
        best_score = score;
        best_set = sorted;
        best_order = order;
        result->geometry_error_mm = error;
      }
      return;
    }
    for (size_t t = from; t < triplets.size(); ++t) {
      bool fits = true;
      for (int other : chosen) fits = fits && PairFits(c, triplets[other], triplets[t]);
      if (!fits) continue;
      chosen.push_back(static_cast<int>(t));
      search(t + 1);
      chosen.pop_back();
    }
  };
  search(0);
  if (best_set.empty()) {
    result->status = "no_pattern";
    return;
  }
  result->status = "ok";
  result->accepted_triplets = best_set;
  for (size_t k = 0; k < patterns; ++k) {
    for (int w = 0; w < 3; ++w) {
      LabelledWireDot dot;
      dot.candidate = best_order[k][w];
      dot.position = c[dot.candidate].position;
      dot.pattern = static_cast<int>(k);
      dot.wire = phantom_.patterns[k].wires[w];
      dot.label = phantom_.wires[dot.wire].name;
      result->dots.push_back(dot);
    }
  }
}

}  // namespace uscal
