#include "devices/igtl_messages.h"

#include <gtest/gtest.h>
#include <igtl_util.h>

#include "tests/devices/igtl_test_server.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::Bytes;

IgtlContent Decode(const Bytes& message, IgtlHeader* header_out = nullptr) {
  const IgtlHeader header = ParseIgtlHeader(message.data());
  if (header_out != nullptr) *header_out = header;
  const std::vector<unsigned char> body(message.begin() + kIgtlHeaderSize, message.end());
  return DecodeIgtlMessage(header, body);
}

TEST(IgtlMessagesTest, TransformPackedByTheLibraryDecodes) {
  const Eigen::Matrix4d pose = testing::PatternPose(5);
  IgtlHeader header;
  const IgtlContent content = Decode(testing::PackTransform("ProbeToTracker", pose, 12.25), &header);
  EXPECT_EQ(header.version, 1);
  EXPECT_EQ(header.type, "TRANSFORM");
  EXPECT_EQ(header.device, "ProbeToTracker");
  EXPECT_NEAR(header.timestamp, 12.25, 1e-6);
  ASSERT_TRUE(content.problem.empty()) << content.problem;
  const auto* transform = std::get_if<IgtlTransform>(&content.value);
  ASSERT_NE(transform, nullptr);
  EXPECT_MATRIX_NEAR(transform->matrix, pose, 1e-4);  // float32 on the wire
  EXPECT_EQ(transform->status, TransformStatus::kOk);
}

TEST(IgtlMessagesTest, GreyAndRgbImagesDecodeToGrey) {
  const GrayImage image = testing::PatternImage(64, 48, 3);
  for (int components : {1, 3, 4}) {
    const IgtlContent content = Decode(testing::PackImage("Image_Reference", image, 1.0, components));
    ASSERT_TRUE(content.problem.empty()) << components << ": " << content.problem;
    const auto* decoded = std::get_if<IgtlImage>(&content.value);
    ASSERT_NE(decoded, nullptr);
    ASSERT_EQ(decoded->image.width(), 64);
    ASSERT_EQ(decoded->image.height(), 48);
    // R = G = B = grey converts back to the same grey (within rounding).
    int worst = 0;
    for (size_t i = 0; i < image.size_bytes(); ++i) {
      worst = std::max(worst, std::abs(int{decoded->image.data()[i]} - int{image.data()[i]}));
    }
    EXPECT_LE(worst, components == 1 ? 0 : 1) << components;
  }
}

TEST(IgtlMessagesTest, Version2BodiesAreUnwrappedAndTheirStatusRead) {
  const Eigen::Matrix4d pose = testing::PatternPose(2);
  const Bytes v1 = testing::PackTransform("StylusToTracker", pose, 3.0);
  IgtlHeader header;
  IgtlContent content = Decode(testing::ToVersion2(v1, {{"TransformStatus", "OK"}}), &header);
  EXPECT_EQ(header.version, 2);
  ASSERT_TRUE(content.problem.empty()) << content.problem;
  EXPECT_EQ(content.metadata.at("TransformStatus"), "OK");
  EXPECT_MATRIX_NEAR(std::get<IgtlTransform>(content.value).matrix, pose, 1e-4);
  content = Decode(testing::ToVersion2(v1, {{"TransformStatus", "INVALID"}}));
  EXPECT_EQ(std::get<IgtlTransform>(content.value).status, TransformStatus::kInvalid);
  content = Decode(testing::ToVersion2(testing::PackImage("Image", testing::PatternImage(8, 8, 1), 0), {}));
  EXPECT_NE(std::get_if<IgtlImage>(&content.value), nullptr) << content.problem;
}

TEST(IgtlMessagesTest, CorruptOrUnsupportedMessagesAreReportedNotDecoded) {
  // (A failed CRC never gets here: the framer skips it, IgtlFramerTest.)
  const GrayImage image = testing::PatternImage(16, 16, 0);
  IgtlContent content = Decode(testing::PackImage("Image", image, 0, 1, 5 /* uint16 */));
  EXPECT_NE(content.problem.find("8-bit"), std::string::npos) << content.problem;

  // An image header that claims more pixels than the body holds: cut the pixels short and
  // fix the CRC and size, so only the size check can catch it.
  Bytes short_image = testing::PackImage("Image", image, 0);
  short_image.resize(short_image.size() - 100);
  IgtlHeader header = ParseIgtlHeader(short_image.data());
  header.body_size = short_image.size() - kIgtlHeaderSize;
  std::vector<unsigned char> body(short_image.begin() + kIgtlHeaderSize, short_image.end());
  header.crc = crc64(body.data(), body.size(), 0);
  content = DecodeIgtlMessage(header, body);
  EXPECT_NE(content.problem.find("pixel bytes"), std::string::npos) << content.problem;

  // A version 2 body whose metadata sizes overrun it.
  Bytes v2 = testing::ToVersion2(testing::PackTransform("P", Eigen::Matrix4d::Identity(), 0), {{"k", "v"}});
  header = ParseIgtlHeader(v2.data());
  body.assign(v2.begin() + kIgtlHeaderSize, v2.end());
  body[4] = 0x7f;  // metadata size ~2 GB
  header.crc = crc64(body.data(), body.size(), 0);
  content = DecodeIgtlMessage(header, body);
  EXPECT_NE(content.problem.find("does not fit"), std::string::npos) << content.problem;
}

