#include "core/session/roi_shape.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/fixed_angles.h"

namespace uscal {

namespace {

// The sector's point at `radius` and `degrees` from the down axis (towards +u).
Eigen::Vector2d SectorPoint(const SectorRoi& s, double radius, double degrees) {
  const double angle = Radians(degrees);
  return s.apex + radius * Eigen::Vector2d(std::sin(angle), std::cos(angle));
}

// Pixel borders lie half a pixel from pixel centres: the border nearest to `coordinate`,
// as the index of the pixel that starts there.
int NearestBorder(double coordinate) { return static_cast<int>(std::lround(coordinate + 0.5)); }

}  // namespace

const char* RoiKindName(RoiKind kind) {
  switch (kind) {
    case RoiKind::kRectangle: return "rectangle";
    case RoiKind::kPolygon: return "polygon";
    case RoiKind::kSector: return "sector";
  }
  return "?";
}

bool ParseRoiKind(const std::string& text, RoiKind* kind) {
  for (RoiKind k : {RoiKind::kRectangle, RoiKind::kPolygon, RoiKind::kSector}) {
    if (text == RoiKindName(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

RoiShape RoiShape::Rectangle(int x, int y, int width, int height) {
  RoiShape shape;
  shape.kind = RoiKind::kRectangle;
  shape.rectangle = {x, y, width, height};
  return shape;
}

RoiShape RoiShape::RectangleBetween(const Eigen::Vector2d& corner1,
                                    const Eigen::Vector2d& corner2) {
  const int x1 = NearestBorder(corner1.x()), x2 = NearestBorder(corner2.x());
  const int y1 = NearestBorder(corner1.y()), y2 = NearestBorder(corner2.y());
  return Rectangle(std::min(x1, x2), std::min(y1, y2), std::abs(x1 - x2), std::abs(y1 - y2));
}

RoiShape RoiShape::Polygon(std::vector<Eigen::Vector2d> vertices) {
  RoiShape shape;
  shape.kind = RoiKind::kPolygon;
  shape.polygon = std::move(vertices);
  return shape;
}

RoiShape RoiShape::Sector(const Eigen::Vector2d& apex, double inner_radius, double outer_radius,
                          double from_degrees, double to_degrees) {
  RoiShape shape;
  shape.kind = RoiKind::kSector;
  shape.sector = {apex, inner_radius, outer_radius, from_degrees, to_degrees};
  return shape;
}

RoiShape RoiShape::DefaultFor(int width, int height) {
  const int x = width / 10, y = height / 10;
  return Rectangle(x, y, width - 2 * x, height - 2 * y);
}

RegionOfInterest RoiShape::ToRegion() const {
  switch (kind) {
    case RoiKind::kRectangle:
      return RegionOfInterest::Rectangle(rectangle.x, rectangle.y, rectangle.width,
                                         rectangle.height);
    case RoiKind::kPolygon: return RegionOfInterest::Polygon(polygon);
    case RoiKind::kSector:
      return RegionOfInterest::Sector(sector.apex, sector.inner_radius, sector.outer_radius,
                                      sector.from_degrees, sector.to_degrees);
  }
  return RegionOfInterest();
}

bool RoiShape::IsValid(std::string* why) const {
  std::string reason;
  if (ToRegion().IsValid(&reason)) return true;
  if (why != nullptr) *why = "ROI: " + reason;
  return false;
}

std::vector<Eigen::Vector2d> RoiShape::Handles() const {
  switch (kind) {
    case RoiKind::kRectangle: {
      const double left = rectangle.x - 0.5, top = rectangle.y - 0.5;
      const double right = left + rectangle.width, bottom = top + rectangle.height;
      return {{left, top}, {right, top}, {right, bottom}, {left, bottom}};
    }
    case RoiKind::kPolygon: return polygon;
    case RoiKind::kSector:
      return {sector.apex, SectorPoint(sector, sector.outer_radius, sector.from_degrees),
              SectorPoint(sector, sector.outer_radius, sector.to_degrees),
              SectorPoint(sector, sector.inner_radius,
                          0.5 * (sector.from_degrees + sector.to_degrees))};
  }
  return {};
}

void RoiShape::MoveHandle(int index, const Eigen::Vector2d& to) {
  const std::vector<Eigen::Vector2d> handles = Handles();
  if (index < 0 || index >= static_cast<int>(handles.size())) return;
  switch (kind) {
    case RoiKind::kRectangle:
      // The opposite corner stays where it is.
      rectangle = RectangleBetween(handles[(index + 2) % 4], to).rectangle;
      return;
    case RoiKind::kPolygon: polygon[index] = to; return;
    case RoiKind::kSector: {
      if (index == 0) {
        sector.apex = to;
        return;
      }
      const Eigen::Vector2d offset = to - sector.apex;
      if (index == 3) {
        sector.inner_radius = std::min(offset.norm(), sector.outer_radius);
        return;
      }
      sector.outer_radius = std::max(offset.norm(), sector.inner_radius);
      // Each end keeps to its own side of the other, inside the region's (-90, 90) range.
      const double degrees = Degrees(std::atan2(offset.x(), offset.y()));
      if (index == 1) {
        sector.from_degrees = std::clamp(degrees, -89.0, sector.to_degrees - 1);
      } else {
        sector.to_degrees = std::clamp(degrees, sector.from_degrees + 1, 89.0);
      }
      return;
    }
  }
}

void RoiShape::Translate(const Eigen::Vector2d& delta) {
  rectangle.x += static_cast<int>(std::lround(delta.x()));
  rectangle.y += static_cast<int>(std::lround(delta.y()));
  for (Eigen::Vector2d& p : polygon) p += delta;
  sector.apex += delta;
}

}  // namespace uscal
