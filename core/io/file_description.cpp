#include "core/io/file_description.h"

#include <cstdio>
#include <map>
#include <set>

#include "core/geometry/probe_from_image.h"
#include "core/io/calibration_file.h"
#include "core/io/csv_table.h"
#include "core/io/igstk_xml.h"
#include "core/io/lines_csv.h"
#include "core/io/phantom_json.h"
#include "core/io/plus_config.h"
#include "core/io/plus_transform.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_summary.h"
#include "core/io/slicer_transform_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Number(double value, const char* format = "%.6g") {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// The canonical parameters (Prager 1998, eq. 1-2) and the matrix with its frames named.
std::string CalibrationText(const Matrix34& affine) {
  const ProbeFromImage probe_from_image = ProbeFromImage::FromAffine(affine);
  const CalibrationParameters p = probe_from_image.Parameters();
  return "scales: sx " + Number(p.sx) + " mm/pixel, sy " + Number(p.sy) + " mm/pixel\n" +
         "translation: x " + Number(p.x) + " mm, y " + Number(p.y) + " mm, z " + Number(p.z) + " mm\n" +
         "angles (x-y-z fixed, canonical): alpha " + Number(Degrees(p.angles.alpha)) + " deg, beta " +
         Number(Degrees(p.angles.beta)) + " deg, gamma " + Number(Degrees(p.angles.gamma)) + " deg\n" +
         probe_from_image.MatrixText(6);
}

// Streamed: a points CSV of millions of rows costs the counts, not the rows.
std::string DescribePoints(const std::string& path) {
  long long points = 0;
  std::set<int> frames;
  std::map<std::string, long long> labels;
  long long with_phantom = 0, with_tip = 0;
  ForEachPointInCsv(path, [&](const TrackedPoint& point) {
    ++points;
    if (point.frame >= 0) frames.insert(point.frame);
    ++labels[point.label];
    with_phantom += point.tracker_from_phantom ? 1 : 0;
    with_tip += point.tip_in_tracker ? 1 : 0;
  });
  std::string out = "file: " + path + "\nformat: tracked points CSV (docs/formats.md 2.1)\n";
  out += "points: " + std::to_string(points) + "\n";
  out += "frames: " + std::to_string(frames.size()) + " distinct\n";
  out += "labels:";
  for (const auto& [label, count] : labels) out += " " + (label.empty() ? "(none)" : label) + " " + std::to_string(count);
  out += "\nwith tracker_from_phantom: " + std::to_string(with_phantom) + "\n";
  out += "with tip_in_tracker: " + std::to_string(with_tip) + "\n";
  return out;
}

std::string DescribeLines(const std::string& path, const std::string& text) {
  const LineRecords lines = ParseLinesCsv(text, path);
  int accepted = 0;
  std::map<std::string, int> reasons;
  for (const LineRecord& record : lines) {
    if (record.accepted) {
      ++accepted;
    } else {
      ++reasons[record.reason.empty() ? "(no reason)" : record.reason];
    }
  }
  std::string out = "file: " + path + "\nformat: lines CSV (docs/formats.md 2.2)\n";
  out += "frames: " + std::to_string(lines.size()) + "\n";
  out += "accepted: " + std::to_string(accepted) + "\n";
  out += "rejected: " + std::to_string(lines.size() - accepted);
  for (const auto& [reason, count] : reasons) out += ", " + reason + " " + std::to_string(count);
  return out + "\n";
}

