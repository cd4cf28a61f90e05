#include "core/evaluation/svg_plot.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/evaluation/html_text.h"

namespace uscal {
namespace {

constexpr double kWidth = 560, kHeight = 230;
constexpr double kLeft = 60, kRight = 16, kTop = 12, kBottom = 44;

std::string TickText(double value, double step) {
  if (std::abs(value) < step * 1e-6) value = 0;  // no "-0"
  // Counts of millions of image points: "5M", "250k", so the labels fit the margin.
  for (const auto& [scale, suffix] : {std::pair{1e6, "M"}, std::pair{1e3, "k"}}) {
    if (step >= scale / 10 && std::abs(value) >= scale * 0.1 && step >= 1000) {
      const int decimals =
          std::clamp(static_cast<int>(-std::floor(std::log10(step / scale) + 1e-9)), 0, 3);
      return FormatText("%.*f%s", decimals, value / scale, suffix);
    }
  }
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
  return FormatText("%.*f", decimals, value);
}

// A rectangle of data coordinates mapped onto the plot area, with its axes.
class PlotFrame {
 public:
  PlotFrame(double x_lo, double x_hi, double y_lo, double y_hi)
      : x_ticks_(NiceTicks(x_lo, x_hi)), y_ticks_(NiceTicks(y_lo, y_hi)) {
    x_lo_ = std::min(x_lo, x_ticks_.front());
    x_hi_ = std::max(x_hi, x_ticks_.back());
    y_lo_ = std::min(y_lo, y_ticks_.front());
    y_hi_ = std::max(y_hi, y_ticks_.back());
  }
  double X(double x) const {
    return kLeft + (x - x_lo_) / (x_hi_ - x_lo_) * (kWidth - kLeft - kRight);
  }
  double Y(double y) const {
    return kHeight - kBottom - (y - y_lo_) / (y_hi_ - y_lo_) * (kHeight - kTop - kBottom);
  }
  std::string Axes(const PlotLabels& labels) const {
    std::string svg;
    const double x_step = x_ticks_.size() > 1 ? x_ticks_[1] - x_ticks_[0] : 1;
    const double y_step = y_ticks_.size() > 1 ? y_ticks_[1] - y_ticks_[0] : 1;
    for (const double t : y_ticks_) {
      svg += FormatText("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>",
                        X(x_lo_), Y(t), X(x_hi_), Y(t));
      svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">%s</text>",
                        kLeft - 5, Y(t) + 3.5, TickText(t, y_step).c_str());
    }
    for (const double t : x_ticks_) {
      svg += FormatText("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>",
                        X(t), Y(y_lo_), X(t), Y(y_lo_) + 4);
      svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"middle\">%s</text>",
                        X(t), Y(y_lo_) + 15, TickText(t, x_step).c_str());
    }
    svg += FormatText("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
                      "stroke=\"#333\"/>",
                      X(x_lo_), Y(y_hi_), X(x_hi_) - X(x_lo_), Y(y_lo_) - Y(y_hi_));
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">%s</text>",
                      (X(x_lo_) + X(x_hi_)) / 2, kHeight - 8, HtmlEscape(labels.x_axis).c_str());
    svg += FormatText("<text x=\"14\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\" "
                      "transform=\"rotate(-90 14 %.1f)\">%s</text>",
                      (Y(y_lo_) + Y(y_hi_)) / 2, (Y(y_lo_) + Y(y_hi_)) / 2,
                      HtmlEscape(labels.y_axis).c_str());
    return svg;
  }

 private:
  std::vector<double> x_ticks_, y_ticks_;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
};

std::string SvgOpen(double width, double height) {
  return FormatText("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                    "viewBox=\"0 0 %.0f %.0f\">",
                    width, height, width, height);
}

// A perceptually ordered ramp (close to matplotlib's viridis), t in [0, 1].
std::string RampColour(double t) {
  static const std::array<std::array<double, 3>, 5> kStops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kStops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(i);
  int rgb[3];
  for (int k = 0; k < 3; ++k) {
    rgb[k] = static_cast<int>(std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  }
  return FormatText("#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
}

// The image outline scaled to fit a box of at most 400 x 300, and a colour bar beside it.
struct ImageBox {
  double scale, left = 40, top = 22, width, height;
  ImageBox(int image_width, int image_height)
      : scale(std::min(400.0 / std::max(image_width, 1), 300.0 / std::max(image_height, 1))),
        width(scale * image_width),
        height(scale * image_height) {}
  double X(double u) const { return left + scale * (u + 0.5); }
  double Y(double v) const { return top + scale * (v + 0.5); }
  double SvgWidth() const { return left + width + 110; }
  double SvgHeight() const { return top + height + 24; }

  std::string Frame(int image_width, int image_height) const {
    std::string svg = FormatText(
        "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#f4f4f4\" "
        "stroke=\"#333\"/>",
        left, top, width, height);
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">u = 0</text>", left,
                      top + height + 14);
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">u = %d</text>",
                      left + width, top + height + 14, image_width - 1);
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">v = 0</text>",
                      left - 4, top + 9);
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">%d</text>",
                      left - 4, top + height, image_height - 1);
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" text-anchor=\"middle\">"
                      "probe face (v = 0)</text>",
                      left + width / 2, top - 6);
    return svg;
  }

  std::string ColourBar(double lo, double hi, const std::string& unit) const {
    const double x = left + width + 22;
    std::string svg;
    const int steps = 32;
    for (int i = 0; i < steps; ++i) {
      const double y = top + height * (1.0 - static_cast<double>(i + 1) / steps);
      svg += FormatText("<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"%.2f\" fill=\"%s\"/>", x,
                        y, height / steps + 0.3, RampColour((i + 0.5) / steps).c_str());
    }
    svg += FormatText("<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"%.1f\" fill=\"none\" "
                      "stroke=\"#333\"/>",
                      x, top, height);
    const double step = std::max((hi - lo) / 4, 1e-9);
    for (int i = 0; i <= 4; ++i) {
      const double value = lo + (hi - lo) * i / 4;
      svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">%s</text>", x + 18,
                        top + height * (1.0 - i / 4.0) + 3.5, TickText(value, step / 10).c_str());
    }
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">%s</text>", x,
                      top + height + 14, HtmlEscape(unit).c_str());
    return svg;
  }
};

