#include "core/segmentation/region_of_interest.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uscal {
namespace {

TEST(RegionOfInterestTest, RectangleCoversItsPixelsExactly) {
  const RegionOfInterest roi = RegionOfInterest::Rectangle(225, 40, 350, 510);
  std::string why;
  ASSERT_TRUE(roi.IsValid(&why)) << why;
  EXPECT_EQ(roi.kind(), RegionOfInterest::Kind::kRectangle);
  EXPECT_EQ(roi.description(), "rectangle 225,40,350,510");
  EXPECT_TRUE(roi.Contains({225, 40}));
  EXPECT_TRUE(roi.Contains({574, 549}));
  EXPECT_FALSE(roi.Contains({224, 40}));
  EXPECT_FALSE(roi.Contains({575, 300}));
  EXPECT_FALSE(roi.Contains({300, 550}));
  const auto spans = roi.ColumnSpans(300);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].top, 39.5);
  EXPECT_DOUBLE_EQ(spans[0].bottom, 549.5);
  EXPECT_TRUE(roi.ColumnSpans(224).empty());
  EXPECT_TRUE(roi.FitsInImage(820, 616));
  EXPECT_FALSE(roi.FitsInImage(574, 616));
  EXPECT_TRUE(RegionOfInterest::Rectangle(0, 0, 820, 616).FitsInImage(820, 616));
}

TEST(RegionOfInterestTest, LineEndsAreWhereTheLineLeavesTheRectangle) {
  const RegionOfInterest roi = RegionOfInterest::Rectangle(10, 20, 100, 50);  // [9.5, 109.5] x [19.5, 69.5]
  // A gentle line crosses the left and right edges.
  auto ends = roi.LineEnds({50, 40}, Eigen::Vector2d(1, 0.1).normalized());
  ASSERT_TRUE(ends.has_value());
  EXPECT_NEAR(ends->first.x(), 9.5, 1e-12);
  EXPECT_NEAR(ends->first.y(), 40 - 0.1 * 40.5, 1e-12);
  EXPECT_NEAR(ends->second.x(), 109.5, 1e-12);
  EXPECT_NEAR(ends->second.y(), 40 + 0.1 * 59.5, 1e-12);
  // Given in the other direction, the ends still come smaller u first.
  ends = roi.LineEnds({50, 40}, Eigen::Vector2d(-1, -0.1).normalized());
  ASSERT_TRUE(ends.has_value());
  EXPECT_NEAR(ends->first.x(), 9.5, 1e-12);
  // A steep line leaves through the top and the bottom.
  ends = roi.LineEnds({50, 40}, Eigen::Vector2d(1, 5).normalized());
  ASSERT_TRUE(ends.has_value());
  EXPECT_NEAR(ends->first.y(), 19.5, 1e-12);
  EXPECT_NEAR(ends->second.y(), 69.5, 1e-12);
  EXPECT_NEAR(ends->first.x(), 50 - 20.5 / 5, 1e-12);
  // A line that misses the ROI has no ends.
  EXPECT_FALSE(roi.LineEnds({50, 100}, Eigen::Vector2d(1, 0)).has_value());
}

TEST(RegionOfInterestTest, SectorSpansFollowTheArcsAndTheSides) {
  // A curvilinear probe: apex above the image, radii 100..400, -30..+30 degrees.
  const Eigen::Vector2d apex(400, -50);
  const RegionOfInterest roi = RegionOfInterest::Sector(apex, 100, 400, -30, 30);
  std::string why;
  ASSERT_TRUE(roi.IsValid(&why)) << why;
  // The centre column runs from the inner arc to the outer arc.
  auto spans = roi.ColumnSpans(400);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].top, -50 + 100, 0.01);
  EXPECT_NEAR(spans[0].bottom, -50 + 400, 0.01);
  // A column 150 px to the right starts on the side (30 degrees) and ends on the outer arc.
  spans = roi.ColumnSpans(550);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].top, -50 + 150 / std::tan(3.14159265358979 / 6), 0.01);
  EXPECT_NEAR(spans[0].bottom, -50 + std::sqrt(400.0 * 400 - 150.0 * 150), 0.01);
  EXPECT_TRUE(roi.Contains({400, 200}));
  EXPECT_FALSE(roi.Contains({400, 40}));   // inside the inner radius
  EXPECT_FALSE(roi.Contains({600, 60}));   // beyond the side
  EXPECT_TRUE(roi.ColumnSpans(620).empty());  // beyond 400 sin 30 = 200 px from the apex
}

TEST(RegionOfInterestTest, ConcavePolygonCanGiveTwoSpansInAColumn) {
  // A "U": the column through the notch is inside twice.
  const RegionOfInterest roi = RegionOfInterest::Polygon(
      {{0, 0}, {30, 0}, {30, 30}, {20, 30}, {20, 10}, {10, 10}, {10, 30}, {0, 30}});
  std::string why;
  ASSERT_TRUE(roi.IsValid(&why)) << why;
  const auto spans = roi.ColumnSpans(15);
  ASSERT_EQ(spans.size(), 1u);  // the notch is open at the bottom: only 0..10
  EXPECT_DOUBLE_EQ(spans[0].bottom, 10);
  const RegionOfInterest c = RegionOfInterest::Polygon(
      {{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 20}, {30, 20}, {30, 30}, {0, 30}});
  ASSERT_TRUE(c.IsValid(&why)) << why;
  const auto c_spans = c.ColumnSpans(20);
  ASSERT_EQ(c_spans.size(), 2u);
  EXPECT_DOUBLE_EQ(c_spans[0].top, 0);
  EXPECT_DOUBLE_EQ(c_spans[0].bottom, 10);
  EXPECT_DOUBLE_EQ(c_spans[1].top, 20);
  EXPECT_DOUBLE_EQ(c_spans[1].bottom, 30);
}

TEST(RegionOfInterestTest, DegenerateShapesAreInvalidWithAReason) {
  std::string why;
  EXPECT_FALSE(RegionOfInterest().IsValid(&why));
  EXPECT_EQ(why, "the ROI needs at least 3 vertices");
  EXPECT_FALSE(RegionOfInterest::Rectangle(0, 0, 0, 10).IsValid(&why));
  EXPECT_EQ(why, "rectangle width and height must be > 0");
  EXPECT_FALSE(RegionOfInterest::Polygon({{0, 0}, {10, 10}, {0, 10}, {10, 0}}).IsValid(&why));
  EXPECT_EQ(why, "the ROI polygon intersects itself");
  EXPECT_FALSE(RegionOfInterest::Polygon({{0, 0}, {10, 0}, {20, 0}}).IsValid(&why));
  EXPECT_EQ(why, "the ROI has less than one pixel of area");
  EXPECT_FALSE(RegionOfInterest::Sector({0, 0}, 50, 40, -10, 10).IsValid(&why));
  EXPECT_EQ(why, "sector radii must satisfy 0 <= inner < outer");
  EXPECT_FALSE(RegionOfInterest::Sector({0, 0}, 0, 40, 10, -10).IsValid(&why));
  EXPECT_EQ(why, "sector angles must satisfy -90 < from < to < 90 degrees");
  EXPECT_TRUE(RegionOfInterest::Sector({0, 0}, 0, 40, -10, 10).IsValid(&why)) << why;
}

}  // namespace
}  // namespace uscal
