#include "core/evaluation/validation.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/evaluation/reconstruct_point.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// Known geometry seen from the image: image_from_reference maps a point in the Phantom frame
// to (u, v, w), pixels in the plane and w in mm out of it.
struct ImageFrame {
  Matrix34 reference_from_image;
  Eigen::Matrix3d image_from_reference_linear;
  Eigen::Vector3d origin;  // reference_from_image applied to (0, 0, 0)

  explicit ImageFrame(const Matrix34& m) : reference_from_image(m), origin(m.col(3)) {
    // Columns: sx * r1, sy * r2, r3 (unit normal); invertible for sx, sy != 0.
    image_from_reference_linear = m.leftCols<3>().inverse();
  }
  Eigen::Vector3d ToImage(const Eigen::Vector3d& point) const {
    return image_from_reference_linear * (point - origin);
  }
};

std::string RowName(const TrackedPoint& p) {
  return p.frame >= 0 ? "frame " + std::to_string(p.frame) : "a row without frame";
}

Eigen::Vector3d TargetPoint(const TrackedPoint& p, const ValidationTarget& target) {
  if (p.tip_in_tracker) {
    if (!p.tracker_from_phantom) return *p.tip_in_tracker;
    const Eigen::Matrix3d r = p.tracker_from_phantom->topLeftCorner<3, 3>();
    return r.transpose() * (*p.tip_in_tracker - p.tracker_from_phantom->topRightCorner<3, 1>());
  }
  if (!target.point_in_phantom) {
    throw InputError("validation of a point target: " + RowName(p) +
                     " has no TipInTracker and no target position was given");
  }
  return *target.point_in_phantom;
}

void PointError(const TrackedPoint& p, const ImageFrame& image, const Eigen::Vector3d& target,
                ValidationReport::PointError* e) {
  e->error_3d_mm = (e->reconstructed - target).norm();
  const Eigen::Vector3d uvw = image.ToImage(target);
  e->in_plane_error_px = Eigen::Vector2d(p.u - uvw.x(), p.v - uvw.y());
}

void WireError(const TrackedPoint& p, const ImageFrame& image, const Wire& wire,
               ValidationReport::PointError* e) {
  const Eigen::Vector3d direction = (wire.to - wire.from).normalized();
  const Eigen::Vector3d offset = e->reconstructed - wire.from;
  e->error_3d_mm = (offset - direction * direction.dot(offset)).norm();
  // Where the wire's line crosses the image plane (w = 0), as PLUS's 2-D reprojection error.
  const Eigen::Vector3d a = image.ToImage(wire.from);
  const Eigen::Vector3d b = image.ToImage(wire.to);
  if (std::abs(a.z() - b.z()) < 1e-9 * (wire.to - wire.from).norm()) return;  // parallel
  const double t = a.z() / (a.z() - b.z());
  const Eigen::Vector3d crossing = a + t * (b - a);
  e->in_plane_error_px = Eigen::Vector2d(p.u - crossing.x(), p.v - crossing.y());
}

void PlaneError(const ImageFrame& image, const Eigen::Vector3d& normal, double offset,
                ValidationReport::PointError* e) {
  const double signed_distance = normal.dot(e->reconstructed) - offset;
  e->error_3d_mm = std::abs(signed_distance);
  // normal . x(u, v) - offset = a u + b v + c is the plane's trace in the image; the in-plane
  // error is the pixel distance from (u, v) to that line, along the line's normal (a, b).
  const Eigen::Vector2d ab(normal.dot(image.reference_from_image.col(0)),
                           normal.dot(image.reference_from_image.col(1)));
  if (ab.norm() < 1e-12) return;  // the image plane is parallel to the plane
  e->in_plane_error_px = ab * (signed_distance / ab.squaredNorm());
}

}  // namespace

const char* ValidationKindName(ValidationTarget::Kind kind) {
  switch (kind) {
    case ValidationTarget::Kind::kPoint: return "point";
    case ValidationTarget::Kind::kWire: return "wire";
    case ValidationTarget::Kind::kPlane: return "plane";
  }
  return "?";
}

bool ValidationOptions::IsValid(std::string* why) const {
  if (!(best_fraction > 0 && best_fraction <= 1)) {
    *why = "best_fraction must be in (0, 1]";
    return false;
  }
  return true;
}

ValidationReport ValidateCalibration(const TrackedPoints& points,
                                     const ProbeFromImage& calibration,
                                     const ValidationTarget& target,
                                     const ValidationOptions& options) {
  return ValidateCalibration(points, calibration.Matrix4(), target, options);
}

