#pragma once
// A calibration in any of the files that carry one (docs/formats.md 1.2-1.4), for `uscal convert`
// and `uscal info`: IGSTK precomputed_transform XML, PLUS <Transform From="Image" To="Probe">,
// ITK .tfm.
#include <ctime>
#include <optional>
#include <string>

#include "core/geometry/probe_from_image.h"

namespace uscal {

enum class CalibrationFormat { kIgstk, kPlus, kTfm };

// "igstk", "plus", "tfm"; false for anything else.
bool ParseCalibrationFormat(const std::string& name, CalibrationFormat* format);

struct CalibrationRecord {
  Matrix34 probe_from_image = Matrix34::Identity();  // pixel -> mm, scales included
  double error_mm = 0;          // RMS residual; 0 when the file has none (.tfm)
  std::string description;      // IGSTK only
  std::optional<std::tm> date;  // when it was computed, when the file says so
};

// By content: .tfm is ITK; an .xml with <precomputed_transform> is IGSTK, else PLUS.
CalibrationRecord ReadCalibrationFile(const std::string& path);

// Atomic. A missing date becomes now; a missing IGSTK description becomes "uscal calibration".
void WriteCalibrationFile(const CalibrationRecord& calibration, CalibrationFormat format,
                          const std::string& path);

}  // namespace uscal
