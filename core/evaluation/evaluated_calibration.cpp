#include "core/evaluation/evaluated_calibration.h"

#include <ctime>

#include "core/io/calibration_file.h"

namespace uscal {

CalibrationFileSummary ReadCalibrationForEvaluation(const std::string& path, int image_width,
                                                    int image_height) {
  CalibrationReadOptions options;
  if (image_width > 0 && image_height > 0) {
    options.image_width = image_width;
    options.image_height = image_height;
  }
  const CalibrationRecord record = ReadCalibrationFile(path, options);
  CalibrationFileSummary summary;
  summary.source = path;
  summary.description = record.description;
  if (record.date) {
    char buffer[32];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S", &*record.date);
    summary.computation_date = buffer;
  }
  summary.estimation_error_mm = record.error_mm;
  summary.probe_from_image = ProbeFromImage::FromAffine(record.probe_from_image);
  summary.straightening_warning = record.StraighteningWarning(path);
  return summary;
}

}  // namespace uscal
