#pragma once
// The ROI as the user edits it: the parameters of a rectangle, polygon or sector (the three
// kinds of core/segmentation/region_of_interest.h) and the handles that change them. The
// detector works on the RegionOfInterest made from it (ToRegion); the session file stores
// these parameters, so reopening a session gives back the same editable shape.
// Pixel coordinates: u right, v down, origin at the centre of the top-left pixel.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/segmentation/region_of_interest.h"

namespace uscal {

enum class RoiKind { kRectangle, kPolygon, kSector };

// "rectangle", "polygon", "sector" (the session file's spelling).
const char* RoiKindName(RoiKind kind);
bool ParseRoiKind(const std::string& text, RoiKind* kind);

struct RectangleRoi {
  int x = 0, y = 0;           // pixels x..x+width-1, y..y+height-1 (cli.md --roi X,Y,W,H)
  int width = 0, height = 0;
};

struct SectorRoi {
  Eigen::Vector2d apex = Eigen::Vector2d::Zero();
  double inner_radius = 0;    // pixels
  double outer_radius = 0;
  double from_degrees = -30;  // from the image's down axis, positive towards +u
  double to_degrees = 30;
};

struct RoiShape {
  RoiKind kind = RoiKind::kRectangle;
  RectangleRoi rectangle;
  std::vector<Eigen::Vector2d> polygon;  // vertices in order
  SectorRoi sector;

  static RoiShape Rectangle(int x, int y, int width, int height);
  // The rectangle of whole pixels between the pixel borders nearest to two opposite corners.
  static RoiShape RectangleBetween(const Eigen::Vector2d& corner1, const Eigen::Vector2d& corner2);
  static RoiShape Polygon(std::vector<Eigen::Vector2d> vertices);
  static RoiShape Sector(const Eigen::Vector2d& apex, double inner_radius, double outer_radius,
                         double from_degrees, double to_degrees);
  // A starting point the user then adjusts: the middle 80% of a width x height image.
  static RoiShape DefaultFor(int width, int height);

  RegionOfInterest ToRegion() const;
  // The region's own check (degenerate shapes, self-intersecting polygons).
  bool IsValid(std::string* why) const;

  // Editing handles. Rectangle: its 4 corners on the pixel borders (top-left, top-right,
  // bottom-right, bottom-left). Polygon: its vertices. Sector: the apex, the outer arc's
  // left end, its right end, and the middle of the inner arc.
  std::vector<Eigen::Vector2d> Handles() const;
  // Moves one handle to `to` within the shape's kind: a rectangle's opposite corner stays
  // put (corners snap to pixel borders); the apex moves the whole sector; an outer arc end
  // sets the outer radius and that side's angle; the inner handle sets the inner radius.
  // An index that is not a handle changes nothing.
  void MoveHandle(int index, const Eigen::Vector2d& to);
  // Moves the whole shape (a rectangle by whole pixels).
  void Translate(const Eigen::Vector2d& delta);
};

}  // namespace uscal
