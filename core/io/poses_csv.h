#pragma once
// Tool poses for pivot calibration (`uscal pivot --poses POSES.csv`): one row per pose with
// the columns ToolToTracker_00 ... _23 of a 3 x 4 tracker_from_tool in mm, in the layout of
// the tracked points CSV's pose columns (docs/formats.md 2.1). Other columns are ignored.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace uscal {

// Throws InputError (file, line, column, what) on a missing column, a cell that is not a
// number, a pose that is not rigid or beyond 10 m (CheckedPose), or no rows.
std::vector<Eigen::Matrix4d> ReadPosesCsv(const std::string& path);
// The same from text already in memory; `path` names it in messages.
std::vector<Eigen::Matrix4d> ParsePosesCsv(std::string_view text, const std::string& path);

}  // namespace uscal
