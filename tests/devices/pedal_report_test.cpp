#include "devices/pedal_report.h"

#include <gtest/gtest.h>

#include <vector>

namespace uscal {
namespace {

using Report = std::vector<unsigned char>;

std::vector<int> PressesOf(const PedalReportLayout& layout, const std::vector<Report>& reports) {
  PedalPressDetector detector;
  std::vector<int> presses;
  for (const Report& r : reports) {
    for (int b : detector.Feed(HeldButtons(layout, r.data(), r.size()))) presses.push_back(b);
  }
  return presses;
}

// Report byte sequences as each layout's HID report defines them (press, release, ...).
// They are written from the devices' documented layouts, not captured from our hardware.
TEST(PedalReportTest, VecInfinityButtonsAreBitsOfTheFirstByte) {
  const PedalReportLayout* layout = FindPedalLayout(0x05f3, 0x00ff);
  ASSERT_NE(layout, nullptr);
  EXPECT_EQ(layout->name, "vec-infinity");
  // left down, up; middle down, right down too (both held), both up.
  const std::vector<Report> reports = {{0x01, 0x00}, {0x00, 0x00}, {0x02, 0x00},
                                       {0x06, 0x00}, {0x00, 0x00}};
  EXPECT_EQ(PressesOf(*layout, reports), (std::vector<int>{1, 2, 3}));
}

TEST(PedalReportTest, KeyboardPedalFindsItsKeyInAnySlot) {
  const PedalReportLayout* layout = FindPedalLayout(0x0c45, 0x7403);
  ASSERT_NE(layout, nullptr);
  EXPECT_EQ(layout->kind, PedalReportLayout::Kind::kKeyboardKeys);
  // Boot keyboard reports: modifiers, reserved, six key codes. Pedal 2 sends 'b' (0x05).
  const std::vector<Report> reports = {
      {0, 0, 0x05, 0, 0, 0, 0, 0},     // pedal 2 down
      {0, 0, 0x05, 0, 0, 0, 0, 0},     // repeated while held: not a new press
      {0, 0, 0x05, 0x04, 0, 0, 0, 0},  // pedal 1 joins in the second slot
      {0, 0, 0, 0, 0, 0, 0, 0},        // all up
      {0x02, 0, 0x06, 0, 0, 0, 0, 0},  // pedal 3 with shift held
  };
  EXPECT_EQ(PressesOf(*layout, reports), (std::vector<int>{2, 1, 3}));
}

TEST(PedalReportTest, XkeysPedalUsesBitsOneToThree) {
  const PedalReportLayout* layout = FindPedalLayout(0x05f3, 0x0268);
  ASSERT_NE(layout, nullptr);
  const std::vector<Report> reports = {{0x01}, {0x02}, {0x00}, {0x08}, {0x0c}};
  // 0x01 is not a pedal; 0x02 left, 0x08 right, then middle joins (0x0c).
  EXPECT_EQ(PressesOf(*layout, reports), (std::vector<int>{1, 3, 2}));
}

TEST(PedalReportTest, ShortReportHoldsNothing) {
  PedalReportLayout layout;
  layout.kind = PedalReportLayout::Kind::kButtonBits;
  layout.byte_index = 3;
  layout.codes = {0x01};
  const Report report = {0xff, 0xff};
  EXPECT_EQ(HeldButtons(layout, report.data(), report.size()), 0u);
  EXPECT_EQ(HeldButtons(layout, nullptr, 0), 0u);
}

TEST(PedalReportTest, CustomLayoutsParseAndBadOnesSayWhy) {
  std::string why;
  const auto bits = ParsePedalLayout("bits:1:0x10,0x20", &why);
  ASSERT_TRUE(bits) << why;
  EXPECT_EQ(bits->byte_index, 1);
  EXPECT_EQ(bits->codes, (std::vector<uint8_t>{0x10, 0x20}));
  const Report report = {0x00, 0x20};
  EXPECT_EQ(HeldButtons(*bits, report.data(), report.size()), 2u);
  const auto keys = ParsePedalLayout("keys:2:30", &why);
  ASSERT_TRUE(keys) << why;
  EXPECT_EQ(keys->kind, PedalReportLayout::Kind::kKeyboardKeys);

  for (const std::string bad : {"bits", "bits:1", "wheel:0:1", "bits:x:1", "bits:0:", "bits:0:0",
                                "bits:0:256", "bits:99:1", "keys:2:1,,2"}) {
    why.clear();
    EXPECT_FALSE(ParsePedalLayout(bad, &why)) << bad;
    EXPECT_NE(why.find(bad), std::string::npos) << why;
  }
}

TEST(PedalReportTest, KnownLayoutsAreWellFormed) {
  for (const PedalReportLayout& layout : KnownPedalLayouts()) {
    EXPECT_FALSE(layout.name.empty());
    EXPECT_FALSE(layout.description.empty());
    EXPECT_NE(layout.vendor_id, 0);
    EXPECT_FALSE(layout.codes.empty());
    EXPECT_EQ(FindPedalLayout(layout.vendor_id, layout.product_id), &layout)
        << "two entries for one VID:PID";
  }
  EXPECT_EQ(FindPedalLayout(0x1234, 0x5678), nullptr);
}

}  // namespace
}  // namespace uscal
