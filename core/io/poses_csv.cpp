#include "core/io/poses_csv.h"

#include "core/io/csv_table.h"
#include "core/io/pose_columns.h"
#include "core/util/atomic_file.h"

namespace uscal {

std::vector<Eigen::Matrix4d> ReadPosesCsv(const std::string& path) {
  const CsvTable table(ReadWholeFile(path), path);
  std::vector<int> columns;
  for (const std::string& name : PoseColumnNames("ToolToTracker")) columns.push_back(table.Column(name));
  std::vector<Eigen::Matrix4d> poses;
  for (const CsvRow& row : table.rows()) {
    std::vector<double> twelve;
    for (int column : columns) twelve.push_back(table.Number(row, column));
    poses.push_back(PoseFromRows(twelve));
  }
  return poses;
}

}  // namespace uscal
