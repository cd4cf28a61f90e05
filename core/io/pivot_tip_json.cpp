#include "core/io/pivot_tip_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

Eigen::Vector3d ReadPivotTip(const std::string& path) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(ReadTextFile(path, InputKind::kJson));
  } catch (const nlohmann::json::parse_error& e) {
    ThrowInputError(path, 0, std::string("not JSON: ") + e.what());
  }
  const auto tip = json.find("tip_in_tool");
  if (!json.is_object() || tip == json.end() || !tip->is_array() || tip->size() != 3) {
    ThrowInputError(path, 0,
                    "tip_in_tool: expected an array of 3 numbers (uscal pivot's TIP.json)");
  }
  Eigen::Vector3d result;
  for (int i = 0; i < 3; ++i) {
    if (!(*tip)[i].is_number() || !std::isfinite((*tip)[i].get<double>())) {
      ThrowInputError(path, 0, "tip_in_tool[" + std::to_string(i) + "]: not a finite number");
    }
    result[i] = (*tip)[i].get<double>();
  }
  return result;
}

}  // namespace uscal
