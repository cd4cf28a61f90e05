#include "core/evaluation/evaluated_calibration.h"

#include <cmath>
#include <ctime>

#include "core/io/calibration_file.h"
#include "core/util/errors.h"

namespace uscal {

CalibrationFileSummary ReadCalibrationForEvaluation(const std::string& path) {
  const CalibrationRecord record = ReadCalibrationFile(path);
  const Matrix34& affine = record.probe_from_image;
  const Eigen::Vector3d c1 = affine.col(0);
  const Eigen::Vector3d c2 = affine.col(1);
  const Eigen::Vector3d c3 = affine.col(2);
  if (!(c1.norm() > 0) || !(c2.norm() > 0)) {
    ThrowInputError(path, 0, "the image axes (matrix columns 1 and 2) must not be zero");
  }
  // ProbeFromImage::FromAffine would quietly replace a sheared matrix by the nearest
  // rotation; a calibration file should not need that, so say what is wrong instead.
  constexpr double kTolerance = 1e-3;  // files keep 6 to 10 decimals, far better than this
  const double cos_12 = c1.dot(c2) / (c1.norm() * c2.norm());
  const double cos_13 = c1.dot(c3) / c1.norm();
  const double cos_23 = c2.dot(c3) / c2.norm();
  if (std::abs(cos_12) > kTolerance || std::abs(cos_13) > kTolerance ||
      std::abs(cos_23) > kTolerance || std::abs(c3.norm() - 1) > kTolerance) {
    ThrowInputError(path, 0,
                    "the matrix is not an ultrasound calibration [R diag(sx, sy, 1) | t]: its "
                    "first three columns must be orthogonal and the third of unit length");
  }
  CalibrationFileSummary summary;
  summary.source = path;
  summary.description = record.description;
  if (record.date) {
    char buffer[32];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S", &*record.date);
    summary.computation_date = buffer;
  }
  summary.estimation_error_mm = record.error_mm;
  summary.probe_from_image = ProbeFromImage::FromAffine(affine);
  return summary;
}

}  // namespace uscal
