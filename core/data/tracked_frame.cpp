#include "core/data/tracked_frame.h"

#include <algorithm>

namespace uscal {

const FrameTransform* TrackedFrame::FindTransform(const TransformName& name) const {
  const auto it = transforms.find(name.PlusName());
  return it == transforms.end() ? nullptr : &it->second;
}

std::optional<Eigen::Matrix4d> TrackedFrame::Pose(const TransformName& name) const {
  const FrameTransform* t = FindTransform(name);
  if (t == nullptr || !t->ok()) return std::nullopt;
  return t->matrix;
}

void TrackedFrame::SetTransform(const TransformName& name, const Eigen::Matrix4d& matrix,
                                TransformStatus status) {
  transforms[name.PlusName()] = FrameTransform{matrix, status};
}

std::vector<std::string> TrackedSequence::TransformNames() const {
  std::vector<std::string> names;
  for (const TrackedFrame& frame : frames) {
    for (const auto& [name, transform] : frame.transforms) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

}  // namespace uscal
