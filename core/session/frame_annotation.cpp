#include "core/session/frame_annotation.h"

#include <algorithm>

namespace uscal {

const AnnotatedPoint* FrameAnnotation::Find(const std::string& label) const {
  for (const AnnotatedPoint& point : points) {
    if (point.label == label) return &point;
  }
  return nullptr;
}

void FrameAnnotation::Place(const AnnotatedPoint& point) {
  skipped = false;
  for (AnnotatedPoint& existing : points) {
    if (existing.label == point.label) {
      existing = point;
      return;
    }
  }
  points.push_back(point);
}

bool FrameAnnotation::operator==(const FrameAnnotation& other) const {
  if (skipped != other.skipped || points.size() != other.points.size()) return false;
  for (size_t i = 0; i < points.size(); ++i) {
    const AnnotatedPoint& a = points[i];
    const AnnotatedPoint& b = other.points[i];
    if (a.label != b.label || a.u != b.u || a.v != b.v || a.from_suggestion != b.from_suggestion) {
      return false;
    }
  }
  return true;
}

FrameStatus StatusOf(const FrameAnnotations& annotations, int frame) {
  const auto it = annotations.find(frame);
  if (it == annotations.end() || it->second.empty()) return FrameStatus::kLeft;
  return it->second.skipped ? FrameStatus::kSkipped : FrameStatus::kAnnotated;
}

std::string AnnotationProgress::Text() const {
  return std::to_string(annotated) + " annotated, " + std::to_string(skipped) + " skipped, " +
         std::to_string(left) + " left (" + std::to_string(points) + " points)";
}

AnnotationProgress ProgressOf(const FrameAnnotations& annotations, int frame_count) {
  AnnotationProgress progress;
  for (const auto& [frame, annotation] : annotations) {
    if (frame < 0 || frame >= frame_count || annotation.empty()) continue;
    if (annotation.skipped) {
      ++progress.skipped;
    } else {
      ++progress.annotated;
      progress.points += static_cast<int>(annotation.points.size());
    }
  }
  progress.left = std::max(0, frame_count - progress.annotated - progress.skipped);
  return progress;
}

std::optional<int> NextUnannotatedFrame(const FrameAnnotations& annotations, int frame_count,
                                        int frame) {
  for (int step = 1; step <= frame_count; ++step) {
    const int candidate = ((frame + step) % frame_count + frame_count) % frame_count;
    if (StatusOf(annotations, candidate) == FrameStatus::kLeft) return candidate;
  }
  return std::nullopt;
}

std::string WireOfFrame(const WireRanges& ranges, int frame) {
  auto it = ranges.upper_bound(frame);
  if (it == ranges.begin()) return "";
  return std::prev(it)->second;
}

}  // namespace uscal
