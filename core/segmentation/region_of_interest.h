#pragma once
// The region of a B-scan that holds ultrasound data (Prager 1998, Appendix: "the graphical
// interface also allows the user to draw the ROI over that portion of the image that
// contains ultrasound data"). A rectangle for linear probes, a sector (annulus segment) for
// curvilinear probes (Fig. 14), or any simple polygon.
//
// Coordinates are continuous pixels with the origin at the centre of the top-left pixel
// (u right, v down), so pixel (i, j) covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5]. A pixel
// belongs to the ROI when its centre does. Every kind is held as one closed polygon (a
// sector's arcs become chords within a hundredth of a pixel of the arc), so the line
// detector has one code path for all of them.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace uscal {

// A stretch of one pixel column inside the ROI: rows y with top <= y <= bottom (continuous).
struct ColumnSpan {
  double top = 0;
  double bottom = 0;
  bool Contains(double y) const { return y >= top && y <= bottom; }
};

class RegionOfInterest {
 public:
  enum class Kind { kRectangle, kPolygon, kSector };

  RegionOfInterest() = default;

  // Pixels x..x+width-1, y..y+height-1 (the `--roi X,Y,W,H` of cli.md).
  static RegionOfInterest Rectangle(int x, int y, int width, int height);
  // Vertices in pixel coordinates, in either winding order; closed implicitly.
  static RegionOfInterest Polygon(std::vector<Eigen::Vector2d> vertices);
  // Points whose distance from `apex` is in [inner_radius, outer_radius] and whose angle,
  // measured from the image's downward direction (+v) towards +u, is in
  // [from_degrees, to_degrees]; -90 < from < to < 90 (the beam fans downwards).
  static RegionOfInterest Sector(const Eigen::Vector2d& apex, double inner_radius,
                                 double outer_radius, double from_degrees, double to_degrees);

  Kind kind() const { return kind_; }
  const std::vector<Eigen::Vector2d>& boundary() const { return boundary_; }
  // The parameters the ROI was made from, for display: "rectangle 225,40,350,510", ...
  const std::string& description() const { return description_; }

  // False (and why) for a degenerate shape: under three vertices, zero area, a sector with
  // bad radii or angles, a self-intersecting polygon.
  bool IsValid(std::string* why) const;

  // Smallest and largest u and v of the boundary.
  Eigen::Vector2d min_corner() const;
  Eigen::Vector2d max_corner() const;
  // True when every pixel of the ROI lies in a width x height image.
  bool FitsInImage(int width, int height) const;

  bool Contains(const Eigen::Vector2d& point) const;
  // Where the vertical line u = column crosses the ROI, top first (even-odd rule); one span
  // for a rectangle, a sector or a convex polygon.
  std::vector<ColumnSpan> ColumnSpans(double column) const;
  // The two points where the line through `point` with direction `direction` leaves the
  // ROI (the outermost crossings of the boundary, first in the direction of smaller u);
  // nullopt when the line misses the ROI.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> LineEnds(
      const Eigen::Vector2d& point, const Eigen::Vector2d& direction) const;

 private:
  RegionOfInterest(Kind kind, std::vector<Eigen::Vector2d> boundary, std::string description);

  Kind kind_ = Kind::kRectangle;
  std::vector<Eigen::Vector2d> boundary_;
  std::string description_;
  std::string invalid_reason_;  // set by a factory given bad parameters
};

}  // namespace uscal
