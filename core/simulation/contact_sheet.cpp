#include "core/simulation/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace uscal {

std::vector<int> ContactSheetFrames(int frame_count, const ContactSheetOptions& options) {
  const int tiles = std::min(frame_count, options.columns * options.rows);
  std::vector<int> frames;
  for (int i = 0; i < tiles; ++i) {
    frames.push_back(tiles == 1 ? 0
                                : static_cast<int>(std::lround(
                                      static_cast<double>(i) * (frame_count - 1) / (tiles - 1))));
  }
  return frames;
}

cv::Mat MakeContactSheet(const TrackedSequence& sequence, const ContactSheetOptions& options) {
  if (!sequence.has_images() || sequence.frames.empty()) return cv::Mat();
  const int tile_w = std::max(1, static_cast<int>(std::lround(sequence.width * options.tile_scale)));
  const int tile_h = std::max(1, static_cast<int>(std::lround(sequence.height * options.tile_scale)));
  const int gap = 4;
  cv::Mat sheet(options.rows * (tile_h + gap) + gap, options.columns * (tile_w + gap) + gap,
                CV_8UC1, cv::Scalar(90));
  const std::vector<int> frames =
      ContactSheetFrames(static_cast<int>(sequence.frames.size()), options);
  for (size_t i = 0; i < frames.size(); ++i) {
    const TrackedFrame& frame = sequence.frames[frames[i]];
    if (frame.image.empty()) continue;
    const int col = static_cast<int>(i) % options.columns;
    const int row = static_cast<int>(i) / options.columns;
    cv::Mat tile = sheet(cv::Rect(gap + col * (tile_w + gap), gap + row * (tile_h + gap), tile_w,
                                  tile_h));
    cv::resize(frame.image.AsMat(), tile, tile.size(), 0, 0, cv::INTER_AREA);
    cv::putText(tile, std::to_string(frames[i]), cv::Point(4, tile_h - 6),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(200), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace uscal
