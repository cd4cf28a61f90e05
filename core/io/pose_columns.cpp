#include "core/io/pose_columns.h"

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

}  // namespace uscal
