#include "core/calibration/landmark_registration.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/simulation/rigid_transform.h"
#include "core/util/errors.h"

namespace uscal {

bool LandmarkRegistrationOptions::IsValid(std::string* why) const {
  if (!(min_spread_from_line_mm > 0)) return *why = "min_spread_from_line_mm must be > 0", false;
  return true;
}

PhantomRegistrationReport RegisterPhantom(const std::vector<PhantomLandmark>& landmarks,
                                          const std::vector<Eigen::Vector3d>& touched_in_reference,
                                          const LandmarkRegistrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("phantom registration options: " + why);
  if (landmarks.size() != touched_in_reference.size()) {
    throw InputError("phantom registration: " + std::to_string(touched_in_reference.size()) +
                     " touched points for " + std::to_string(landmarks.size()) +
                     " landmarks: give one pose per landmark");
  }
  const int n = static_cast<int>(landmarks.size());
  if (n < 3) {
    throw UnidentifiableError(std::to_string(n) +
                              " landmarks cannot determine the phantom's pose: touch at least 3 "
                              "that are not on one line");
  }
  Eigen::Matrix3Xd phantom(3, n), reference(3, n);
  for (int i = 0; i < n; ++i) {
    if (!landmarks[i].position.allFinite() || !touched_in_reference[i].allFinite()) {
      throw InputError("phantom registration: landmark \"" + landmarks[i].name +
                       "\" has a coordinate that is not finite");
    }
    phantom.col(i) = landmarks[i].position;
    reference.col(i) = touched_in_reference[i];
  }
  PhantomRegistrationReport report;
  report.centroid_in_phantom = phantom.rowwise().mean();
  const Eigen::Matrix3Xd centred = phantom.colwise() - report.centroid_in_phantom;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred * centred.transpose() / n,
                                              Eigen::ComputeFullU);
  const Eigen::Vector3d variance = svd.singularValues();  // along the principal axes, descending
  const double spread_from_line = std::sqrt(variance[1] + variance[2]);
  if (spread_from_line < options.min_spread_from_line_mm) {
    char buffer[200];
    std::snprintf(buffer, sizeof(buffer), "%.3f", spread_from_line);
    throw UnidentifiableError(
        "the " + std::to_string(n) + " landmarks are collinear (RMS distance from their line " +
        buffer + " mm): the rotation about that line is undetermined; touch landmarks off it");
  }
  report.principal_axes = svd.matrixU();
  for (int k = 0; k < 3; ++k) report.rms_from_axes_mm[k] = std::sqrt(variance.sum() - variance[k]);

  report.reference_from_phantom = Eigen::umeyama(phantom, reference, false);
  double squares = 0;
  for (int i = 0; i < n; ++i) {
    LandmarkResidual r;
    r.name = landmarks[i].name;
    r.in_phantom = landmarks[i].position;
    r.touched_in_reference = touched_in_reference[i];
    r.residual_mm = touched_in_reference[i] -
                    TransformPoint(report.reference_from_phantom, landmarks[i].position);
    squares += r.residual_mm.squaredNorm();
    report.landmarks.push_back(r);
  }
  report.fre_mm = std::sqrt(squares / n);
  // Fitzpatrick 1998, eq. 10: <FRE^2> = (1 - 2/N) FLE^2 (no estimate from 3 landmarks).
  report.fle_mm = n > 2 ? report.fre_mm * std::sqrt(static_cast<double>(n) / (n - 2)) : 0.0;
  return report;
}

double PhantomRegistrationReport::PredictedTre(const Eigen::Vector3d& point_in_phantom,
                                               double fle) const {
  const Eigen::Vector3d offset =
      principal_axes.transpose() * (point_in_phantom - centroid_in_phantom);
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double d2 = offset.squaredNorm() - offset[k] * offset[k];  // squared distance from axis k
    sum += d2 / (rms_from_axes_mm[k] * rms_from_axes_mm[k]);
  }
  return std::sqrt(fle * fle / static_cast<double>(landmarks.size()) * (1 + sum / 3));
}

