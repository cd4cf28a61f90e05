#pragma once
// Candidate wire dots in one B-scan, as PLUS's fCal segmentation finds them (Chen et al. 2009,
// "A real-time freehand ultrasound calibration system with automatic accuracy feedback and
// control"; Lasso et al. 2014, PLUS): four morphological top-hats with a
// bar (0, 45, 90 and 135 degrees) remove what is longer than the bar (walls, reverberation
// lines), an opening with a disc removes speckle smaller than a wire's echo, a threshold at a
// percentage of the brightest response keeps the blobs, and each blob becomes a dot at its
// intensity-weighted centre. The morphology runs on the image reduced by an integer factor
// chosen so that the disc keeps a radius of at least 1.5 pixels (its cost falls with the square
// of the factor); the centres are then measured on the full-resolution pixels.
#include <Eigen/Core>
#include <array>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/data/gray_image.h"
#include "core/io/plus_config.h"

namespace uscal {

struct DotCandidate {
  // Pixels, sub-pixel: the centre at the reduced scale, then (RefineDotCentre) at full
  // resolution.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double intensity = 0;  // sum of the blob's response, in units of full white pixels
  bool refined = false;
  int blob = 0;       // the blob's label in WireDotFinderBuffers::labels
  cv::Rect blob_box;  // its bounding box at the reduced scale
};

// The pixel sizes the dot finder works with, derived once from the parameters and the image.
struct WireDotFinderSetup {
  int width = 0, height = 0;
  cv::Rect search;         // where dots are accepted (clip rectangle less an 8-pixel border)
  cv::Rect working;        // what the morphology reads: the clip rectangle and the bar's margin
  int scale = 1;           // reduction factor of the morphology
  int bar_half_px = 0;     // bar half-length at the reduced scale
  int disc_radius_px = 0;  // disc radius at the reduced scale
  double threshold_fraction = 0.1;
  int max_candidates = 20;
  std::array<cv::Mat, 4> bars;  // structuring elements, 0, 45, 90, 135 degrees
  cv::Mat disc;
  int full_disc_radius_px = 1;  // PLUS's disc at full resolution, for the centres
  cv::Mat full_disc;

  // Throws std::invalid_argument when the clip rectangle misses the image.
  static WireDotFinderSetup Make(const PlusSegmentationParameters& parameters, int width,
                                 int height);
};

// Reusable buffers of one worker thread: dot finding allocates nothing after the first frame.
// They also hold the last frame's reduced images, which RefineDotCentre reads.
struct WireDotFinderBuffers {
  double threshold = 0;
  cv::Mat reduced, response, opened, scratch, labels, stats, centroids;
  cv::Mat patch, patch_opened, patch_mask, patch_labels;
};

// The brightest max_candidates dots, brightest first, centred at the reduced scale. `image` must
// be width x height.
std::vector<DotCandidate> FindDotCandidates(const GrayImage& image, const WireDotFinderSetup& setup,
                                            WireDotFinderBuffers* buffers);

// The candidate's centre as PLUS measures it, on the full-resolution pixels around it (only the
// dots that matter are refined: the cost is in the pixels). `image` and `buffers` must be those
// of the FindDotCandidates call that found it.
void RefineDotCentre(const GrayImage& image, const WireDotFinderSetup& setup,
                     WireDotFinderBuffers* buffers, DotCandidate* candidate);

}  // namespace uscal
