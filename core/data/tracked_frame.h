#pragma once
// A B-scan tagged with the tracker's poses, and a sequence of them: the data model of
// PLUS's tracked sequence metafile (docs/formats.md 1.1), used by io, simulation, devices,
// segmentation and calibration alike.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/gray_image.h"
#include "core/geometry/frames.h"

namespace uscal {

enum class TransformStatus { kOk, kInvalid };

struct FrameTransform {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // row-major in files; mm
  TransformStatus status = TransformStatus::kInvalid;
  bool ok() const { return status == TransformStatus::kOk; }
};

struct TrackedFrame {
  GrayImage image;     // empty in a tracker-only sequence
  bool image_ok = true;
  double timestamp = 0;  // seconds (PLUS's filtered timestamp)
  std::optional<double> unfiltered_timestamp;
  std::optional<long long> frame_number;
  // Keyed by PLUS name ("ProbeToTracker"); see TransformName.
  std::map<std::string, FrameTransform> transforms;
  // Any other per-frame field, kept verbatim so a read-write round trip loses nothing.
  std::map<std::string, std::string> fields;

  // nullptr when the frame has no such transform.
  const FrameTransform* FindTransform(const TransformName& name) const;
  // The transform when present and OK.
  std::optional<Eigen::Matrix4d> Pose(const TransformName& name) const;
  void SetTransform(const TransformName& name, const Eigen::Matrix4d& matrix,
                    TransformStatus status = TransformStatus::kOk);
};

// Image orientation as PLUS writes it (docs/formats.md 1.1): "MF", "MFA", "UF", "MN", "UN", or
// "XX" for tracker-only files.
struct TrackedSequence {
  int width = 0;   // 0 x 0 for a tracker-only sequence
  int height = 0;
  std::string orientation = "MF";
  // Header keys other than the ones the format defines, kept for round trips.
  std::vector<std::pair<std::string, std::string>> extra_header;
  std::vector<TrackedFrame> frames;

  bool has_images() const { return width > 0 && height > 0; }
  // Transform names present in any frame, in first-seen order.
  std::vector<std::string> TransformNames() const;
};

}  // namespace uscal
