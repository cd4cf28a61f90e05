#include "core/segmentation/wire_dot_finder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace uscal {

namespace {

// PLUS keeps dots at least this far inside the clip rectangle (its MIN_WINDOW_DIST).
constexpr int kBorder_px = 8;
constexpr double kCandidateThresholdShare = 0.7;

// A line of ones through the centre of a (2 half + 1)-square, at 0, 45, 90 or 135 degrees
// (image rows down, so 45 degrees rises to the right).
cv::Mat Bar(int half, int orientation) {
  const int size = 2 * half + 1;
  if (orientation == 0) return cv::Mat::ones(1, size, CV_8U);
  if (orientation == 2) return cv::Mat::ones(size, 1, CV_8U);
  cv::Mat bar = cv::Mat::zeros(size, size, CV_8U);
  for (int i = 0; i < size; ++i) bar.at<uint8_t>(i, orientation == 1 ? size - 1 - i : i) = 1;
  return bar;
}

struct Blob {
  int label = 0;
  double intensity = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// The blob's centre as PLUS measures it, on the full-resolution pixels around it: the image
// less the background the reduced top-hats removed (interpolated), opened with PLUS's disc,
// thresholded, and the intensity-weighted centre of the connected part that overlaps the blob.
Eigen::Vector2d FullResolutionCentre(const cv::Mat& image, const cv::Rect& box, int label,
                                     double threshold, const WireDotFinderSetup& setup,
                                     WireDotFinderBuffers* b) {
  const int s = setup.scale, r = setup.full_disc_radius_px;
  const cv::Rect& working = setup.working;
  cv::Rect patch(working.x + (box.x - 1) * s - r, working.y + (box.y - 1) * s - r,
                 (box.width + 2) * s + 2 * r, (box.height + 2) * s + 2 * r);
  patch &= working;
  b->patch.create(patch.height, patch.width, CV_8U);
  const int reduced_width = b->reduced.cols, reduced_height = b->reduced.rows;
  auto background = [&](int lx, int ly) {
    lx = std::clamp(lx, 0, reduced_width - 1);
    ly = std::clamp(ly, 0, reduced_height - 1);
    return static_cast<double>(b->reduced.at<uint8_t>(ly, lx)) - b->response.at<uint8_t>(ly, lx);
  };
  for (int y = 0; y < patch.height; ++y) {
    const uint8_t* row = image.ptr<uint8_t>(patch.y + y);
    uint8_t* out = b->patch.ptr<uint8_t>(y);
    const double fy = (patch.y + y - working.y - 0.5 * (s - 1)) / s;
    const int ly = static_cast<int>(std::floor(fy));
    const double wy = fy - ly;
    for (int x = 0; x < patch.width; ++x) {
      const double fx = (patch.x + x - working.x - 0.5 * (s - 1)) / s;
      const int lx = static_cast<int>(std::floor(fx));
      const double wx = fx - lx;
      const double level =
          (1 - wy) * ((1 - wx) * background(lx, ly) + wx * background(lx + 1, ly)) +
          wy * ((1 - wx) * background(lx, ly + 1) + wx * background(lx + 1, ly + 1));
      out[x] = cv::saturate_cast<uint8_t>(row[patch.x + x] - level);
    }
  }
  cv::morphologyEx(b->patch, b->patch_opened, cv::MORPH_OPEN, setup.full_disc);
  cv::threshold(b->patch_opened, b->patch_mask, std::max(0.0, threshold - 1), 255,
                cv::THRESH_BINARY);
  const int parts = cv::connectedComponents(b->patch_mask, b->patch_labels, 8, CV_32S);
  // The part with the most pixels inside the reduced blob.
  std::vector<int> overlap(parts, 0);
  for (int y = 0; y < patch.height; ++y) {
    const int ly = (patch.y + y - working.y) / s;
    for (int x = 0; x < patch.width; ++x) {
      const int part = b->patch_labels.at<int>(y, x);
      const int lx = (patch.x + x - working.x) / s;
      if (part > 0 && b->labels.at<int>(ly, lx) == label) ++overlap[part];
    }
  }
  const int best =
      static_cast<int>(std::max_element(overlap.begin(), overlap.end()) - overlap.begin());
  double sum = 0, sum_x = 0, sum_y = 0;
  for (int y = 0; y < patch.height; ++y) {
    for (int x = 0; x < patch.width; ++x) {
      if (best == 0 || b->patch_labels.at<int>(y, x) != best) continue;
      const double weight = b->patch_opened.at<uint8_t>(y, x);
      sum += weight;
      sum_x += weight * (patch.x + x);
      sum_y += weight * (patch.y + y);
    }
  }
  return sum > 0 ? Eigen::Vector2d(sum_x / sum, sum_y / sum) : Eigen::Vector2d::Constant(-1);
}

}  // namespace

WireDotFinderSetup WireDotFinderSetup::Make(const PlusSegmentationParameters& p, int width,
                                            int height) {
  WireDotFinderSetup setup;
  setup.width = width;
  setup.height = height;
  const double spacing = p.approximate_spacing_mm_per_pixel;
  const int bar_px =
      static_cast<int>(std::floor(p.morphological_opening_bar_size_mm / spacing + 0.5));
  const int disc_px =
      static_cast<int>(std::floor(p.morphological_opening_circle_radius_mm / spacing + 0.5));
  setup.scale = std::max(1, static_cast<int>(std::floor(disc_px / 1.5)));
  setup.full_disc_radius_px = std::max(1, disc_px);
  setup.full_disc = cv::Mat::zeros(2 * disc_px + 1, 2 * disc_px + 1, CV_8U);
  for (int y = -disc_px; y <= disc_px; ++y) {
    for (int x = -disc_px; x <= disc_px; ++x) {
      if (x * x + y * y <= disc_px * disc_px)
        setup.full_disc.at<uint8_t>(y + disc_px, x + disc_px) = 1;
    }
  }
  setup.bar_half_px =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(bar_px) / setup.scale)));
  setup.threshold_fraction = p.threshold_image_percent / 100;
  setup.max_candidates = p.number_of_maximum_fiducial_point_candidates;
  const cv::Rect image_rect(0, 0, width, height);
  cv::Rect clip = image_rect;
  if (p.clip_rectangle_origin && p.clip_rectangle_size) {
    clip = cv::Rect(p.clip_rectangle_origin->x(), p.clip_rectangle_origin->y(),
                    p.clip_rectangle_size->x(), p.clip_rectangle_size->y()) &
           image_rect;
  }
  setup.search = cv::Rect(clip.x + kBorder_px, clip.y + kBorder_px, clip.width - 2 * kBorder_px,
                          clip.height - 2 * kBorder_px);
  if (clip.empty() || setup.search.width <= 0 || setup.search.height <= 0) {
    throw std::invalid_argument("the clip rectangle leaves nothing of the " +
                                std::to_string(width) + " x " + std::to_string(height) + " image");
  }
  cv::Rect working(clip.x - bar_px, clip.y - bar_px, clip.width + 2 * bar_px,
                   clip.height + 2 * bar_px);
  working &= image_rect;
  working.width -= working.width % setup.scale;
  working.height -= working.height % setup.scale;
  setup.working = working;
  for (int i = 0; i < 4; ++i) setup.bars[i] = Bar(setup.bar_half_px, i);
  // PLUS's disc, sqrt(x^2 + y^2) <= radius, with the radius in reduced pixels (not rounded:
  // a disc that grows with rounding would remove the smallest dots).
  const double radius = static_cast<double>(disc_px) / setup.scale;
  setup.disc_radius_px = std::max(1, static_cast<int>(std::floor(radius)));
  const int r = setup.disc_radius_px;
  setup.disc = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_8U);
  for (int y = -r; y <= r; ++y) {
    for (int x = -r; x <= r; ++x) {
      if (x * x + y * y <= std::max(1.0, radius * radius)) setup.disc.at<uint8_t>(y + r, x + r) = 1;
    }
  }
  return setup;
}

