#pragma once
// A calibration matrix from another tool made into an ultrasound calibration
// [R diag(sx, sy, 1) | t] (Prager 1998, eq. 1). PLUS's fCal, for one, scales the third column
// by (sx + sy) / 2 and leaves the image axes a fraction of a degree off square; the third
// column never multiplies an image point (w = 0), the skew does move pixels. Readers straighten
// such a matrix and say by how much, instead of refusing it or changing it silently.
#include <string>

#include "core/geometry/probe_from_image.h"

namespace uscal {

// How far a matrix was from [R diag(sx, sy, 1) | t].
struct CalibrationStraightening {
  double skew_deg = 0;             // |90 - the angle between columns 1 and 2|
  double normal_tilt_deg = 0;      // the angle between column 3 and the plane normal (either sign)
  double third_column_norm = 1;    // |column 3|; 1 in an ultrasound calibration
  double max_displacement_mm = 0;  // largest move of a pixel of the image below
  int image_width = 0, image_height = 0;  // the image the displacement is measured over

  // True when the matrix differs from its straightened form by more than the rounding of the
  // 6 significant digits files keep.
  bool changed() const;
  // "FILE: probe_from_image straightened to [R diag(sx, sy, 1) | t]: image axes 0.33 deg off
  // square, third column of length 0.0774 (not 1); pixels of a 640 x 480 image move at most
  // 0.09 mm". One line, no newline.
  std::string WarningLine(const std::string& path) const;
};

struct StraightenedCalibration {
  ProbeFromImage probe_from_image;  // the nearest [R diag(sx, sy, 1) | t] (FromAffine)
  CalibrationStraightening straightening;
};

// Limits beyond which a matrix is not a calibration at all (not "slightly" skewed).
inline constexpr double kMaxStraightenedSkewDeg = 5;

// Straightens `affine`, measuring the pixel displacement over a width x height image (its
// four corners: the displacement is linear in (u, v)). Throws InputError naming `path` when
// the image axes are zero or not finite, column 3 is zero, or the skew or tilt exceeds
// kMaxStraightenedSkewDeg.
StraightenedCalibration StraightenCalibration(const Matrix34& affine, int width, int height,
                                              const std::string& path);

}  // namespace uscal
