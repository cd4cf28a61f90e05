#include "core/segmentation/point_target_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace uscal {
namespace {

// Median and robust standard deviation (1.4826 MAD) of `values`, which it reorders.
std::pair<double, double> RobustLocationScale(std::vector<float>* values) {
  if (values->empty()) return {0, 0};
  auto middle = values->begin() + values->size() / 2;
  std::nth_element(values->begin(), middle, values->end());
  const double median = *middle;
  double sum = 0;
  for (float& v : *values) sum += v = static_cast<float>(std::abs(v - median));
  std::nth_element(values->begin(), middle, values->end());
  // A mostly black ROI (a real scanner's water shows as 0, e.g. PLUS's N-wire recording)
  // has a median absolute deviation of 0 although its speckle varies: fall back to the mean
  // absolute deviation (times 1.2533, the same sigma for Gaussian data), zero only when the
  // whole ROI is flat.
  const double mad = *middle;
  return {median, mad > 0 ? 1.4826 * mad : 1.2533 * sum / values->size()};
}

// Offset of a parabola's vertex through (-1, a), (0, b), (1, c), b the largest.
double ParabolaPeak(double a, double b, double c) {
  const double curvature = a - 2 * b + c;
  return curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
}

// The middle of the run of `row` around `peak` that stays at least half way between the
// peak's value and `background`, its ends interpolated to a fraction of a pixel.
double HalfMaximumCentre(const float* row, int width, int peak, float background) {
  const float level = 0.5f * (row[peak] + background);
  const auto end = [&](int step) {
    int c = peak;
    while (c + step >= 0 && c + step < width && row[c + step] >= level) c += step;
    if (c + step < 0 || c + step >= width) return static_cast<double>(c);
    // row[c] >= level > row[c + step]: where the straight line between them crosses it.
    return c + step * static_cast<double>(row[c] - level) / (row[c] - row[c + step]);
  };
  return 0.5 * (end(-1) + end(+1));
}

}  // namespace

bool PointTargetDetectorOptions::IsValid(std::string* why) const {
  if (!(sigma >= 0.5 && sigma <= 30)) return *why = "sigma must be in [0.5, 30] pixels", false;
  if (!(min_score > 0)) return *why = "min_score must be > 0", false;
  if (!(min_roundness >= 0 && min_roundness <= 1)) return *why = "min_roundness must be in [0, 1]", false;
  if (!(min_separation >= 1)) return *why = "min_separation must be >= 1 pixel", false;
  if (!(tail_reach >= 0)) return *why = "tail_reach must be >= 0", false;
  if (!(edge_sigma >= 0.5 && edge_sigma <= 10)) return *why = "edge_sigma must be in [0.5, 10] pixels", false;
  if (!(dot_edge_reach >= 1 && dot_edge_reach <= 100)) return *why = "dot_edge_reach must be in [1, 100] pixels", false;
  if (!(cross_edge_reach >= 1 && cross_edge_reach <= 100)) return *why = "cross_edge_reach must be in [1, 100] pixels", false;
  if (max_candidates < 1) return *why = "max_candidates must be >= 1", false;
  return true;
}

namespace {
const PointTargetDetectorOptions& Validated(const PointTargetDetectorOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("point target options: " + why);
  return options;
}
}  // namespace

PointTargetDetector::PointTargetDetector(PointTargetDetectorOptions options)
    : options_(Validated(options)),
      // No threshold: the largest local maximum of s' in the window, the steepest rise.
      edge_finder_(options_.edge_sigma, std::numeric_limits<float>::infinity()) {}

double PointTargetDetector::LeadingEdge(const GrayImage& image, double u, int peak_row, double reach) const {
  const int column = std::clamp(static_cast<int>(std::lround(u)), 0, image.width() - 1);
  const int first = std::max(0, peak_row - static_cast<int>(std::ceil(reach)));
  const int last = std::min(image.height() - 1, peak_row + 1);  // the peak itself is a candidate
  std::vector<float> scratch;
  const ScanLineEdge edge = edge_finder_.Find(image.row(first) + column, image.width(), last - first + 1, &scratch);
  // A bright blob always rises above its peak; a column with no rise keeps the peak.
  return edge.found ? first + edge.y : peak_row;
}