std::vector<DotCandidate> FindDotCandidates(const GrayImage& image, const WireDotFinderSetup& setup,
                                            WireDotFinderBuffers* b) {
  const cv::Mat full = image.AsMat();
  const cv::Mat region = full(setup.working);
  if (setup.scale > 1) {
    cv::resize(region, b->reduced, cv::Size(region.cols / setup.scale, region.rows / setup.scale),
               0, 0, cv::INTER_AREA);
  } else {
    region.copyTo(b->reduced);
  }
  b->reduced.copyTo(b->response);
  // Each top-hat removes what the bar fits in, in turn (PLUS subtracts the openings one after
  // the other, so a structure long in any direction goes).
  for (const cv::Mat& bar : setup.bars) {
    cv::morphologyEx(b->response, b->opened, cv::MORPH_OPEN, bar);
    cv::subtract(b->response, b->opened, b->response);
  }
  cv::morphologyEx(b->response, b->opened, cv::MORPH_OPEN, setup.disc);
  double low = 0, high = 0;
  cv::minMaxLoc(b->opened, &low, &high);
  const double threshold = low + std::floor((high - low) * setup.threshold_fraction + 0.5);
  b->threshold = threshold;
  if (high <= 0) return {};
  // Candidates are kept down to kCandidateThresholdShare of PLUS's threshold: averaging
  // lowers the peaks of the smallest dots more than those of the large ones. Their centres are
  // measured against PLUS's threshold itself (RefineDotCentre).
  const double candidate_threshold = kCandidateThresholdShare * threshold;
  cv::threshold(b->opened, b->scratch, std::max(0.0, candidate_threshold - 1), 255,
                cv::THRESH_BINARY);
  const int count =
      cv::connectedComponentsWithStats(b->scratch, b->labels, b->stats, b->centroids, 8, CV_32S);

  std::vector<Blob> blobs(count);
  for (int y = 0; y < b->labels.rows; ++y) {
    const int* label = b->labels.ptr<int>(y);
    const uint8_t* value = b->opened.ptr<uint8_t>(y);
    for (int x = 0; x < b->labels.cols; ++x) {
      if (label[x] == 0) continue;
      Blob& blob = blobs[label[x]];
      const double weight = value[x] / 255.0;
      blob.intensity += weight;
      blob.position += weight * Eigen::Vector2d(x, y);
    }
  }
  std::vector<Blob> accepted;
  const double s = setup.scale;
  for (int label = 1; label < count; ++label) {
    Blob blob = blobs[label];
    if (blob.intensity <= 0) continue;
    blob.label = label;
    // The centre of a reduced pixel (lx, ly) is full-resolution (s lx + (s - 1) / 2, ...).
    blob.position = blob.position / blob.intensity * s + Eigen::Vector2d::Constant((s - 1) / 2) +
                    Eigen::Vector2d(setup.working.x, setup.working.y);
    const cv::Rect& search = setup.search;
    if (blob.position.x() < search.x || blob.position.y() < search.y ||
        blob.position.x() >= search.x + search.width ||
        blob.position.y() >= search.y + search.height) {
      continue;
    }
    blob.intensity *= s * s;  // in full-resolution pixels, comparable across scales
    accepted.push_back(blob);
  }
  std::sort(accepted.begin(), accepted.end(),
            [](const Blob& a, const Blob& c) { return a.intensity > c.intensity; });
  if (static_cast<int>(accepted.size()) > setup.max_candidates)
    accepted.resize(setup.max_candidates);

  std::vector<DotCandidate> candidates;
  for (const Blob& blob : accepted) {
    DotCandidate candidate;
    candidate.intensity = blob.intensity;
    candidate.position = blob.position;
    candidate.refined = setup.scale == 1;  // the reduced scale is full resolution
    candidate.blob = blob.label;
    candidate.blob_box = cv::Rect(b->stats.at<int>(blob.label, cv::CC_STAT_LEFT),
                                  b->stats.at<int>(blob.label, cv::CC_STAT_TOP),
                                  b->stats.at<int>(blob.label, cv::CC_STAT_WIDTH),
                                  b->stats.at<int>(blob.label, cv::CC_STAT_HEIGHT));
    candidates.push_back(candidate);
  }
  return candidates;
}

void RefineDotCentre(const GrayImage& image, const WireDotFinderSetup& setup,
                     WireDotFinderBuffers* buffers, DotCandidate* candidate) {
  if (candidate->refined) return;
  const Eigen::Vector2d centre = FullResolutionCentre(
      image.AsMat(), candidate->blob_box, candidate->blob, buffers->threshold, setup, buffers);
  if (centre.x() >= 0) candidate->position = centre;
  candidate->refined = true;
}

}  // namespace uscal
