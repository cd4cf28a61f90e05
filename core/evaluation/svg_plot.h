#pragma once
// Inline SVG plots for the printable reports (no scripts, no external files): a histogram,
// a value-per-observation chart, and two maps over the image plane. Each returns one
// <svg> element sized in CSS pixels; axes have "nice" ticks (1, 2, 5 x 10^k).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "core/evaluation/calibration_difference.h"
#include "core/evaluation/sample_statistics.h"

namespace uscal {

struct PlotLabels {
  std::string x_axis;  // e.g. "residual (mm)"
  std::string y_axis;  // e.g. "observations"
};

// Bars of the histogram's counts; `marker` (e.g. the mean) as a dashed vertical line when
// it is finite.
std::string SvgHistogram(const Histogram& histogram, const PlotLabels& labels,
                         double marker = std::numeric_limits<double>::quiet_NaN(),
                         const std::string& marker_label = "");

// One dot per observation at (x[i], y[i]); flagged[i] != 0 are drawn as red crosses
// (rejected outliers). `flagged` may be empty.
std::string SvgScatter(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<char>& flagged, const PlotLabels& labels);

// Values at image points (u, v), drawn inside the image's outline (u right, v down, as the
// B-scan is seen), coloured from low (dark blue) to high (yellow) with a colour bar.
std::string SvgImagePointMap(int width, int height, const std::vector<Eigen::Vector2d>& uv,
                             const std::vector<double>& values, const std::string& unit);

// A regular grid of values over the image (ImageErrorMap), as coloured cells.
std::string SvgImageGridMap(const ImageErrorMap& map, const std::string& unit);

// Tick positions covering [lo, hi] at a 1-2-5 step, about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

}  // namespace uscal
