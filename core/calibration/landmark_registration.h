#pragma once
// Phantom registration with a tracked stylus (PLUS fCal's other step): the stylus tip,
// known in the stylus's frame from a pivot calibration, touches the phantom's landmarks one
// by one; the touched points in the Reference frame and the landmarks in the Phantom frame
// give reference_from_phantom by point-based rigid registration (Arun et al. 1987, Umeyama
// 1991: Eigen::umeyama without scaling).
//
// Its figures (Fitzpatrick, West and Maurer 1998): the fiducial registration error FRE (RMS
// of the landmark residuals), the fiducial localisation error it implies,
// FLE^2 = FRE^2 N / (N - 2) (their eq. 10 inverted, N landmarks, expected values), and the
// predicted target registration error at a point r of the phantom,
//   TRE^2(r) = FLE^2 / N (1 + 1/3 sum_k d_k^2 / f_k^2)        (their eq. 46),
// d_k the distance of r from principal axis k of the landmarks and f_k the RMS distance of
// the landmarks from that axis.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/data/tracked_frame.h"

namespace uscal {

struct LandmarkRegistrationOptions {
  // Landmarks whose spread about their best line is below this (RMS distance, mm) are
  // collinear: the rotation about that line is undetermined.
  double min_spread_from_line_mm = 1.0;
  bool IsValid(std::string* why) const;
};

struct LandmarkResidual {
  std::string name;
  Eigen::Vector3d in_phantom = Eigen::Vector3d::Zero();
  Eigen::Vector3d touched_in_reference = Eigen::Vector3d::Zero();
  Eigen::Vector3d residual_mm = Eigen::Vector3d::Zero();  // touched minus registered landmark
};

struct PhantomRegistrationReport {
  Eigen::Matrix4d reference_from_phantom = Eigen::Matrix4d::Identity();
  std::vector<LandmarkResidual> landmarks;
  double fre_mm = 0;  // RMS of the residuals' lengths
  double fle_mm = 0;  // implied localisation error (RMS, 3-D); 0 for 3 landmarks
  Eigen::Vector3d centroid_in_phantom = Eigen::Vector3d::Zero();
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, in the Phantom frame
  Eigen::Vector3d rms_from_axes_mm = Eigen::Vector3d::Zero();    // f_k

  // Fitzpatrick's predicted RMS TRE at `point_in_phantom` for a localisation error `fle_mm`
  // (the implied one when omitted).
  double PredictedTre(const Eigen::Vector3d& point_in_phantom, double fle) const;
  double PredictedTre(const Eigen::Vector3d& point_in_phantom) const {
    return PredictedTre(point_in_phantom, fle_mm);
  }
  std::string BriefReport() const;
  std::string FullReport() const;
  std::string ToJson() const;  // reference_from_phantom, fre_mm, fle_mm, landmarks
};

// touched_in_reference[i] is where the tip touched landmarks[i]. Throws InputError when the
// counts differ or a point is not finite, UnidentifiableError when fewer than 3 landmarks
// are given or they are collinear.
PhantomRegistrationReport RegisterPhantom(const std::vector<PhantomLandmark>& landmarks,
                                          const std::vector<Eigen::Vector3d>& touched_in_reference,
                                          const LandmarkRegistrationOptions& options);

// Where the tip was on each frame, in the Reference frame: reference_from_stylus x tip, with
// the frame's <stylus>To<reference> transform when it has one (PLUS records it), else
// reference_from_tracker x tracker_from_stylus; Reference = Tracker when `reference` is
// empty. Frames without OK poses are skipped.
// `frames` receives their indices. Throws InputError naming `source` when no frame has them.
std::vector<Eigen::Vector3d> TipPositions(const TrackedSequence& sequence,
                                          const std::string& stylus, const std::string& reference,
                                          const Eigen::Vector3d& tip_in_stylus,
                                          const std::string& source, std::vector<int>* frames);

}  // namespace uscal
