#pragma once
// A calibration to evaluate, read from any file that carries one (core/io/calibration_file.h:
// IGSTK XML, PLUS XML, ITK .tfm) and checked to be an ultrasound calibration
// [R diag(sx, sy, 1) | t]: the first two columns orthogonal (the scaled image axes), the
// third a unit normal to both.
#include <string>

#include "core/evaluation/html_report.h"

namespace uscal {

// Throws InputError naming the file when it cannot be read or is not such a matrix.
CalibrationFileSummary ReadCalibrationForEvaluation(const std::string& path);

}  // namespace uscal
