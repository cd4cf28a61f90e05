#pragma once
// What the user clicked on each frame of a point-target scan (issue 8): the cross centre of
// a cross-wire phantom, a wire's dot (three-wire, N-wire) or the pointer tip, in pixels at
// sub-pixel precision; or "skipped" (no target visible); or nothing yet. Prager 1998 located
// the crosses by hand; these records are what the session file keeps of that work.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace uscal {

struct AnnotatedPoint {
  std::string label;  // the wire's name for wire phantoms; empty for a cross or a tip
  double u = 0, v = 0;  // pixels, origin at the top-left pixel centre (TrackedPoint's)
  // Found automatically, not clicked: the point-target detector's suggestion accepted, or a
  // dot of the N-wire segmentation not edited yet.
  bool from_suggestion = false;
};

struct FrameAnnotation {
  bool skipped = false;
  std::vector<AnnotatedPoint> points;  // at most one per label

  bool empty() const { return !skipped && points.empty(); }
  // nullptr when the frame has no point with `label`.
  const AnnotatedPoint* Find(const std::string& label) const;
  // Places (or moves) the point of its label; the frame is no longer skipped.
  void Place(const AnnotatedPoint& point);
  bool operator==(const FrameAnnotation& other) const;
  bool operator!=(const FrameAnnotation& other) const { return !(*this == other); }
};

// By frame index; frames without an entry have nothing yet.
using FrameAnnotations = std::map<int, FrameAnnotation>;

enum class FrameStatus { kLeft, kAnnotated, kSkipped };

FrameStatus StatusOf(const FrameAnnotations& annotations, int frame);

struct AnnotationProgress {
  int annotated = 0;  // frames with at least one point
  int skipped = 0;
  int left = 0;
  int points = 0;
  // "31 annotated, 4 skipped, 18 left (31 points)"
  std::string Text() const;
};

AnnotationProgress ProgressOf(const FrameAnnotations& annotations, int frame_count);

// The first frame after `frame` (wrapping around) with nothing yet; nullopt when every frame
// is annotated or skipped.
std::optional<int> NextUnannotatedFrame(const FrameAnnotations& annotations, int frame_count,
                                        int frame);

// The three-wire phantom is scanned one wire at a time (Prager 1998, Section 3.3), so the wire
// a dot lies on is a property of a range of frames: each entry starts a range that runs to
// the next entry. Other wire phantoms use the same map with one entry per change of wire.
using WireRanges = std::map<int, std::string>;

// The wire of `frame` (empty before the first range: no wire chosen yet).
std::string WireOfFrame(const WireRanges& ranges, int frame);

}  // namespace uscal
