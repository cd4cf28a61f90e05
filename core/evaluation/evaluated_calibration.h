#pragma once
// A calibration to evaluate, read from any file that carries one (core/io/calibration_file.h:
// IGSTK XML, PLUS XML, ITK .tfm/.txt/.h5) as an ultrasound calibration [R diag(sx, sy, 1) | t];
// a matrix slightly off that form (PLUS's) is straightened and the summary's warning says so.
#include <string>

#include "core/evaluation/html_report.h"

namespace uscal {

// The straightening's pixel displacement is measured over image_width x image_height (0 x 0:
// the reader's default). Throws InputError naming the file when it cannot be read or is not
// such a matrix.
CalibrationFileSummary ReadCalibrationForEvaluation(const std::string& path, int image_width = 0,
                                                    int image_height = 0);

}  // namespace uscal
