#include "core/evaluation/evaluation_tables.h"

#include <nlohmann/json.hpp>

namespace uscal {

bool EvaluationTables::empty() const {
  return !calibration_precision && !reconstruction_precision && !reconstruction_accuracy &&
         !validation && !calibration_difference;
}

nlohmann::json EvaluationTables::ToJson() const {
  nlohmann::json j;
  j["sources"] = sources;
  if (calibration_precision) j["calibration_precision"] = calibration_precision->ToJson();
  if (reconstruction_precision) j["reconstruction_precision"] = reconstruction_precision->ToJson();
  if (reconstruction_accuracy) j["reconstruction_accuracy"] = reconstruction_accuracy->ToJson();
  if (validation) j["validation"] = validation->ToJson();
  if (calibration_difference) j["calibration_difference"] = calibration_difference->ToJson();
  if (calibration_residuals) j["calibration_residuals"] = calibration_residuals->ToJson();
  return j;
}

}  // namespace uscal
