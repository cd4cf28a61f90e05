#include "ui/gray_image_renderer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace uscal::ui {

namespace {

// The source pixels [first, last) covered by each screen pixel of one axis: screen pixel s
// spans [s, s + 1), image pixel i spans offset + scale * (i -+ 0.5). At least one pixel each.
struct Spans {
  std::vector<int> first, last;
};

Spans SpansFor(int screen_begin, int screen_end, double scale, double offset, int size) {
  Spans spans;
  const int n = screen_end - screen_begin;
  spans.first.resize(n);
  spans.last.resize(n);
  for (int s = 0; s < n; ++s) {
    const double lo = (screen_begin + s - offset) / scale + 0.5;
    const double hi = (screen_begin + s + 1 - offset) / scale + 0.5;
    int first = static_cast<int>(std::floor(lo + 1e-9));
    int last = static_cast<int>(std::ceil(hi - 1e-9));
    if (scale >= 1) {  // enlarging: the one pixel under the screen pixel's centre
      first = static_cast<int>(std::floor((lo + hi) / 2));
      last = first + 1;
    }
    first = std::clamp(first, 0, size - 1);
    last = std::clamp(last, first + 1, size);
    spans.first[s] = first;
    spans.last[s] = last;
  }
  return spans;
}

}  // namespace

QRect RenderGrayImage(const GrayImage& image, const GreyTable& table, double scale,
                      double offset_x, double offset_y, const QRect& target, QImage* out) {
  if (image.empty() || !(scale > 0)) return {};
  // Where the image lies on screen, in whole screen pixels, within the target.
  const QRectF footprint(offset_x - scale / 2, offset_y - scale / 2, scale * image.width(),
                         scale * image.height());
  const QRect covered = footprint.toAlignedRect().intersected(target);
  if (covered.isEmpty()) return {};
  if (out->size() != covered.size() || out->format() != QImage::Format_RGB32) {
    *out = QImage(covered.size(), QImage::Format_RGB32);
  }
  const Spans columns = SpansFor(covered.left(), covered.right() + 1, scale, offset_x,
                                 image.width());
  const Spans rows = SpansFor(covered.top(), covered.bottom() + 1, scale, offset_y,
                              image.height());
  // The source columns the target reads, summed down each screen row's source rows (one
  // contiguous pass per source row), then across each screen pixel's columns.
  const int u_begin = columns.first.front(), u_end = columns.last.back();
  std::vector<unsigned> column_sums(u_end - u_begin);
  for (int y = 0; y < covered.height(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(out->scanLine(y));
    const int v0 = rows.first[y], v1 = rows.last[y];
    if (v1 - v0 == 1 && scale >= 1) {
      const uint8_t* source = image.row(v0);
      for (int x = 0; x < covered.width(); ++x) line[x] = table[source[columns.first[x]]];
      continue;
    }
    std::fill(column_sums.begin(), column_sums.end(), 0u);
    for (int v = v0; v < v1; ++v) {
      const uint8_t* source = image.row(v) + u_begin;
      for (size_t u = 0; u < column_sums.size(); ++u) column_sums[u] += source[u];
    }
    for (int x = 0; x < covered.width(); ++x) {
      unsigned sum = 0;
      for (int u = columns.first[x]; u < columns.last[x]; ++u) sum += column_sums[u - u_begin];
      const unsigned count =
          static_cast<unsigned>((v1 - v0) * (columns.last[x] - columns.first[x]));
      line[x] = table[(sum + count / 2) / count];
    }
  }
  return covered;
}

}  // namespace uscal::ui
