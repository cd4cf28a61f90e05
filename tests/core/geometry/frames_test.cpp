#include "core/geometry/frames.h"

#include <gtest/gtest.h>

namespace uscal {
namespace {

TEST(FramesTest, PlusNamesRoundTrip) {
  EXPECT_EQ(kTrackerFromProbe.PlusName(), "ProbeToTracker");
  EXPECT_EQ(kTrackerFromProbe.TargetFromSource(), "tracker_from_probe");
  TransformName name;
  ASSERT_TRUE(ParsePlusTransformName("StylusTipToStylusTransform", &name));
  EXPECT_EQ(name.from, "StylusTip");
  EXPECT_EQ(name.to, "Stylus");
  EXPECT_EQ(name.TargetFromSource(), "stylus_from_stylus_tip");
  ASSERT_TRUE(ParsePlusTransformName("ReferenceToTracker", &name));
  EXPECT_EQ(name.from, "Reference");
  EXPECT_FALSE(ParsePlusTransformName("Timestamp", &name));
  EXPECT_FALSE(ParsePlusTransformName("Tomato", &name));
}

}  // namespace
}  // namespace uscal
