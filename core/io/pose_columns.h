#pragma once
// The 12 CSV columns of a 4x4 pose's top three rows, `<Name>_00 ... <Name>_23` (docs/formats.md
// 2.1), shared by the points CSV and other pose lists (uscal pivot --poses).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/csv_table.h"

namespace uscal {

// "ProbeToTracker_00", "ProbeToTracker_01", ... "ProbeToTracker_23".
std::vector<std::string> PoseColumnNames(const std::string& name);

// A pose from the 12 numbers of rows 0-2, row-major; the last row is 0 0 0 1.
Eigen::Matrix4d PoseFromRows(const std::vector<double>& twelve);

// The rigid pose in one row's `columns` (in PoseColumnNames order), checked at read time:
// each translation cell within 10 m (naming its column), then the rotation block orthonormal
// (RigidPoseProblem, naming the 12 columns). Throws InputError "file:line: column ...".
Eigen::Matrix4d CheckedPose(const CsvTable& table, const CsvRow& row, const std::vector<int>& columns);

}  // namespace uscal
