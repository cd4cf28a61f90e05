#pragma once
// An 8-bit grey image whose pixels are shared, not owned: copying a GrayImage never copies
// pixels. A sequence keeps all its frames in one block and each frame points into it.
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>

namespace uscal {

class GrayImage {
 public:
  GrayImage() = default;
  // A new zeroed image of its own.
  GrayImage(int width, int height);
  // A view of pixels owned elsewhere (e.g. one frame of a sequence block); `owner` keeps
  // them alive.
  GrayImage(int width, int height, std::shared_ptr<uint8_t> pixels);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_ == nullptr; }
  size_t size_bytes() const { return static_cast<size_t>(width_) * height_; }

  const uint8_t* data() const { return pixels_.get(); }
  uint8_t* mutable_data() { return pixels_.get(); }
  uint8_t at(int x, int y) const { return pixels_.get()[static_cast<size_t>(y) * width_ + x]; }
  const uint8_t* row(int y) const { return pixels_.get() + static_cast<size_t>(y) * width_; }

  // An OpenCV header over the same pixels (no copy). Writing through it writes the image.
  cv::Mat AsMat() const;
  // A deep copy, for when a frame must outlive changes to its source.
  GrayImage Clone() const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::shared_ptr<uint8_t> pixels_;
};

}  // namespace uscal
