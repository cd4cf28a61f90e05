#include "core/io/tool_poses.h"

#include "core/io/poses_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"

namespace uscal {

std::vector<Eigen::Matrix4d> ToolPosesFromSequence(const TrackedSequence& sequence,
                                                   const std::string& tool,
                                                   const std::string& source) {
  const TransformName name{tool, "Tracker"};
  std::vector<Eigen::Matrix4d> poses;
  bool present = false;
  for (const TrackedFrame& frame : sequence.frames) {
    present = present || frame.FindTransform(name) != nullptr;
    if (const std::optional<Eigen::Matrix4d> pose = frame.Pose(name)) poses.push_back(*pose);
  }
  if (!present) {
    throw InputError(source + ": no " + name.PlusName() +
                     "Transform in any frame (is the tool named " + tool + "?)");
  }
  return poses;
}

std::vector<Eigen::Matrix4d> ReadToolPoses(const std::string& path, const std::string& tool) {
  const bool is_csv = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  if (is_csv) return ReadPosesCsv(path);
  return ToolPosesFromSequence(ReadSequenceMetafileWithoutPixels(path), tool, path);
}

}  // namespace uscal
