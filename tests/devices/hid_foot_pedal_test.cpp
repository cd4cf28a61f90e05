#include "devices/hid_foot_pedal.h"

#include <gtest/gtest.h>

#include "devices/manual_trigger.h"
#include "tests/devices/device_test_sink.h"

namespace uscal {
namespace {

TEST(HidFootPedalTest, EnumerationRunsAndListsWhatItFinds) {
  std::string error;
  const std::vector<HidDeviceInfo> devices = ListHidDevices(&error);
  EXPECT_TRUE(error.empty()) << error;
  const std::string text = HidDeviceListText(devices);
  if (devices.empty()) {
    EXPECT_EQ(text, "no HID devices found\n");
  } else {
    EXPECT_NE(text.find(devices.front().path), std::string::npos);
  }
}

TEST(HidFootPedalTest, AnAbsentPedalFailsWithAClearMessage) {
  FootPedalOptions options;
  std::string why;
  // A VID:PID no real device uses, with a layout given.
  ASSERT_TRUE(options.SetVidPid("fffe:fffd", &why)) << why;
  options.layout = ParsePedalLayout("bits:0:1", &why);
  ASSERT_TRUE(options.IsValid(&why)) << why;
  HidFootPedal pedal(options);
  testing::CollectingSink sink;
  pedal.Start(&sink);
  ASSERT_TRUE(sink.WaitForStatus(DeviceStatus::kFailed, 10));
  pedal.Stop();
  EXPECT_NE(sink.statuses.back().message.find("no HID device fffe:fffd is connected"), std::string::npos)
      << sink.statuses.back().message;
}

TEST(HidFootPedalTest, OptionsNeedAKnownOrGivenLayout) {
  FootPedalOptions options;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why)) << "no VID:PID";
  EXPECT_FALSE(options.SetVidPid("05f3", &why));
  EXPECT_FALSE(options.SetVidPid("05f3:00ff:1", &why));
  ASSERT_TRUE(options.SetVidPid("05f3:00ff", &why));
  EXPECT_TRUE(options.IsValid(&why)) << "the VEC pedal's layout is known: " << why;
  EXPECT_EQ(options.EffectiveLayout().name, "vec-infinity");
  options.button = 4;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("buttons 1 to 3"), std::string::npos) << why;
  ASSERT_TRUE(options.SetVidPid("1234:5678", &why));
  options.button = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("no known report layout for 1234:5678"), std::string::npos) << why;
}

TEST(ManualTriggerTest, FiresOnlyWhileStarted) {
  ManualTrigger trigger("space bar");
  EXPECT_FALSE(trigger.Fire());
  testing::CollectingSink sink;
  trigger.Start(&sink);
  EXPECT_TRUE(sink.HasStatus(DeviceStatus::kConnected));
  EXPECT_TRUE(trigger.Fire());
  EXPECT_TRUE(trigger.Fire());
  trigger.Stop();
  EXPECT_FALSE(trigger.Fire());
  ASSERT_EQ(sink.triggers.size(), 2u);
  EXPECT_EQ(sink.triggers[0].source, "space bar");
}

}  // namespace
}  // namespace uscal
