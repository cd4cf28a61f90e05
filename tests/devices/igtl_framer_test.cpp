#include "devices/igtl_framer.h"

#include <gtest/gtest.h>
#include <igtl_util.h>

#include <random>

#include "tests/devices/igtl_test_server.h"

namespace uscal {
namespace {

using testing::Bytes;

constexpr uint64_t kLimit = uint64_t{64} << 20;

struct Framed {
  std::vector<IgtlFramedMessage> messages;
  std::vector<IgtlSkip> skips;
};

// Feeds `stream` in chunks of 1 to `max_chunk` bytes (seeded), as a socket might deliver it.
Framed Frame(const Bytes& stream, size_t max_chunk = 4096, unsigned seed = 1) {
  IgtlFramer framer(kLimit);
  Framed out;
  std::mt19937 random(seed);
  std::uniform_int_distribution<size_t> chunk(1, max_chunk);
  for (size_t at = 0; at < stream.size();) {
    const size_t n = std::min(chunk(random), stream.size() - at);
    framer.Append(stream.data() + at, n);
    at += n;
    while (auto event = framer.Next()) {
      if (auto* message = std::get_if<IgtlFramedMessage>(&*event)) {
        out.messages.push_back(std::move(*message));
      } else {
        out.skips.push_back(std::get<IgtlSkip>(*event));
      }
    }
  }
  return out;
}

void Append(Bytes* stream, const Bytes& message) {
  stream->insert(stream->end(), message.begin(), message.end());
}

// Frame i: a TRANSFORM then a 48 x 32 IMAGE, both stamped 100 + i.
std::vector<Bytes> Frames(int count) {
  std::vector<Bytes> messages;
  for (int i = 0; i < count; ++i) {
    messages.push_back(testing::PackTransform("ProbeToTracker", testing::PatternPose(i), 100 + i));
    messages.push_back(testing::PackImage("Image", testing::PatternImage(48, 32, i), 100 + i));
  }
  return messages;
}

Bytes Joined(const std::vector<Bytes>& messages) {
  Bytes stream;
  for (const Bytes& m : messages) Append(&stream, m);
  return stream;
}

void SetBodySize(Bytes* message, uint64_t size, bool fix_crc) {
  for (int i = 0; i < 8; ++i) (*message)[42 + i] = static_cast<unsigned char>(size >> (56 - 8 * i));
  if (!fix_crc) return;
  const uint64_t crc = crc64(message->data() + kIgtlHeaderSize,
                             std::min<uint64_t>(size, message->size() - kIgtlHeaderSize), 0);
  for (int i = 0; i < 8; ++i) (*message)[50 + i] = static_cast<unsigned char>(crc >> (56 - 8 * i));
}

// The frame indices (timestamp - 100) of the IMAGE messages that came through.
std::vector<int> ImageIndices(const Framed& framed) {
  std::vector<int> indices;
  for (const IgtlFramedMessage& m : framed.messages) {
    if (m.header.type == "IMAGE")
      indices.push_back(static_cast<int>(std::lround(m.header.timestamp - 100)));
  }
  return indices;
}

std::vector<int> AllBut(int count, std::initializer_list<int> missing) {
  std::vector<int> indices;
  for (int i = 0; i < count; ++i) {
    if (std::find(missing.begin(), missing.end(), i) == missing.end()) indices.push_back(i);
  }
  return indices;
}

TEST(IgtlFramerTest, AStreamInAnyChunkingYieldsEveryMessageAndNoSkip) {
  const std::vector<Bytes> messages = Frames(20);
  for (size_t max_chunk : {size_t{1}, size_t{7}, size_t{100000}}) {
    const Framed framed = Frame(Joined(messages), max_chunk);
    ASSERT_EQ(framed.messages.size(), messages.size()) << max_chunk;
    EXPECT_TRUE(framed.skips.empty()) << framed.skips.front().detail;
    for (size_t i = 0; i < messages.size(); ++i) {
      EXPECT_EQ(framed.messages[i].body,
                Bytes(messages[i].begin() + kIgtlHeaderSize, messages[i].end()));
    }
  }
}

TEST(IgtlFramerTest, AnImageDeclaringTenBytesTooFewCostsThatImageOnly) {
  for (bool fix_crc : {false, true}) {
    std::vector<Bytes> messages = Frames(30);
    Bytes& image = messages[2 * 10 + 1];
    SetBodySize(&image, image.size() - kIgtlHeaderSize - 10, fix_crc);
    const Framed framed = Frame(Joined(messages));
    EXPECT_EQ(ImageIndices(framed), AllBut(30, {10})) << fix_crc;
    EXPECT_EQ(framed.messages.size(), 59u);
    ASSERT_EQ(framed.skips.size(), 1u);
    EXPECT_EQ(framed.skips[0].reason, IgtlSkipReason::kBadHeader);
    EXPECT_NE(framed.skips[0].detail.find("image header needs 1608 bytes"), std::string::npos)
        << framed.skips[0].detail;
  }
}

TEST(IgtlFramerTest, AHeaderDeclaring60MiBIsRefusedBeforeAnyOfThatBodyIsAwaited) {
  std::vector<Bytes> messages = Frames(12);
  SetBodySize(&messages[2 * 5 + 1], uint64_t{60} << 20, false);
  IgtlFramer framer(kLimit);
  const Bytes stream = Joined(messages);
  // Only the 60 MiB header, its image header and the real pixels are there: the skip must
  // come without waiting for 60 MiB.
  const size_t before = [&] {
    size_t n = 0;
    for (int i = 0; i < 2 * 5 + 2; ++i) n += messages[i].size();
    return n;
  }();
  framer.Append(stream.data(), before);
  int images = 0, skips = 0;
  while (auto event = framer.Next()) {
    if (auto* m = std::get_if<IgtlFramedMessage>(&*event)) images += m->header.type == "IMAGE";
    skips += std::holds_alternative<IgtlSkip>(*event);
  }
  EXPECT_EQ(skips, 1);
  EXPECT_EQ(images, 5);
  EXPECT_EQ(ImageIndices(Frame(stream)), AllBut(12, {5}));
}

TEST(IgtlFramerTest, ACrcFailureIsSkippedAndTheNextMessageFound) {
  std::vector<Bytes> messages = Frames(10);
  messages[2 * 3 + 1][kIgtlHeaderSize + 500] ^= 0x10;  // a flipped pixel bit
  const Framed framed = Frame(Joined(messages), 333);
  EXPECT_EQ(ImageIndices(framed), AllBut(10, {3}));
  ASSERT_EQ(framed.skips.size(), 1u);
  EXPECT_EQ(framed.skips[0].reason, IgtlSkipReason::kCrcFailure);
  EXPECT_EQ(std::string(IgtlSkipReasonName(framed.skips[0].reason)), "CRC failure");
}

TEST(IgtlFramerTest, CorruptMessagesInARowAreEachCounted) {
  std::vector<Bytes> messages;  // images only: nothing valid between the corrupt ones
  for (int i = 0; i < 6; ++i) {
    messages.push_back(testing::PackImage("Image", testing::PatternImage(48, 32, i), 100 + i));
  }
  for (int i : {2, 3, 4}) messages[i][kIgtlHeaderSize + 300] ^= 0x01;
  const Framed framed = Frame(Joined(messages), 1000);
  EXPECT_EQ(ImageIndices(framed), AllBut(6, {2, 3, 4}));
  ASSERT_EQ(framed.skips.size(), 3u);
  for (const IgtlSkip& skip : framed.skips) EXPECT_EQ(skip.reason, IgtlSkipReason::kCrcFailure);
}

TEST(IgtlFramerTest, GarbageBetweenMessagesIsOneSkipAndLosesNoMessage) {
  std::vector<Bytes> messages = Frames(8);
  Bytes garbage(5000);
  std::mt19937 random(7);
  for (unsigned char& b : garbage) b = static_cast<unsigned char>(random());
  messages.insert(messages.begin() + 6, garbage);
  const Framed framed = Frame(Joined(messages), 900);
  EXPECT_EQ(ImageIndices(framed), AllBut(8, {}));
  EXPECT_EQ(framed.messages.size(), 16u);
  EXPECT_EQ(framed.skips.size(), 1u);
}

TEST(IgtlFramerTest, OneBadHeaderIn1500FramesKeeps1499Images) {
  std::vector<Bytes> messages = Frames(1500);
  messages[2 * 700 + 1][1] = 9;  // header version 9
  const Framed framed = Frame(Joined(messages), 65536);
  EXPECT_EQ(ImageIndices(framed), AllBut(1500, {700}));
  EXPECT_EQ(framed.skips.size(), 1u);
}

IgtlHeader HeaderOf(const Bytes& message) { return ParseIgtlHeader(message.data()); }

std::string Check(const Bytes& message) {
  bool need_more = false;
  const std::string why = CheckIgtlHeader(HeaderOf(message), message.data() + kIgtlHeaderSize,
                                          message.size() - kIgtlHeaderSize, kLimit, &need_more);
  EXPECT_FALSE(need_more);
  return why;
}

TEST(IgtlFramerTest, HeadersAreCheckedForVersionTypeAndASizeFitForTheType) {
  const Bytes transform = testing::PackTransform("P", Eigen::Matrix4d::Identity(), 0);
  const Bytes image = testing::PackImage("Image", testing::PatternImage(16, 8, 0), 0);
  EXPECT_EQ(Check(transform), "");
  EXPECT_EQ(Check(image), "");
  EXPECT_EQ(Check(EncodeIgtlHello()), "");
  EXPECT_EQ(Check(testing::ToVersion2(transform, {{"TransformStatus", "OK"}})), "");
  EXPECT_EQ(Check(testing::ToVersion2(image, {{"IGTL_DEVICE_NAME", "Image_Reference"}})), "");
  EXPECT_EQ(Check(testing::PackTrackingData(
                "Tracker", {{"ProbeToReference", Eigen::Matrix4d::Identity()}}, 0)),
            "");

  Bytes bad = transform;
  bad[1] = 4;
  EXPECT_NE(Check(bad).find("header version 4"), std::string::npos);
  bad = transform;
  std::memcpy(&bad[2], "TRANSFARM", 9);
  EXPECT_NE(Check(bad).find("unknown message type 'TRANSFARM'"), std::string::npos);
  bad = transform;
  bad[2] = 0x1b;  // an escape code in the type is reported escaped
  EXPECT_NE(Check(bad).find("\\x1bRANSFORM"), std::string::npos) << Check(bad);
  bad = transform;
  SetBodySize(&bad, 47, false);
  EXPECT_NE(Check(bad).find("TRANSFORM content of 47 bytes"), std::string::npos);
  bad = transform;
  SetBodySize(&bad, 2u << 20, false);
  EXPECT_NE(Check(bad).find("over the 1048576 bytes"), std::string::npos) << Check(bad);
  bad = image;
  SetBodySize(&bad, bad.size() - kIgtlHeaderSize + 1, false);
  EXPECT_NE(Check(bad).find("image header needs"), std::string::npos);
  bad = testing::ToVersion2(image, {{"k", "v"}});
  SetBodySize(&bad, bad.size() - kIgtlHeaderSize - 1, false);
  EXPECT_NE(Check(bad).find("IMAGE declares"), std::string::npos) << Check(bad);
}

TEST(IgtlFramerTest, AnImageHeaderNotYetArrivedAsksForMoreBytes) {
  const Bytes image = testing::PackImage("Image", testing::PatternImage(16, 8, 0), 0);
  bool need_more = false;
  EXPECT_EQ(
      CheckIgtlHeader(HeaderOf(image), image.data() + kIgtlHeaderSize, 71, kLimit, &need_more), "");
  EXPECT_TRUE(need_more);
  IgtlFramer framer(kLimit);
  framer.Append(image.data(), image.size() - 1);
  EXPECT_FALSE(framer.Next());
  EXPECT_EQ(framer.pending_bytes(), image.size() - 1);
  framer.Append(&image.back(), 1);
  const auto event = framer.Next();
  ASSERT_TRUE(event);
  EXPECT_TRUE(std::holds_alternative<IgtlFramedMessage>(*event));
  EXPECT_EQ(framer.pending_bytes(), 0u);
}

}  // namespace
}  // namespace uscal
