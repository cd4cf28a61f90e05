#include "core/calibration/n_wire_geometry.h"

#include <map>

#include "core/util/errors.h"

namespace uscal {
namespace {

// The point of the line (a, da) closest to the line (b, db).
Eigen::Vector3d ClosestPointOnFirstLine(const Eigen::Vector3d& a, const Eigen::Vector3d& da,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& db,
                                        const std::string& what) {
  const Eigen::Vector3d w = a - b;
  const double aa = da.dot(da), ab = da.dot(db), bb = db.dot(db);
  const double denominator = aa * bb - ab * ab;
  if (denominator <= 1e-12 * aa * bb) {
    throw InputError("N-wire pattern " + what + ": the diagonal is parallel to a side wire");
  }
  const double s = (ab * db.dot(w) - bb * da.dot(w)) / denominator;
  return a + s * da;
}

}  // namespace

NWireIntersections DiagonalIntersections(const PhantomDefinition& phantom,
                                         const NWirePattern& pattern) {
  const Wire& first = phantom.wires.at(pattern.wires[0]);
  const Wire& diagonal = phantom.wires.at(pattern.wires[1]);
  const Wire& last = phantom.wires.at(pattern.wires[2]);
  const Eigen::Vector3d d = diagonal.to - diagonal.from;
  const std::string name = "\"" + diagonal.name + "\"";
  NWireIntersections result;
  result.diagonal_at_first =
      ClosestPointOnFirstLine(diagonal.from, d, first.from, first.to - first.from, name);
  result.diagonal_at_last =
      ClosestPointOnFirstLine(diagonal.from, d, last.from, last.to - last.from, name);
  return result;
}

Eigen::Vector3d MiddleWirePoint(const NWireIntersections& intersections,
                                const Eigen::Vector2d& first, const Eigen::Vector2d& middle,
                                const Eigen::Vector2d& last) {
  const double span = (last - first).norm();
  const double alpha = span > 0 ? (middle - first).norm() / span : 0.0;
  return intersections.diagonal_at_first +
         alpha * (intersections.diagonal_at_last - intersections.diagonal_at_first);
}

TrackedPoints MiddleWirePoints(const TrackedPoints& dots, const PhantomDefinition& phantom) {
  if (phantom.patterns.empty())
    throw InputError("phantom \"" + phantom.name + "\" has no N-wire patterns");
  const std::vector<NWirePattern>& patterns = phantom.patterns;
  // frame -> label -> row
  std::map<int, std::map<std::string, const TrackedPoint*>> frames;
  for (const TrackedPoint& dot : dots) frames[dot.frame][dot.label] = &dot;
  std::vector<NWireIntersections> intersections;
  for (const NWirePattern& pattern : patterns)
    intersections.push_back(DiagonalIntersections(phantom, pattern));
  TrackedPoints rows;
  for (const auto& [frame, labelled] : frames) {
    for (size_t k = 0; k < patterns.size(); ++k) {
      const auto first = labelled.find(phantom.wires[patterns[k].wires[0]].name);
      const auto middle = labelled.find(phantom.wires[patterns[k].wires[1]].name);
      const auto last = labelled.find(phantom.wires[patterns[k].wires[2]].name);
      if (first == labelled.end() || middle == labelled.end() || last == labelled.end()) continue;
      const auto pixel = [](const TrackedPoint* p) { return Eigen::Vector2d(p->u, p->v); };
      const Eigen::Vector3d in_phantom = MiddleWirePoint(
          intersections[k], pixel(first->second), pixel(middle->second), pixel(last->second));
      TrackedPoint row = *middle->second;
      const Eigen::Matrix4d tracker_from_phantom =
          row.tracker_from_phantom.value_or(Eigen::Matrix4d::Identity());
      row.tip_in_tracker = tracker_from_phantom.topLeftCorner<3, 3>() * in_phantom +
                           tracker_from_phantom.topRightCorner<3, 1>();
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace uscal