TEST(IgtlMessagesTest, LongDeviceNamesComeFromTheMetadataAsPlusSendsThem) {
  // PLUS cuts the header's name to 20 characters and sends the whole one as metadata.
  const Bytes v1 =
      testing::PackTransform("NeedleTipCalibratedToReference", Eigen::Matrix4d::Identity(), 0);
  IgtlHeader header;
  IgtlContent content = Decode(v1, &header);
  EXPECT_EQ(header.device, "NeedleTipCalibratedT");
  EXPECT_EQ(content.device, "NeedleTipCalibratedT");
  content =
      Decode(testing::ToVersion2(v1, {{"IGTL_DEVICE_NAME", "NeedleTipCalibratedToReference"}}));
  EXPECT_EQ(content.device, "NeedleTipCalibratedToReference");
  EXPECT_TRUE(std::holds_alternative<IgtlTransform>(content.value)) << content.problem;
}

TEST(IgtlMessagesTest, TrackingDataDecodesToOnePosePerTool) {
  const Eigen::Matrix4d probe = testing::PatternPose(3), stylus = testing::PatternPose(-4);
  Bytes message = testing::PackTrackingData(
      "Tracker", {{"ProbeToReference", probe}, {"StylusTipToRef", stylus}}, 5.0);
  // The library packs no name of the full 20 characters; PLUS sends them: write one in.
  std::memcpy(&message[kIgtlHeaderSize + 70], "StylusTipToReference", 20);
  const IgtlContent content = Decode(message);
  ASSERT_TRUE(content.problem.empty()) << content.problem;
  const auto& tools = std::get<IgtlTrackingData>(content.value).tools;
  ASSERT_EQ(tools.size(), 2u);
  EXPECT_EQ(tools[0].first, "ProbeToReference");
  EXPECT_MATRIX_NEAR(tools[0].second, probe, 1e-4);
  EXPECT_EQ(tools[1].first, "StylusTipToReference");  // 20 characters: the whole field
  EXPECT_MATRIX_NEAR(tools[1].second, stylus, 1e-4);
}

TEST(IgtlMessagesTest, AnEncodedTransformDecodesToItsNameAndMatrix) {
  Eigen::Matrix4d image_to_probe = Eigen::Matrix4d::Identity();
  image_to_probe.topLeftCorner<3, 3>() =
      testing::PatternPose(7).topLeftCorner<3, 3>() * Eigen::Vector3d(0.12, 0.13, 1).asDiagonal();
  image_to_probe.topRightCorner<3, 1>() = Eigen::Vector3d(-15.5, 42.25, 3);
  IgtlHeader header;
  const IgtlContent content =
      Decode(EncodeIgtlTransform("ImageToProbe", image_to_probe, 12.5), &header);
  EXPECT_EQ(header.version, 1);
  EXPECT_EQ(header.device, "ImageToProbe");
  EXPECT_NEAR(header.timestamp, 12.5, 1e-6);
  EXPECT_MATRIX_NEAR(std::get<IgtlTransform>(content.value).matrix, image_to_probe, 1e-5);
}

TEST(IgtlMessagesTest, OtherMessageTypesAreIgnoredQuietly) {
  const Bytes hello = EncodeIgtlHello();
  const IgtlContent content = Decode(hello);
  EXPECT_TRUE(content.problem.empty());
  EXPECT_TRUE(std::holds_alternative<std::monostate>(content.value));
}

TEST(IgtlMessagesTest, TheGreetingIsAHeaderVersion1Status) {
  const Bytes hello = EncodeIgtlHello();
  ASSERT_GE(hello.size(), kIgtlHeaderSize);
  const IgtlHeader header = ParseIgtlHeader(hello.data());
  EXPECT_EQ(header.version, 1);
  EXPECT_EQ(header.type, "STATUS");
  EXPECT_EQ(header.device, "uscal");
  EXPECT_EQ(header.body_size, hello.size() - kIgtlHeaderSize);
}

}  // namespace
}  // namespace uscal