ValidationReport ValidateCalibration(const TrackedPoints& points,
                                     const Eigen::Matrix4d& calibration,
                                     const ValidationTarget& target,
                                     const ValidationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("validation: " + why);
  if (points.empty()) throw InputError("validation needs at least one point");
  if (target.kind == ValidationTarget::Kind::kPlane && !(target.plane_normal.norm() > 0)) {
    throw InputError("validation of a plane: the normal must not be zero");
  }
  ValidationReport report;
  report.kind = target.kind;
  report.best_fraction = options.best_fraction;
  const Eigen::Vector3d normal = target.plane_normal.normalized();
  const double offset = target.plane_offset / target.plane_normal.norm();
  for (const TrackedPoint& p : points) {
    const ImageFrame image(ReferenceFromImage(p, calibration));
    ValidationReport::PointError e;
    e.frame = p.frame;
    e.label = p.label;
    e.u = p.u;
    e.v = p.v;
    e.reconstructed = image.reference_from_image * Eigen::Vector4d(p.u, p.v, 0, 1);
    switch (target.kind) {
      case ValidationTarget::Kind::kPoint:
        PointError(p, image, TargetPoint(p, target), &e);
        break;
      case ValidationTarget::Kind::kWire: {
        const Wire* wire = target.wires.FindWire(p.label);
        if (wire == nullptr) {
          throw InputError("validation: " + RowName(p) + " has label '" + p.label +
                           "', which names no wire of phantom '" + target.wires.name + "'");
        }
        WireError(p, image, *wire, &e);
        break;
      }
      case ValidationTarget::Kind::kPlane:
        PlaneError(image, normal, offset, &e);
        break;
    }
    report.points.push_back(std::move(e));
  }

  std::vector<double> errors, in_plane;
  for (const ValidationReport::PointError& e : report.points) {
    errors.push_back(e.error_3d_mm);
    if (e.in_plane_error_px) in_plane.push_back(e.in_plane_error_px->norm());
  }
  report.error_3d = Summarize(errors);
  report.in_plane_px = Summarize(in_plane);
  if (in_plane.size() < errors.size()) {
    report.warnings.push_back(std::to_string(errors.size() - in_plane.size()) +
                              " points have no in-plane error (geometry parallel to the image)");
  }
  std::sort(errors.begin(), errors.end());
  report.best_count = std::max(
      1, static_cast<int>(std::lround(static_cast<double>(errors.size()) * options.best_fraction)));
  double sum = 0;
  for (int i = 0; i < report.best_count; ++i) sum += errors[static_cast<size_t>(i)];
  report.best_mean_mm = sum / report.best_count;
  double squares = 0;
  for (int i = 0; i < report.best_count; ++i) {
    const double d = errors[static_cast<size_t>(i)] - report.best_mean_mm;
    squares += d * d;
  }
  report.best_std_mm = std::sqrt(squares / report.best_count);
  return report;
}

std::string ValidationReport::BriefReport() const {
  char buffer[260];
  std::snprintf(buffer, sizeof(buffer),
                "validation (%s, %lld points): 3-D error mean %.2f mm, std %.2f mm; best %.0f%% "
                "(%d): mean %.2f mm, std %.2f mm; in-plane error mean %.2f px\n",
                ValidationKindName(kind), static_cast<long long>(error_3d.count), error_3d.mean,
                error_3d.std_dev, best_fraction * 100, best_count, best_mean_mm, best_std_mm,
                in_plane_px.mean);
  return buffer;
}

std::string ValidationReport::FullReport() const {
  std::string text = BriefReport();
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer),
                "  3-D error: median %.2f mm, RMS %.2f mm, min %.2f mm, max %.2f mm\n",
                error_3d.median, error_3d.rms, error_3d.min, error_3d.max);
  text += buffer;
  std::snprintf(buffer, sizeof(buffer),
                "  in-plane error: %lld points, median %.2f px, RMS %.2f px, max %.2f px\n",
                static_cast<long long>(in_plane_px.count), in_plane_px.median, in_plane_px.rms,
                in_plane_px.max);
  text += buffer;
  for (const std::string& w : warnings) text += "  warning: " + w + "\n";
  return text;
}

nlohmann::json ValidationReport::ToJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const PointError& e : points) {
    nlohmann::json row = {{"frame", e.frame},
                          {"label", e.label},
                          {"u", e.u},
                          {"v", e.v},
                          {"error_3d_mm", e.error_3d_mm}};
    if (e.in_plane_error_px) {
      row["in_plane_error_px"] = {e.in_plane_error_px->x(), e.in_plane_error_px->y()};
    }
    rows.push_back(row);
  }
  return {{"measure", "validation"},
          {"target", ValidationKindName(kind)},
          {"error_3d", error_3d.ToJson()},
          {"best_fraction", best_fraction},
          {"best_count", best_count},
          {"best_mean_mm", best_mean_mm},
          {"best_std_mm", best_std_mm},
          {"in_plane_px", in_plane_px.ToJson()},
          {"warnings", warnings},
          {"points", rows}};
}

}  // namespace uscal
