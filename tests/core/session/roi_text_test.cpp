#include "core/session/roi_text.h"

#include <gtest/gtest.h>

#include "core/util/errors.h"

namespace uscal {
namespace {

std::string ErrorOf(const std::string& text, const std::string& what) {
  try {
    ParseRoiText(text, what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RoiTextTest, TellsTheThreeShapesApartByTheirForm) {
  const RoiShape rectangle = ParseRoiText(" 225, 40,350 , 510 ", "ROI");
  EXPECT_EQ(rectangle.kind, RoiKind::kRectangle);
  EXPECT_EQ(rectangle.rectangle.x, 225);
  EXPECT_EQ(rectangle.rectangle.y, 40);
  EXPECT_EQ(rectangle.rectangle.width, 350);
  EXPECT_EQ(rectangle.rectangle.height, 510);
  const RoiShape polygon = ParseRoiText("10,10; 200,12.5; 100,150", "ROI");
  ASSERT_EQ(polygon.kind, RoiKind::kPolygon);
  ASSERT_EQ(polygon.polygon.size(), 3u);
  EXPECT_DOUBLE_EQ(polygon.polygon[1].y(), 12.5);
  const RoiShape sector = ParseRoiText("320,-20,40,400,-35,35", "ROI");
  ASSERT_EQ(sector.kind, RoiKind::kSector);
  EXPECT_DOUBLE_EQ(sector.sector.apex.y(), -20);
  EXPECT_DOUBLE_EQ(sector.sector.outer_radius, 400);
  EXPECT_DOUBLE_EQ(sector.sector.to_degrees, 35);
}

TEST(RoiTextTest, MalformedTextIsRefusedNamingTheFlagOrField) {
  EXPECT_EQ(ErrorOf("10, 20, 30", "ROI"), "ROI: expected X,Y,W,H (4 numbers), got '10, 20, 30'");
  EXPECT_EQ(ErrorOf("10,20,30.5,40", "ROI"),
            "ROI: X,Y,W,H must be whole pixels, got '10,20,30.5,40'");
  EXPECT_EQ(ErrorOf("10,x,30,40", "ROI"), "ROI: 'x' in '10,x,30,40' is not a number");
  EXPECT_EQ(ErrorOf("10,10;20", "ROI"), "ROI: vertex '20' is not x,y");
  EXPECT_EQ(ErrorOf("", "ROI"), "ROI: '' in '' is not a number");
  // The CLI's flags name themselves.
  try {
    ParseSectorRoiText("1,2,3", "--roi-sector");
    FAIL() << "three numbers are no sector";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--roi-sector: expected APEX_X,APEX_Y,INNER_R,OUTER_R,FROM_DEG,TO_DEG, got '1,2,3'");
  }
  EXPECT_THROW(ParseRectangleRoiText("1,2,3,inf", "--roi"), InputError);
  EXPECT_THROW(ParsePolygonRoiText("1,2;3,4;", "--roi-polygon"), InputError);
}

}  // namespace
}  // namespace uscal
