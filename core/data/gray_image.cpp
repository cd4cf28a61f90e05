#include "core/data/gray_image.h"

#include <cstring>

namespace uscal {

GrayImage::GrayImage(int width, int height)
    : width_(width),
      height_(height),
      pixels_(new uint8_t[static_cast<size_t>(width) * height](), std::default_delete<uint8_t[]>()) {}

GrayImage::GrayImage(int width, int height, std::shared_ptr<uint8_t> pixels)
    : width_(width), height_(height), pixels_(std::move(pixels)) {}

cv::Mat GrayImage::AsMat() const {
  if (empty()) return cv::Mat();
  return cv::Mat(height_, width_, CV_8UC1, const_cast<uint8_t*>(pixels_.get()));
}

GrayImage GrayImage::Clone() const {
  if (empty()) return GrayImage();
  GrayImage copy(width_, height_);
  std::memcpy(copy.mutable_data(), data(), size_bytes());
  return copy;
}

}  // namespace uscal