std::vector<PointTargetCandidate> PointTargetDetector::Detect(const GrayImage& image,
                                                              const RegionOfInterest& roi) const {
  if (image.empty()) return {};
  // The ROI's bounding box in the image, with a margin so the filters see real pixels.
  const int margin = static_cast<int>(std::ceil(3 * options_.sigma)) + 2;
  const int left = std::max(0, static_cast<int>(std::ceil(roi.min_corner().x())) - margin);
  const int top = std::max(0, static_cast<int>(std::ceil(roi.min_corner().y())) - margin);
  const int right = std::min(image.width() - 1, static_cast<int>(std::floor(roi.max_corner().x())) + margin);
  const int bottom = std::min(image.height() - 1, static_cast<int>(std::floor(roi.max_corner().y())) + margin);
  if (right - left < 2 || bottom - top < 2) return {};
  const cv::Rect box(left, top, right - left + 1, bottom - top + 1);

  cv::Mat smooth;
  image.AsMat()(box).convertTo(smooth, CV_32F);
  cv::GaussianBlur(smooth, smooth, cv::Size(0, 0), options_.sigma);
  cv::Mat dxx, dyy, dxy;
  cv::Sobel(smooth, dxx, CV_32F, 2, 0, 3);
  cv::Sobel(smooth, dyy, CV_32F, 0, 2, 3);
  cv::Sobel(smooth, dxy, CV_32F, 1, 1, 3);
  // Principal curvatures lambda_1 <= lambda_2 of the smoothed image. det H = lambda_1 *
  // lambda_2 over the whole ROI (mostly speckle) sets the noise scale; the response keeps it
  // where both curvatures say "bright" (lambda_2 < 0) and the weaker is at least
  // min_roundness of the stronger, which a ridge's is not.
  cv::Mat half_trace = 0.5 * (dxx + dyy);
  cv::Mat half_difference = 0.5 * (dxx - dyy);
  cv::Mat root;
  cv::sqrt(half_difference.mul(half_difference) + dxy.mul(dxy), root);
  const cv::Mat strong = half_trace - root, weak = half_trace + root;
  cv::Mat response = cv::Mat::zeros(box.size(), CV_32F);
  cv::Mat inside = cv::Mat::zeros(box.size(), CV_8U);
  std::vector<float> roi_values;
  const float roundness = static_cast<float>(options_.min_roundness);
  for (int c = 0; c < box.width; ++c) {
    for (const ColumnSpan& span : roi.ColumnSpans(left + c)) {
      const int r0 = std::max(0, static_cast<int>(std::ceil(span.top)) - top);
      const int r1 = std::min(box.height - 1, static_cast<int>(std::floor(span.bottom)) - top);
      for (int r = r0; r <= r1; ++r) {
        inside.at<uint8_t>(r, c) = 1;
        const float l1 = strong.at<float>(r, c), l2 = weak.at<float>(r, c);
        roi_values.push_back(l1 * l2);
        if (l2 < 0 && l2 <= roundness * l1) response.at<float>(r, c) = l1 * l2;
      }
    }
  }
  const auto [median, spread] = RobustLocationScale(&roi_values);
  if (!(spread > 0)) return {};  // a flat ROI: nothing stands out

  // The smoothed image's typical level (water and speckle), for the half-maximum runs.
  std::vector<float> levels(smooth.begin<float>(), smooth.end<float>());
  std::nth_element(levels.begin(), levels.begin() + levels.size() / 2, levels.end());
  const float background = levels[levels.size() / 2];

  // Local maxima over a disc of min_separation.
  const int radius = static_cast<int>(std::ceil(options_.min_separation));
  cv::Mat dilated;
  cv::dilate(response, dilated,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  struct Peak {
    int c, r;
    float value;
  };
  std::vector<Peak> peaks;
  for (int r = 1; r + 1 < box.height; ++r) {
    for (int c = 1; c + 1 < box.width; ++c) {
      const float value = response.at<float>(r, c);
      if (!inside.at<uint8_t>(r, c) || value <= 0 || value < dilated.at<float>(r, c)) continue;
      if ((value - median) / spread < options_.min_score) continue;
      peaks.push_back({c, r, value});
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.value != b.value ? a.value > b.value : (a.r != b.r ? a.r < b.r : a.c < b.c);
  });

  std::vector<PointTargetCandidate> candidates;
  std::vector<Peak> kept;
  for (const Peak& peak : peaks) {
    if (static_cast<int>(candidates.size()) >= options_.max_candidates) break;
    const bool shadowed = std::any_of(kept.begin(), kept.end(), [&](const Peak& brighter) {
      const int du = std::abs(peak.c - brighter.c), dv = peak.r - brighter.r;
      const bool same = du * du + dv * dv < options_.min_separation * options_.min_separation;
      const bool tail = du <= options_.min_separation && dv > 0 && dv <= options_.tail_reach;
      return same || tail;
    });
    if (shadowed) continue;
    kept.push_back(peak);

    PointTargetCandidate candidate;
    const bool cross = options_.shape == PointTargetDetectorOptions::Shape::kCross;
    candidate.u = left + (cross ? peak.c + ParabolaPeak(response.at<float>(peak.r, peak.c - 1), peak.value,
                                                         response.at<float>(peak.r, peak.c + 1))
                                : HalfMaximumCentre(smooth.ptr<float>(peak.r), box.width, peak.c, background));
    candidate.v = LeadingEdge(image, candidate.u, top + peak.r,
                              cross ? options_.cross_edge_reach : options_.dot_edge_reach);
    candidate.score = (peak.value - median) / spread;
    candidate.confidence = candidate.score / (candidate.score + options_.min_score);
    candidates.push_back(candidate);
  }
  return candidates;
}

}  // namespace uscal
