#pragma once
// Numbers JSON cannot hold. nlohmann::json writes an infinite double as `null`, which reads
// as "missing"; a condition number is infinite when a parameter is not identified at all, and
// the reports say so with the string "inf" (docs/formats-conventions.md).
#include <nlohmann/json.hpp>

#include <cmath>

namespace uscal {

// `value`, or the string "inf" for +infinity (null for NaN or -infinity, which no report
// produces).
inline nlohmann::json NumberOrInf(double value) {
  if (std::isinf(value) && value > 0) return "inf";
  return value;
}

}  // namespace uscal
