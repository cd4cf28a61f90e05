#include "core/segmentation/line_detection_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace uscal {

double LineEndOffsets::MaxAbs() const { return std::max(std::abs(end1_px), std::abs(end2_px)); }

std::optional<LineEndOffsets> ScoreLineEnds(const LineDetection& detection,
                                            const Eigen::Vector2d& true_a,
                                            const Eigen::Vector2d& true_b) {
  if (!detection.accepted) return std::nullopt;
  const Eigen::Vector2d d = true_b - true_a;
  if (d.x() == 0) return std::nullopt;
  // The true line's v at the u of each detected end: both ends lie on the detected line,
  // so this is the vertical distance the detector's residual (and eq. 8's points) uses.
  const auto true_v = [&](double u) { return true_a.y() + (u - true_a.x()) * d.y() / d.x(); };
  LineEndOffsets offsets;
  offsets.end1_px = detection.end1.y() - true_v(detection.end1.x());
  offsets.end2_px = detection.end2.y() - true_v(detection.end2.x());
  return offsets;
}

std::vector<AngleBin> BinOffsetsByAngle(const std::vector<double>& angles_deg,
                                        const std::vector<double>& offsets_px, double bin_deg) {
  if (angles_deg.size() != offsets_px.size()) throw std::invalid_argument("angles and offsets differ in size");
  if (!(bin_deg > 0)) throw std::invalid_argument("bin width must be > 0");
  std::vector<AngleBin> bins;
  std::vector<double> sums;
  for (size_t i = 0; i < angles_deg.size(); ++i) {
    const size_t bin = static_cast<size_t>(std::max(0.0, std::floor(angles_deg[i] / bin_deg)));
    if (bin >= bins.size()) {
      const size_t old = bins.size();
      bins.resize(bin + 1);
      sums.resize(bin + 1, 0.0);
      for (size_t b = old; b < bins.size(); ++b) {
        bins[b].from_deg = b * bin_deg;
        bins[b].to_deg = (b + 1) * bin_deg;
      }
    }
    ++bins[bin].count;
    sums[bin] += offsets_px[i];
  }
  std::vector<AngleBin> filled;
  for (size_t b = 0; b < bins.size(); ++b) {
    if (bins[b].count == 0) continue;
    bins[b].mean_offset_px = sums[b] / bins[b].count;
    filled.push_back(bins[b]);
  }
  return filled;
}

std::string AngleBinTable(const std::vector<AngleBin>& bins, double mm_per_pixel) {
  std::string table = "| angle (deg) | frames | mean signed offset (px) | (mm) |\n|---|---|---|---|\n";
  for (const AngleBin& bin : bins) {
    char row[128];
    std::snprintf(row, sizeof row, "| %.0f-%.0f | %d | %+.2f | %+.3f |\n", bin.from_deg, bin.to_deg,
                  bin.count, bin.mean_offset_px, bin.mean_offset_px * mm_per_pixel);
    table += row;
  }
  return table;
}

}  // namespace uscal
