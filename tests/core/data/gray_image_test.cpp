#include "core/data/gray_image.h"

#include <gtest/gtest.h>

namespace uscal {
namespace {

TEST(GrayImageTest, NewImageIsZeroedAndCopiesSharePixels) {
  GrayImage image(5, 3);
  EXPECT_EQ(image.size_bytes(), 15u);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(image.at(x, y), 0);
  }
  const GrayImage copy = image;
  image.mutable_data()[7] = 200;
  EXPECT_EQ(copy.data(), image.data());
  EXPECT_EQ(copy.at(2, 1), 200);
}

TEST(GrayImageTest, CloneIsDeepAndMatIsAView) {
  GrayImage image(4, 2);
  image.mutable_data()[1] = 9;
  const GrayImage clone = image.Clone();
  image.mutable_data()[1] = 10;
  EXPECT_EQ(clone.at(1, 0), 9);
  cv::Mat mat = image.AsMat();
  EXPECT_EQ(mat.rows, 2);
  EXPECT_EQ(mat.cols, 4);
  mat.at<uint8_t>(1, 3) = 77;
  EXPECT_EQ(image.at(3, 1), 77);
  EXPECT_EQ(image.row(1)[3], 77);
  EXPECT_TRUE(GrayImage().empty());
  EXPECT_TRUE(GrayImage().AsMat().empty());
  EXPECT_TRUE(GrayImage().Clone().empty());
}

TEST(GrayImageTest, ViewIntoABlockKeepsTheBlockAlive) {
  GrayImage view;
  {
    std::shared_ptr<uint8_t> block(new uint8_t[20](), std::default_delete<uint8_t[]>());
    block.get()[10] = 42;
    view = GrayImage(5, 2, std::shared_ptr<uint8_t>(block, block.get() + 10));
  }
  EXPECT_EQ(view.at(0, 0), 42);
}

}  // namespace
}  // namespace uscal