std::pair<double, double> Range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {0, 1};
  if (hi - lo < 1e-12) return {lo - 0.5, hi + 0.5};
  return {lo, hi};
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0, 1};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::floor(lo / step) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(t);
  }
  if (ticks.back() < hi - step * 1e-9) ticks.push_back(ticks.back() + step);
  return ticks;
}

std::string SvgHistogram(const Histogram& histogram, const PlotLabels& labels, double marker,
                         const std::string& marker_label) {
  int64_t highest = 1;
  for (const int64_t c : histogram.counts) highest = std::max(highest, c);
  const PlotFrame frame(histogram.lo, histogram.hi(), 0, static_cast<double>(highest));
  std::string svg = SvgOpen(kWidth, kHeight) + frame.Axes(labels);
  for (size_t i = 0; i < histogram.counts.size(); ++i) {
    if (histogram.counts[i] == 0) continue;
    const double x0 = frame.X(histogram.lo + histogram.bin_width * static_cast<double>(i));
    const double x1 = frame.X(histogram.lo + histogram.bin_width * static_cast<double>(i + 1));
    const double y = frame.Y(static_cast<double>(histogram.counts[i]));
    svg += FormatText("<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#4a78b5\" "
                      "stroke=\"#fff\" stroke-width=\"0.5\"/>",
                      x0, y, std::max(x1 - x0, 0.5), frame.Y(0) - y);
  }
  if (std::isfinite(marker)) {
    svg += FormatText("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#b03a2e\" "
                      "stroke-dasharray=\"4 3\" stroke-width=\"1.5\"/>",
                      frame.X(marker), frame.Y(static_cast<double>(highest)), frame.X(marker),
                      frame.Y(0));
    svg += FormatText("<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#b03a2e\">%s</text>",
                      frame.X(marker) + 4, kTop + 12, HtmlEscape(marker_label).c_str());
  }
  return svg + "</svg>";
}

std::string SvgScatter(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<char>& flagged, const PlotLabels& labels) {
  const auto [x_lo, x_hi] = Range(x);
  auto [y_lo, y_hi] = Range(y);
  y_lo = std::min(y_lo, 0.0);
  const PlotFrame frame(x_lo, x_hi, y_lo, y_hi);
  std::string svg = SvgOpen(kWidth, kHeight) + frame.Axes(labels);
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    const double px = frame.X(x[i]), py = frame.Y(y[i]);
    if (i < flagged.size() && flagged[i]) {
      svg += FormatText("<path d=\"M%.1f %.1fl6 6m0 -6l-6 6\" stroke=\"#b03a2e\" "
                        "stroke-width=\"1.5\"/>",
                        px - 3, py - 3);
    } else {
      svg += FormatText("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.3\" fill=\"#4a78b5\"/>", px, py);
    }
  }
  return svg + "</svg>";
}

std::string SvgImagePointMap(int width, int height, const std::vector<Eigen::Vector2d>& uv,
                             const std::vector<double>& values, const std::string& unit) {
  const ImageBox box(width, height);
  const auto [lo, hi] = Range(values);
  std::string svg = SvgOpen(box.SvgWidth(), box.SvgHeight()) + box.Frame(width, height);
  for (size_t i = 0; i < uv.size() && i < values.size(); ++i) {
    svg += FormatText("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\" stroke=\"#222\" "
                      "stroke-width=\"0.4\"/>",
                      box.X(uv[i].x()), box.Y(uv[i].y()),
                      RampColour((values[i] - lo) / (hi - lo)).c_str());
  }
  return svg + box.ColourBar(lo, hi, unit) + "</svg>";
}

std::string SvgImageGridMap(const ImageErrorMap& map, const std::string& unit) {
  const ImageBox box(map.width, map.height);
  const auto [lo, hi] = Range(map.values);
  std::string svg = SvgOpen(box.SvgWidth(), box.SvgHeight()) + box.Frame(map.width, map.height);
  if (map.columns >= 2 && map.rows >= 2) {
    // Node (r, c) sits at u = c (W - 1) / (C - 1); its cell spans half a spacing each side,
    // clipped to the image.
    const double du = (map.width - 1.0) / (map.columns - 1);
    const double dv = (map.height - 1.0) / (map.rows - 1);
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.columns; ++c) {
        const double u0 = std::max(-0.5, (c - 0.5) * du), u1 = std::min(map.width - 0.5, (c + 0.5) * du);
        const double v0 = std::max(-0.5, (r - 0.5) * dv), v1 = std::min(map.height - 0.5, (r + 0.5) * dv);
        svg += FormatText("<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>",
                          box.X(u0), box.Y(v0), box.scale * (u1 - u0) + 0.2,
                          box.scale * (v1 - v0) + 0.2,
                          RampColour((map.at(r, c) - lo) / (hi - lo)).c_str());
      }
    }
  }
  return svg + box.ColourBar(lo, hi, unit) + "</svg>";
}

}  // namespace uscal
