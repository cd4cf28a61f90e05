#pragma once
// A contact sheet: a dozen frames of a sequence tiled in a grid, each labelled with its
// frame number, for looking at simulated (or recorded) B-scans at a glance.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/data/tracked_frame.h"

namespace uscal {

struct ContactSheetOptions {
  int columns = 4;
  int rows = 3;
  double tile_scale = 0.5;  // each frame shrunk by this factor
};

// Frames evenly spread over the sequence (first and last included).
std::vector<int> ContactSheetFrames(int frame_count, const ContactSheetOptions& options);
// 8-bit grey; an empty matrix for a sequence without images.
cv::Mat MakeContactSheet(const TrackedSequence& sequence,
                         const ContactSheetOptions& options = ContactSheetOptions());

}  // namespace uscal
