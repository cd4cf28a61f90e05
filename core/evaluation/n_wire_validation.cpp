#include "core/evaluation/n_wire_validation.h"

#include <cstdio>
#include <map>
#include <set>

#include "core/evaluation/sample_statistics.h"
#include "core/util/errors.h"

namespace uscal {

NWireValidationReport ValidateNWire(const TrackedPoints& dots, const PhantomDefinition& phantom,
                                    const Eigen::Matrix4d& calibration) {
  const TrackedPoints middle = MiddleWirePoints(dots, phantom);
  if (middle.empty())
    throw InputError("N-wire validation: no frame has the three dots of a pattern");
  NWireValidationReport report;
  ValidationTarget point;
  point.kind = ValidationTarget::Kind::kPoint;
  report.middle_wire = ValidateCalibration(middle, calibration, point, ValidationOptions{});
  std::set<int> frames;
  for (const TrackedPoint& row : middle) frames.insert(row.frame);
  report.frames = static_cast<int>(frames.size());

  ValidationTarget wires;
  wires.kind = ValidationTarget::Kind::kWire;
  wires.wires = phantom;
  const ValidationReport on_wires =
      ValidateCalibration(dots, calibration, wires, ValidationOptions{});
  std::map<std::string, std::vector<Eigen::Vector2d>> by_wire;
  for (const ValidationReport::PointError& e : on_wires.points) {
    if (e.in_plane_error_px) by_wire[e.label].push_back(*e.in_plane_error_px);
  }
  for (const Wire& wire : phantom.wires) {
    const auto found = by_wire.find(wire.name);
    if (found == by_wire.end()) continue;
    std::vector<double> x, y;
    for (const Eigen::Vector2d& e : found->second) x.push_back(e.x()), y.push_back(e.y());
    const SampleSummary sx = Summarize(x), sy = Summarize(y);
    report.wires.push_back(
        {wire.name, static_cast<int>(x.size()), {sx.mean, sy.mean}, {sx.std_dev, sy.std_dev}});
  }
  return report;
}

std::string NWireValidationReport::BriefReport() const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "middle-wire 3-D error (PLUS's measure, best %.0f%% of %zu over %d frames): "
                "mean %.4f mm, std %.4f mm\n",
                middle_wire.best_fraction * 100, middle_wire.points.size(), frames, mean_mm(),
                std_mm());
  return buffer;
}

std::string NWireValidationReport::FullReport() const {
  std::string text = BriefReport();
  text +=
      "  2-D reprojection error per wire (px, dot minus wire crossing): mean (u, v), std (u, v)\n";
  char buffer[256];
  for (const NWireWireError& w : wires) {
    std::snprintf(buffer, sizeof(buffer),
                  "    %-12s %4d dots  mean (%7.3f, %7.3f)  std (%6.3f, %6.3f)\n", w.wire.c_str(),
                  w.count, w.mean_px.x(), w.mean_px.y(), w.std_px.x(), w.std_px.y());
    text += buffer;
  }
  return text;
}

}  // namespace uscal
