#pragma once
// The stylus tip of a pivot calibration as `uscal pivot` writes it (TIP.json: tip_in_tool,
// pivot_in_tracker, rms_mm, ...), read back for the steps that use the stylus.
#include <Eigen/Core>
#include <string>

namespace uscal {

// tip_in_tool in mm. Throws InputError (file, key, what) when the file is not such a JSON
// document or tip_in_tool is not three finite numbers.
Eigen::Vector3d ReadPivotTip(const std::string& path);

}  // namespace uscal
