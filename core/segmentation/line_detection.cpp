#include "core/segmentation/line_detection.h"

#include <cstdio>
#include <sstream>

namespace uscal {
namespace {

std::string PointText(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f)", p.x(), p.y());
  return text;
}

}  // namespace

std::string LineDetection::BriefReport() const {
  std::ostringstream out;
  out << (accepted ? "accepted" : "rejected (" + reason + ")") << ": " << num_edges
      << " edge points, consensus " << consensus << " of m " << m;
  if (has_line) {
    char tilt[32];
    std::snprintf(tilt, sizeof(tilt), ", tilt %.1f deg", tilt_deg);
    out << ", ends " << PointText(end1) << " " << PointText(end2) << tilt;
  }
  return out.str();
}

std::string LineDetection::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  for (const ScanLineResult& s : scan_lines) {
    out << "  x " << s.x << ":";
    if (s.spans.empty()) out << " outside the ROI";
    for (const ColumnSpan& span : s.spans) {
      char text[64];
      std::snprintf(text, sizeof(text), " span [%.1f, %.1f]", span.top, span.bottom);
      out << text;
    }
    if (s.has_edge) {
      char text[96];
      std::snprintf(text, sizeof(text), ", edge at %.2f (s' %.1f%s)%s", s.edge_y, s.strength,
                    s.above_threshold ? "" : ", below T", s.inlier ? ", inlier" : "");
      out << text;
    } else if (!s.spans.empty()) {
      out << ", no edge";
    }
    out << "\n";
  }
  return out.str();
}

LineRecord LineDetection::ToLineRecord(int frame) const {
  LineRecord record;
  record.frame = frame;
  record.accepted = accepted;
  record.has_line = has_line;
  if (has_line) {
    record.x1 = end1.x();
    record.y1 = end1.y();
    record.x2 = end2.x();
    record.y2 = end2.y();
  }
  record.consensus = consensus;
  record.m = m;
  record.reason = reason;
  return record;
}

}  // namespace uscal
