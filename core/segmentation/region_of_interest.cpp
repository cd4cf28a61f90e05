#include "core/segmentation/region_of_interest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace uscal {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Largest distance between a sector's arc and the chords that replace it, in pixels.
constexpr double kMaxChordSagitta = 0.01;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice_area = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    twice_area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return twice_area / 2;
}

// True when segments ab and cd share a point.
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) ||
         (d3 == 0 && on_segment(c, d, a)) || (d4 == 0 && on_segment(c, d, b));
}

bool SelfIntersects(const std::vector<Eigen::Vector2d>& polygon) {
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (SegmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        return true;
      }
    }
  }
  return false;
}

// Points of the arc of `radius` around `apex` from angle `from` to `to` (radians, from +v
// towards +u), enough of them that no chord strays more than kMaxChordSagitta from the arc.
void AppendArc(const Eigen::Vector2d& apex, double radius, double from, double to,
               std::vector<Eigen::Vector2d>* points) {
  if (radius <= 0) {
    points->push_back(apex);
    return;
  }
  // A chord spanning angle delta strays radius * (1 - cos(delta / 2)) from its arc.
  const double max_step = 2 * std::acos(std::max(-1.0, 1 - kMaxChordSagitta / radius));
  const int segments = std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / max_step)));
  for (int i = 0; i <= segments; ++i) {
    const double angle = from + (to - from) * i / segments;
    points->push_back(apex + radius * Eigen::Vector2d(std::sin(angle), std::cos(angle)));
  }
}

}  // namespace

RegionOfInterest::RegionOfInterest(Kind kind, std::vector<Eigen::Vector2d> boundary,
                                   std::string description)
    : kind_(kind), boundary_(std::move(boundary)), description_(std::move(description)) {}

RegionOfInterest RegionOfInterest::Rectangle(int x, int y, int width, int height) {
  // The edges run along pixel borders, half a pixel outside the outermost pixel centres.
  const double left = x - 0.5, top = y - 0.5, right = x + width - 0.5, bottom = y + height - 0.5;
  std::ostringstream description;
  description << "rectangle " << x << "," << y << "," << width << "," << height;
  RegionOfInterest roi(Kind::kRectangle,
                       {{left, top}, {right, top}, {right, bottom}, {left, bottom}},
                       description.str());
  if (width <= 0 || height <= 0) roi.invalid_reason_ = "rectangle width and height must be > 0";
  return roi;
}

RegionOfInterest RegionOfInterest::Polygon(std::vector<Eigen::Vector2d> vertices) {
  std::ostringstream description;
  description << "polygon";
  for (size_t i = 0; i < vertices.size(); ++i) {
    description << (i == 0 ? " " : ";") << vertices[i].x() << "," << vertices[i].y();
  }
  return RegionOfInterest(Kind::kPolygon, std::move(vertices), description.str());
}

RegionOfInterest RegionOfInterest::Sector(const Eigen::Vector2d& apex, double inner_radius,
                                          double outer_radius, double from_degrees,
                                          double to_degrees) {
  std::ostringstream description;
  description << "sector apex " << apex.x() << "," << apex.y() << " radii " << inner_radius
              << "," << outer_radius << " degrees " << from_degrees << "," << to_degrees;
  std::string invalid;
  if (!(inner_radius >= 0 && outer_radius > inner_radius)) {
    invalid = "sector radii must satisfy 0 <= inner < outer";
  } else if (!(from_degrees > -90 && from_degrees < to_degrees && to_degrees < 90)) {
    invalid = "sector angles must satisfy -90 < from < to < 90 degrees";
  }
  std::vector<Eigen::Vector2d> boundary;
  if (invalid.empty()) {
    const double from = from_degrees * kPi / 180, to = to_degrees * kPi / 180;
    AppendArc(apex, outer_radius, from, to, &boundary);
    AppendArc(apex, inner_radius, to, from, &boundary);
  }
  RegionOfInterest roi(Kind::kSector, std::move(boundary), description.str());
  roi.invalid_reason_ = invalid;
  return roi;
}

bool RegionOfInterest::IsValid(std::string* why) const {
  if (!invalid_reason_.empty()) return *why = invalid_reason_, false;
  if (boundary_.size() < 3) return *why = "the ROI needs at least 3 vertices", false;
  for (const Eigen::Vector2d& v : boundary_) {
    if (!v.allFinite()) return *why = "the ROI has a vertex that is not a finite number", false;
  }
  if (kind_ == Kind::kPolygon && SelfIntersects(boundary_)) {
    return *why = "the ROI polygon intersects itself", false;
  }
  if (std::abs(SignedArea(boundary_)) < 1) return *why = "the ROI has less than one pixel of area", false;
  return true;
}

Eigen::Vector2d RegionOfInterest::min_corner() const {
  Eigen::Vector2d corner = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  for (const Eigen::Vector2d& v : boundary_) corner = corner.cwiseMin(v);
  return corner;
}

Eigen::Vector2d RegionOfInterest::max_corner() const {
  Eigen::Vector2d corner = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  for (const Eigen::Vector2d& v : boundary_) corner = corner.cwiseMax(v);
  return corner;
}

bool RegionOfInterest::FitsInImage(int width, int height) const {
  // The outermost pixel centres are at 0 and width - 1; their pixels end half a pixel out.
  constexpr double kSlack = 1e-9;
  const Eigen::Vector2d lo = min_corner(), hi = max_corner();
  return lo.x() >= -0.5 - kSlack && lo.y() >= -0.5 - kSlack && hi.x() <= width - 0.5 + kSlack &&
         hi.y() <= height - 0.5 + kSlack;
}

bool RegionOfInterest::Contains(const Eigen::Vector2d& point) const {
  for (const ColumnSpan& span : ColumnSpans(point.x())) {
    if (span.Contains(point.y())) return true;
  }
  return false;
}

std::vector<ColumnSpan> RegionOfInterest::ColumnSpans(double column) const {
  // Even-odd rule: the column enters and leaves the polygon at alternate edge crossings. An
  // edge counts when the column is in [left end, right end), so a vertex is counted once.
  std::vector<double> crossings;
  const size_t n = boundary_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = boundary_[i];
    const Eigen::Vector2d& b = boundary_[(i + 1) % n];
    const bool spans = (a.x() <= column && column < b.x()) || (b.x() <= column && column < a.x());
    if (!spans) continue;
    crossings.push_back(a.y() + (column - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<ColumnSpan> spans;
  for (size_t i = 0; i + 1 < crossings.size(); i += 2) spans.push_back({crossings[i], crossings[i + 1]});
  return spans;
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> RegionOfInterest::LineEnds(
    const Eigen::Vector2d& point, const Eigen::Vector2d& direction) const {
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  const size_t n = boundary_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = boundary_[i];
    const Eigen::Vector2d edge = boundary_[(i + 1) % n] - a;
    const double denominator = Cross(direction, edge);
    if (denominator == 0) continue;  // parallel: the neighbouring edges give the crossing
    // point + t * direction = a + s * edge, solved for t and s.
    const double s = Cross(direction, point - a) / denominator;
    if (s < 0 || s > 1) continue;
    const double t = Cross(edge, point - a) / denominator;
    first = std::min(first, t);
    last = std::max(last, t);
  }
  if (!(last > first)) return std::nullopt;
  Eigen::Vector2d p1 = point + first * direction, p2 = point + last * direction;
  if (p2.x() < p1.x()) std::swap(p1, p2);
  return std::make_pair(p1, p2);
}

}  // namespace uscal
