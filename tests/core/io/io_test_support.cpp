#include "tests/core/io/io_test_support.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <cstring>
#include <random>

#include "core/util/errors.h"

namespace uscal::testing {

Eigen::Matrix4d RandomRigidPose(std::mt19937_64& random, double max_translation_mm) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> offset(-max_translation_mm, max_translation_mm);
  const Eigen::Quaterniond rotation =
      Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random)).normalized();
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  pose.col(3).head<3>() << offset(random), offset(random), offset(random);
  return pose;
}

TrackedSequence MakeTestSequence(int width, int height, int frames, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> pixel(0, 255);
  std::uniform_real_distribution<double> number(-500, 500);
  TrackedSequence sequence;
  sequence.width = width;
  sequence.height = height;
  sequence.orientation = width > 0 ? "MF" : "XX";
  sequence.extra_header = {{"UltrasoundImageType", "BRIGHTNESS"}};
  for (int i = 0; i < frames; ++i) {
    TrackedFrame frame;
    if (width > 0) {
      frame.image = GrayImage(width, height);
      // Runs of equal pixels, so that compression has something to do, plus noise.
      for (size_t p = 0; p < frame.image.size_bytes(); ++p) {
        frame.image.mutable_data()[p] =
            static_cast<std::uint8_t>(p % 97 < 50 ? (p / 97) % 256 : pixel(random));
      }
    }
    frame.SetTransform(kTrackerFromProbe, RandomRigidPose(random, 1000), TransformStatus::kOk);
    Eigen::Matrix4d stylus = Eigen::Matrix4d::Identity();
    stylus.col(3) << 0.5, -0.5, 0.5, 1;
    frame.SetTransform(kTrackerFromStylus, stylus,
                       i % 2 == 1 ? TransformStatus::kInvalid : TransformStatus::kOk);
    frame.timestamp = 1000.0 + i / 11.5 + number(random) * 1e-9;
    frame.unfiltered_timestamp = frame.timestamp + 0.001;
    frame.frame_number = 1449 + i;
    frame.image_ok = i != 2;
    frame.fields["Comment"] = "frame " + std::to_string(i) + " of a test";
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

void ExpectSameSequence(const TrackedSequence& expected, const TrackedSequence& actual) {
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  EXPECT_EQ(expected.orientation, actual.orientation);
  ASSERT_EQ(expected.frames.size(), actual.frames.size());
  for (size_t i = 0; i < expected.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const TrackedFrame& e = expected.frames[i];
    const TrackedFrame& a = actual.frames[i];
    EXPECT_EQ(e.image_ok, a.image_ok);
    EXPECT_EQ(e.timestamp, a.timestamp);
    EXPECT_EQ(e.unfiltered_timestamp, a.unfiltered_timestamp);
    EXPECT_EQ(e.frame_number, a.frame_number);
    EXPECT_EQ(e.fields, a.fields);
    ASSERT_EQ(e.transforms.size(), a.transforms.size());
    for (const auto& [name, transform] : e.transforms) {
      ASSERT_TRUE(a.transforms.count(name)) << name;
      EXPECT_EQ(transform.status, a.transforms.at(name).status) << name;
      EXPECT_TRUE(transform.matrix == a.transforms.at(name).matrix) << name;
    }
    if (expected.has_images()) {
      ASSERT_FALSE(a.image.empty());
      ASSERT_EQ(a.image.size_bytes(), e.image.size_bytes());
      EXPECT_EQ(0, std::memcmp(e.image.data(), a.image.data(), e.image.size_bytes()));
    } else {
      EXPECT_TRUE(a.image.empty());
    }
  }
}

void WriteBytes(const std::string& path, const std::string& content) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr) << path;
  ASSERT_EQ(std::fwrite(content.data(), 1, content.size(), file), content.size());
  std::fclose(file);
}

void ExpectInputError(const std::function<void()>& read, const std::string& path,
                      const std::string& expected_words) {
  try {
    read();
    ADD_FAILURE() << "no InputError for " << path << " (expected: " << expected_words << ")";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(expected_words), std::string::npos)
        << "message: " << message << "\nexpected words: " << expected_words;
  }
}

}  // namespace uscal::testing
