#pragma once
// The poses of one tracked tool (a stylus pivoting about a fixed point) from wherever they
// were recorded: a tracked sequence's <Tool>ToTracker transforms (docs/formats.md 1.1) or a poses
// CSV (poses_csv.h). What `uscal pivot` and the studio's Pivot panel read.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"

namespace uscal {

// tracker_from_tool of every frame whose <tool>ToTracker transform is OK. Throws InputError
// naming `source` when no frame carries that transform at all.
std::vector<Eigen::Matrix4d> ToolPosesFromSequence(const TrackedSequence& sequence,
                                                   const std::string& tool,
                                                   const std::string& source);

// A file ending in .csv is a poses CSV; anything else a tracked sequence (.igs.mha/.mhd)
// whose `tool` poses are taken. Throws InputError (file, what) on a bad file.
std::vector<Eigen::Matrix4d> ReadToolPoses(const std::string& path, const std::string& tool);

}  // namespace uscal