std::string PhantomRegistrationReport::BriefReport() const {
  char buffer[200];
  std::snprintf(
      buffer, sizeof(buffer),
      "phantom registration: %zu landmarks, FRE %.3f mm, implied FLE %.3f mm, predicted TRE at "
      "their centroid %.3f mm\n",
      landmarks.size(), fre_mm, fle_mm, PredictedTre(centroid_in_phantom));
  return buffer;
}

std::string PhantomRegistrationReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[200];
  text += "reference_from_phantom (Phantom -> Reference, mm):\n";
  for (int row = 0; row < 4; ++row) {
    std::snprintf(buffer, sizeof(buffer), "  %11.6f %11.6f %11.6f %11.4f\n",
                  reference_from_phantom(row, 0), reference_from_phantom(row, 1),
                  reference_from_phantom(row, 2), reference_from_phantom(row, 3));
    text += buffer;
  }
  text += "landmark residuals (touched minus registered, Reference frame, mm):\n";
  for (const LandmarkResidual& r : landmarks) {
    std::snprintf(buffer, sizeof(buffer), "  %-10s (%8.3f, %8.3f, %8.3f)  |%.3f|\n", r.name.c_str(),
                  r.residual_mm.x(), r.residual_mm.y(), r.residual_mm.z(), r.residual_mm.norm());
    text += buffer;
  }
  return text;
}

std::string PhantomRegistrationReport::ToJson() const {
  nlohmann::json json;
  std::vector<double> matrix;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) matrix.push_back(reference_from_phantom(row, col));
  }
  json["reference_from_phantom"] = matrix;
  json["fre_mm"] = fre_mm;
  json["fle_mm"] = fle_mm;
  json["predicted_tre_at_centroid_mm"] = PredictedTre(centroid_in_phantom);
  for (const LandmarkResidual& r : landmarks) {
    json["landmarks"].push_back(
        {{"name", r.name},
         {"in_phantom", {r.in_phantom.x(), r.in_phantom.y(), r.in_phantom.z()}},
         {"touched_in_reference",
          {r.touched_in_reference.x(), r.touched_in_reference.y(), r.touched_in_reference.z()}},
         {"residual_mm", r.residual_mm.norm()}});
  }
  return json.dump(2) + "\n";
}

std::vector<Eigen::Vector3d> TipPositions(const TrackedSequence& sequence,
                                          const std::string& stylus, const std::string& reference,
                                          const Eigen::Vector3d& tip_in_stylus,
                                          const std::string& source, std::vector<int>* frames) {
  std::vector<Eigen::Vector3d> tips;
  frames->clear();
  for (size_t i = 0; i < sequence.frames.size(); ++i) {
    const TrackedFrame& frame = sequence.frames[i];
    std::optional<Eigen::Matrix4d> reference_from_stylus;
    if (reference.empty()) {
      reference_from_stylus = frame.Pose({stylus, "Tracker"});
    } else if (const auto direct = frame.Pose({stylus, reference})) {
      reference_from_stylus = direct;  // PLUS records StylusToReference too
    } else {
      const std::optional<Eigen::Matrix4d> tracker_from_stylus = frame.Pose({stylus, "Tracker"});
      const std::optional<Eigen::Matrix4d> tracker_from_reference =
          frame.Pose({reference, "Tracker"});
      if (tracker_from_stylus && tracker_from_reference) {
        reference_from_stylus = RigidInverse(*tracker_from_reference) * *tracker_from_stylus;
      }
    }
    if (!reference_from_stylus) continue;
    tips.push_back(TransformPoint(*reference_from_stylus, tip_in_stylus));
    frames->push_back(static_cast<int>(i));
  }
  if (tips.empty()) {
    ThrowInputError(source, 0,
                    "no frame has an OK " + stylus + "ToTracker" +
                        (reference.empty() ? std::string()
                                           : " and " + reference + "ToTracker (or " + stylus +
                                                 "To" + reference + ")") +
                        " transform");
  }
  return tips;
}

}  // namespace uscal
