#include "core/segmentation/line_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/fixed_angles.h"
#include "core/segmentation/pair_line_search.h"

namespace uscal {

LineDetector::LineDetector(LineDetectorOptions options, int width, int height)
    : options_(std::move(options)),
      width_(width),
      height_(height),
      edge_finder_(options_.sigma, static_cast<float>(options_.threshold)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("line detector options: " + why);
  // n columns at regular intervals: the centres of n equal slices of the ROI's width,
  // rounded to the nearest pixel column (only whole columns are sampled).
  const double left = options_.roi.min_corner().x(), right = options_.roi.max_corner().x();
  const int n = options_.num_scan_lines;
  for (int i = 0; i < n; ++i) {
    ScanLine scan_line;
    scan_line.x = static_cast<int>(std::lround(left + (i + 0.5) * (right - left) / n));
    if (scan_line.x < 0 || scan_line.x >= width_) continue;
    for (ColumnSpan span : options_.roi.ColumnSpans(scan_line.x)) {
      span.top = std::max(span.top, -0.5);
      span.bottom = std::min(span.bottom, height_ - 0.5);
      const int first_row = static_cast<int>(std::ceil(span.top));
      const int last_row = static_cast<int>(std::floor(span.bottom));
      if (last_row < first_row) continue;
      scan_line.spans.push_back(span);
      scan_line.runs.push_back({first_row, last_row - first_row + 1});
    }
    scan_lines_.push_back(std::move(scan_line));
  }
}

int LineDetector::MaximumConsensus(const ImageLine& line) const {
  // A scan line can give a consensus point when the line passes within d of its span (the
  // edge point lies in the span and at most d above or below the line), so m is never
  // smaller than the consensus, as "maximum consensus" demands.
  const double d = options_.distance;
  int m = 0;
  for (const ScanLine& scan_line : scan_lines_) {
    const double v = line.VAt(scan_line.x);
    m += std::any_of(scan_line.spans.begin(), scan_line.spans.end(), [v, d](const ColumnSpan& span) {
      return v >= span.top - d && v <= span.bottom + d;
    });
  }
  return m;
}

void LineDetector::FindEdge(const GrayImage& image, const ScanLine& scan_line,
                            std::vector<float>* scratch, ScanLineResult* result) const {
  for (const RowRun& run : scan_line.runs) {
    const ScanLineEdge edge =
        edge_finder_.Find(image.row(run.first_row) + scan_line.x, image.width(), run.rows, scratch);
    if (!edge.found) continue;
    if (!result->has_edge || edge.above_threshold || edge.strength > result->strength) {
      result->has_edge = true;
      result->edge_y = run.first_row + edge.y;
      result->strength = edge.strength;
      result->above_threshold = edge.above_threshold;
    }
    if (edge.above_threshold) return;  // the first strong edge from the top
  }
}

LineDetection LineDetector::Detect(const GrayImage& image) const {
  LineDetection detection;
  detection.scan_lines.resize(scan_lines_.size());
  for (size_t i = 0; i < scan_lines_.size(); ++i) {
    detection.scan_lines[i].x = scan_lines_[i].x;
    detection.scan_lines[i].spans = scan_lines_[i].spans;
  }
  if (image.empty() || image.width() != width_ || image.height() != height_) {
    detection.reason = kReasonNoImage;
    return detection;
  }

  std::vector<float> scratch;
  std::vector<Eigen::Vector2d> edges;
  std::vector<int> edge_scan_line;
  for (size_t i = 0; i < scan_lines_.size(); ++i) {
    ScanLineResult& result = detection.scan_lines[i];
    FindEdge(image, scan_lines_[i], &scratch, &result);
    if (!result.has_edge) continue;
    edges.emplace_back(result.x, result.edge_y);
    edge_scan_line.push_back(static_cast<int>(i));
  }
  detection.num_edges = static_cast<int>(edges.size());
  if (edges.size() < 2) {
    detection.reason = kReasonNoEdges;
    return detection;
  }

  // Every pair, as the paper does (exhaustive, stopping once a line holds every point).
  const PairLineConsensus ransac = BestLineThroughPairs(edges, options_.distance);
  // No line only if all edge points shared one column (the columns are distinct); a default
  // line must never reach the acceptance test.
  if (!ransac.found) {
    detection.reason = kReasonNoEdges;
    return detection;
  }
  detection.consensus = ransac.consensus;
  detection.m = MaximumConsensus(ransac.line);
  std::vector<Eigen::Vector2d> consensus_set;
  for (size_t j = 0; j < edges.size(); ++j) {
    if (!ransac.inlier_mask[j]) continue;
    detection.scan_lines[edge_scan_line[j]].inlier = true;
    consensus_set.push_back(edges[j]);
  }

  detection.accepted = detection.consensus >= options_.fraction * detection.m;
  if (detection.accepted) {
    detection.line = LineEstimator::FitLeastSquares(consensus_set).front();
  } else {
    detection.reason = kReasonLowConsensus;
    detection.line = ransac.line;
  }
  const auto ends = options_.roi.LineEnds(detection.line.origin, detection.line.direction);
  if (!ends) {
    detection.accepted = false;
    detection.reason = kReasonOutsideRoi;
    return detection;
  }
  detection.has_line = true;
  detection.end1 = ends->first;
  detection.end2 = ends->second;
  const Eigen::Vector2d& d = detection.line.direction;
  detection.tilt_deg = Degrees(std::atan2(std::abs(d.y()), std::abs(d.x())));
  // Checked last, so a steep line is still drawn with its ends for the user to see.
  if (detection.accepted && detection.tilt_deg > options_.max_tilt_deg) {
    detection.accepted = false;
    detection.reason = kReasonTooSteep;
  }
  return detection;
}

}  // namespace uscal
