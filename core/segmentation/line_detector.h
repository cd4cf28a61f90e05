#pragma once
// Prager's automatic line detector (Prager 1998, Appendix, "Automatic detection of lines in
// ultrasound images", Fig. 14):
//  1. n vertical scan lines at regular intervals across the ROI; on each, the first strong
//     dark-to-light edge inside the ROI (ScanLineEdgeFinder, eq. 11-12);
//  2. RANSAC over all nC2 pairs of edge points (BestLineThroughPairs, exhaustive);
//     consensus = the points at most d above or below the line;
//  3. acceptance: consensus >= p * m, where m is the number of scan lines whose span inside
//     the ROI the line crosses (not always n: Fig. 14's points 1, 10 and 11); "at least a
//     fraction p", as the text says (Fig. 14's caption, "accepted if p < 7/8", reads as a
//     strict inequality; the two differ only at p = consensus / m exactly);
//  4. least-squares refinement on the consensus set, and the line's two ends where it
//     leaves the ROI.
// The scan-line geometry depends only on the ROI and the image size, so it is computed once.
// Detect() is const and thread safe: one detector serves every worker of a batch.
#include <vector>

#include "core/data/gray_image.h"
#include "core/segmentation/line_detection.h"
#include "core/segmentation/line_detector_options.h"
#include "core/segmentation/scan_line_edge_finder.h"

namespace uscal {

class LineDetector {
 public:
  // For images of width x height. Throws std::invalid_argument when the options are not
  // valid (callers check options.IsValid() first and report the reason).
  LineDetector(LineDetectorOptions options, int width, int height);

  // An image of another size, or an empty one, is rejected with kReasonNoImage.
  LineDetection Detect(const GrayImage& image) const;

  // m of the acceptance test: the scan lines whose span inside the ROI `line` crosses
  // (within d of the span's ends, where an edge point could still be in the consensus).
  int MaximumConsensus(const ImageLine& line) const;

  const LineDetectorOptions& options() const { return options_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct RowRun {
    int first_row = 0;  // the pixel rows of one span
    int rows = 0;
  };
  struct ScanLine {
    int x = 0;
    std::vector<ColumnSpan> spans;  // inside the ROI and the image, top first
    std::vector<RowRun> runs;       // one per span
  };

  // The scan line's edge point inside the ROI: the first run that has a maximum above T
  // wins; failing that, the largest maximum of all runs.
  void FindEdge(const GrayImage& image, const ScanLine& scan_line, std::vector<float>* scratch,
                ScanLineResult* result) const;

  LineDetectorOptions options_;
  int width_;
  int height_;
  ScanLineEdgeFinder edge_finder_;
  std::vector<ScanLine> scan_lines_;
};

}  // namespace uscal
