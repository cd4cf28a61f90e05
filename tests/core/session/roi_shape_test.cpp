#include "core/session/roi_shape.h"

#include <gtest/gtest.h>

#include "core/geometry/fixed_angles.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(RoiShapeTest, RectangleHandlesLieOnPixelBordersAndMatchTheRegion) {
  const RoiShape roi = RoiShape::Rectangle(10, 20, 100, 50);
  const auto handles = roi.Handles();
  ASSERT_EQ(handles.size(), 4u);
  EXPECT_MATRIX_NEAR(handles[0], Eigen::Vector2d(9.5, 19.5), 0);
  EXPECT_MATRIX_NEAR(handles[2], Eigen::Vector2d(109.5, 69.5), 0);
  const RegionOfInterest region = roi.ToRegion();
  EXPECT_EQ(region.description(), "rectangle 10,20,100,50");
  EXPECT_TRUE(region.Contains({10, 20}));
  EXPECT_FALSE(region.Contains({110, 20}));
}

TEST(RoiShapeTest, RectangleCornerDragKeepsTheOppositeCornerAndSnaps) {
  RoiShape roi = RoiShape::Rectangle(10, 20, 100, 50);
  roi.MoveHandle(0, {29.8, 4.6});  // drag the top-left corner near the border before pixel 30, 5
  EXPECT_EQ(roi.rectangle.x, 30);
  EXPECT_EQ(roi.rectangle.y, 5);
  EXPECT_EQ(roi.rectangle.width, 80);
  EXPECT_EQ(roi.rectangle.height, 65);
  // Dragging past the opposite corner flips the rectangle instead of making it negative.
  roi.MoveHandle(0, {199.5, 99.5});
  EXPECT_EQ(roi.rectangle.x, 110);
  EXPECT_EQ(roi.rectangle.width, 90);
  EXPECT_EQ(roi.rectangle.y, 70);
  EXPECT_EQ(roi.rectangle.height, 30);
  EXPECT_TRUE(roi.IsValid(nullptr));
}

TEST(RoiShapeTest, PolygonHandlesAreItsVertices) {
  RoiShape roi = RoiShape::Polygon({{0, 0}, {10, 0}, {5, 8}});
  roi.MoveHandle(2, {5, 20});
  ASSERT_EQ(roi.Handles().size(), 3u);
  EXPECT_MATRIX_NEAR(roi.Handles()[2], Eigen::Vector2d(5, 20), 0);
  roi.MoveHandle(7, {0, 0});  // not a handle: nothing happens
  EXPECT_MATRIX_NEAR(roi.Handles()[2], Eigen::Vector2d(5, 20), 0);
  EXPECT_TRUE(roi.ToRegion().Contains({5, 5}));
}

TEST(RoiShapeTest, SectorHandlesEditRadiiAndEachSidesAngle) {
  RoiShape roi = RoiShape::Sector({0, 0}, 10, 100, -30, 30);
  ASSERT_TRUE(roi.IsValid(nullptr));
  roi.MoveHandle(2, {100, 100});  // right end of the outer arc to 45 degrees
  EXPECT_NEAR(roi.sector.to_degrees, 45, 1e-9);
  EXPECT_NEAR(roi.sector.from_degrees, -30, 1e-9);
  EXPECT_NEAR(roi.sector.outer_radius, std::sqrt(2.0) * 100, 1e-9);
  const auto handles = roi.Handles();
  EXPECT_NEAR(handles[2].x(), 100, 1e-9);
  EXPECT_NEAR(handles[2].y(), 100, 1e-9);
  // The left end cannot cross over the right one.
  roi.MoveHandle(1, {200, 10});
  EXPECT_LT(roi.sector.from_degrees, roi.sector.to_degrees);
  roi.MoveHandle(3, {0, 25});
  EXPECT_NEAR(roi.sector.inner_radius, 25, 1e-9);
  roi.MoveHandle(0, {5, 5});
  EXPECT_MATRIX_NEAR(roi.sector.apex, Eigen::Vector2d(5, 5), 0);
  EXPECT_TRUE(roi.IsValid(nullptr));
  const double middle = Radians(0.5 * (roi.sector.from_degrees + roi.sector.to_degrees));
  EXPECT_TRUE(roi.ToRegion().Contains(roi.sector.apex +
                                      50 * Eigen::Vector2d(std::sin(middle), std::cos(middle))));
}

TEST(RoiShapeTest, TranslateMovesEveryKind) {
  for (RoiShape roi : {RoiShape::Rectangle(0, 0, 5, 5), RoiShape::Polygon({{0, 0}, {1, 0}, {0, 1}}),
                       RoiShape::Sector({0, 0}, 1, 5, -20, 20)}) {
    const auto before = roi.Handles();
    roi.Translate({3, -2});
    const auto after = roi.Handles();
    for (size_t i = 0; i < before.size(); ++i) {
      EXPECT_MATRIX_NEAR(after[i] - before[i], Eigen::Vector2d(3, -2), 1e-12);
    }
  }
}

TEST(RoiShapeTest, InvalidShapesSayWhy) {
  std::string why;
  EXPECT_FALSE(RoiShape::Rectangle(0, 0, 0, 5).IsValid(&why));
  EXPECT_EQ(why.rfind("ROI: ", 0), 0u) << why;
  EXPECT_FALSE(RoiShape::Polygon({{0, 0}, {1, 1}}).IsValid(&why));
  EXPECT_FALSE(RoiShape::Sector({0, 0}, 50, 40, -30, 30).IsValid(&why));
  EXPECT_FALSE(RoiShape::Sector({0, 0}, 10, 40, -95, 30).IsValid(&why));
  EXPECT_TRUE(RoiShape::DefaultFor(640, 480).IsValid(&why));
}

TEST(RoiShapeTest, KindNamesRoundTrip) {
  for (RoiKind kind : {RoiKind::kRectangle, RoiKind::kPolygon, RoiKind::kSector}) {
    RoiKind parsed = RoiKind::kRectangle;
    ASSERT_TRUE(ParseRoiKind(RoiKindName(kind), &parsed));
    EXPECT_EQ(parsed, kind);
  }
  RoiKind unused;
  EXPECT_FALSE(ParseRoiKind("circle", &unused));
}

}  // namespace
}  // namespace uscal

namespace uscal {
namespace {

TEST(RoiShapeTest, RectangleBetweenEitherCornerOrder) {
  for (const auto& [a, b] : {std::pair<Eigen::Vector2d, Eigen::Vector2d>{{9.6, 19.4}, {109.3, 69.6}},
                             {{109.3, 69.6}, {9.6, 19.4}}, {{109.3, 19.4}, {9.6, 69.6}}}) {
    const RoiShape roi = RoiShape::RectangleBetween(a, b);
    EXPECT_EQ(roi.rectangle.x, 10);
    EXPECT_EQ(roi.rectangle.y, 20);
    EXPECT_EQ(roi.rectangle.width, 100);
    EXPECT_EQ(roi.rectangle.height, 50);
  }
}

}  // namespace
}  // namespace uscal
