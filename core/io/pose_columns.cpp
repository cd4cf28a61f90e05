#include "core/io/pose_columns.h"

#include "core/io/value_checks.h"

namespace uscal {

std::vector<std::string> PoseColumnNames(const std::string& name) {
  std::vector<std::string> names;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      names.push_back(name + "_" + std::to_string(row) + std::to_string(col));
    }
  }
  return names;
}

Eigen::Matrix4d PoseFromRows(const std::vector<double>& twelve) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 12; ++i) pose(i / 4, i % 4) = twelve[i];
  return pose;
}

Eigen::Matrix4d CheckedPose(const CsvTable& table, const CsvRow& row, const std::vector<int>& columns) {
  std::vector<double> twelve;
  for (size_t i = 0; i < columns.size(); ++i) {
    twelve.push_back(i % 4 == 3 ? table.Number(row, columns[i], PositionProblem) : table.Number(row, columns[i]));
  }
  const Eigen::Matrix4d pose = PoseFromRows(twelve);
  ThrowIfProblem(RigidPoseProblem(pose), table.path(), row.line,
                 "columns " + table.Header(columns.front()) + " ... " + table.Header(columns.back()));
  return pose;
}

}  // namespace uscal