// Any calibration file (calibration_file.h): what it says, the straightening when there was
// one, and the calibration uscal uses.
std::string DescribeCalibration(const std::string& path) {
  const CalibrationRecord record = ReadCalibrationFile(path);
  std::string out = "file: " + path + "\nformat: " + record.format_name + "\n";
  if (record.format == CalibrationFormat::kIgstk) {
    out += "description: " + record.description + "\ncomputation date: " +
           (record.date ? IgstkDate(*record.date) : std::string("not given")) +
           "\nestimation error: " + Number(record.error_mm) + " mm\n";
  } else if (record.format == CalibrationFormat::kPlus) {
    out += "error: " +
           (record.error_mm > 0 ? Number(record.error_mm) + " mm" : std::string("not given")) +
           "\ndate: " + (record.date ? PlusDate(*record.date) : std::string("not given")) + "\n";
  } else {
    out += std::string("slicer scene: ") + SlicerSceneName(*record.slicer_scene) +
           (record.slicer_scene_marked ? " (uscal's marker in the file)"
                                       : " (assumed: the file has no uscal marker)") +
           "\n";
  }
  if (record.straightening) {
    out += "warning: " + record.StraighteningWarning(path) + "\nmatrix as in the file:\n";
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 4; ++col)
        out += (col > 0 ? " " : "  ") + Number(record.file_matrix(row, col));
      out += "\n";
    }
  }
  return out + CalibrationText(record.probe_from_image);
}

std::string DescribeXml(const std::string& path, const std::string& text) {
  if (LooksLikePlusConfiguration(text)) {
    return "file: " + path + "\nformat: PLUS device-set configuration (<PlusConfiguration>)\n" +
           ParsePlusConfiguration(text, path).FullReport();
  }
  if (text.find("precomputed_transform") != std::string::npos ||
      text.find("PRECOMPUTED_TRANSFORM") != std::string::npos) {
    const PrecomputedTransform transform = ParsePrecomputedTransformXml(text, path);
    if (transform.kind == PrecomputedTransform::kAffine) return DescribeCalibration(path);
    std::string out = "file: " + path + "\nformat: IGSTK precomputed_transform XML (rigid)\n";
    out += "description: " + transform.description + "\n";
    out += "computation date: " + transform.computation_date + "\n";
    out += "estimation error: " + Number(transform.estimation_error) + " mm\n";
    return out + CalibrationText(transform.affine);
  }
  return DescribeCalibration(path);
}

std::string DescribePhantom(const std::string& path, const std::string& text) {
  const PhantomDefinition phantom = ParsePhantomDefinition(text, path);
  std::string out = "file: " + path + "\nformat: phantom definition JSON (docs/formats.md 2.3)\n";
  out += "name: " + phantom.name + "\nwires: " + std::to_string(phantom.wires.size()) + "\n";
  out += "N patterns: " + std::to_string(phantom.patterns.size()) + "\n";
  for (const Wire& wire : phantom.wires) {
    out += "  " + wire.name + ": (" + Number(wire.from.x()) + ", " + Number(wire.from.y()) + ", " +
           Number(wire.from.z()) + ") -> (" + Number(wire.to.x()) + ", " + Number(wire.to.y()) + ", " +
           Number(wire.to.z()) + ") mm, length " + Number((wire.to - wire.from).norm()) + " mm\n";
  }
  return out;
}

}  // namespace

std::string DescribeFile(const std::string& path) {
  if (EndsWith(path, ".mha") || EndsWith(path, ".mhd") || EndsWith(path, ".nrrd"))
    return SummarizeSequence(path).FullReport();
  if (IsItkTransformPath(path)) return DescribeCalibration(path);
  const bool csv = EndsWith(path, ".csv");
  const bool xml = EndsWith(path, ".xml");
  const bool json = EndsWith(path, ".json");
  if (!csv && !xml && !json) {
    ThrowInputError(path, 0,
                    "unknown kind of file (uscal info reads .igs.mha, .igs.mhd, .igs.nrrd, .csv, "
                    ".xml, .tfm, .txt, .h5, .json)");
  }
  if (csv) {
    // A lines CSV has the columns of docs/formats.md 2.2; anything else must be a points CSV.
    const CsvTable header = CsvTable::HeaderOf(path);
    const bool lines = header.OptionalColumn("accepted") >= 0 && header.OptionalColumn("consensus") >= 0;
    return lines ? DescribeLines(path, ReadTextFile(path, InputKind::kCsv)) : DescribePoints(path);
  }
  const std::string text = ReadTextFile(path);
  return xml ? DescribeXml(path, text) : DescribePhantom(path, text);
}

}  // namespace uscal
