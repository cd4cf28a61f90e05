#pragma once
// IGSTK's precomputed_transform XML (docs/formats.md 1.2; Yaniv 2011, Table 1): how uscal saves a
// calibration (`uscal calibrate --out CAL.xml`), estimation_error = RMS residual in mm.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>

#include "core/geometry/probe_from_image.h"

namespace uscal {

struct PrecomputedTransform {
  std::string description;
  std::string computation_date;  // as written, e.g. "2011 Jan 16 15:47:28"
  double estimation_error = 0;   // mm
  enum Kind { kAffine, kRigid } kind = kAffine;
  // The transform as [A | t] for either kind (for a rigid one, A is the rotation).
  Matrix34 affine = Matrix34::Identity();
  // Rigid only: the 7 numbers of the file, qx qy qz qw tx ty tz (normalised on reading).
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

// Strict, with IGSTK's checks (docs/formats.md 1.2) and messages that say what is wrong: element
// names case-insensitive, order free, unknown elements ignored; fails on a second root, nested
// elements, a missing element or attribute, non-numeric or extra tokens, too few numbers, a
// rigid quaternion with |norm^2 - 1| > 0.1, a perspective (21-number) transform.
PrecomputedTransform ReadPrecomputedTransformXml(const std::string& path);
PrecomputedTransform ParsePrecomputedTransformXml(std::string_view text, const std::string& path);

// Exactly the layout of Yaniv 2011 Table 1: affine as 3 rows of [A | t] (rigid: one row of 7),
// fixed notation with 10 decimals; text escaped; atomic write.
void WritePrecomputedTransformXml(const PrecomputedTransform& transform, const std::string& path);
std::string PrecomputedTransformXmlText(const PrecomputedTransform& transform, const std::string& path);

// IGSTK's computation_date format, "2011 Jan 16 15:47:28" (English month names).
std::string IgstkDate(const std::tm& when);
std::string IgstkDateNow();  // local time
// nullopt unless `text` is in that format.
std::optional<std::tm> ParseIgstkDate(const std::string& text);

// A calibration as an affine precomputed_transform dated now.
void WriteCalibrationXml(const ProbeFromImage& probe_from_image, double rms_mm,
                         const std::string& description, const std::string& path);
// The same document as text, for writing it together with other files (`path` names it in
// messages).
std::string CalibrationXmlText(const ProbeFromImage& probe_from_image, double rms_mm,
                               const std::string& description, const std::string& path);

}  // namespace uscal
