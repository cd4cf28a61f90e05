#include "core/io/poses_csv.h"

#include "core/io/csv_table.h"
#include "core/io/pose_columns.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

std::vector<Eigen::Matrix4d> ReadPosesCsv(const std::string& path) {
  return ParsePosesCsv(ReadTextFile(path, InputKind::kCsv), path);
}

std::vector<Eigen::Matrix4d> ParsePosesCsv(std::string_view text, const std::string& path) {
  const CsvTable table(text, path);
  std::vector<int> columns;
  for (const std::string& name : PoseColumnNames("ToolToTracker")) columns.push_back(table.Column(name));
  std::vector<Eigen::Matrix4d> poses;
  for (const CsvRow& row : table.rows()) poses.push_back(CheckedPose(table, row, columns));
  if (poses.empty()) ThrowInputError(path, 0, "no poses: the file has a header but no rows");
  return poses;
}

}  // namespace uscal
