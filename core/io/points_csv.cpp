#include "core/io/points_csv.h"

#include "core/io/csv_table.h"
#include "core/io/pose_columns.h"
#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

const std::vector<std::string> kTipColumns = {"TipInTracker_x", "TipInTracker_y", "TipInTracker_z"};

// True when every cell of a column group is empty in this row (the group is absent there).
bool GroupEmpty(const CsvTable& table, const CsvRow& row, const std::vector<int>& columns) {
  for (const int column : columns) {
    if (!table.IsEmpty(row, column)) return false;
  }
  return true;
}

std::string Row(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i > 0 ? "," : "") + cells[i];
  return line + "\n";
}

void AddPose(const Eigen::Matrix4d& pose, const std::string& what, const std::string& path,
             std::vector<std::string>* cells) {
  for (int i = 0; i < 12; ++i) cells->push_back(FormatFinite(pose(i / 4, i % 4), path, what));
}


// The columns of a points CSV, found once from its header.
struct PointsCsvColumns {
  explicit PointsCsvColumns(const CsvTable& table)
      : frame(table.OptionalColumn("frame")),
        label(table.OptionalColumn("label")),
        u(table.Column("u")),
        v(table.Column("v")) {
    if (!table.ColumnGroup(PoseColumnNames("ProbeToTracker"), &probe)) {
      ThrowInputError(table.path(), 0, "missing columns ProbeToTracker_00 ... ProbeToTracker_23 (required)");
    }
    has_phantom = table.ColumnGroup(PoseColumnNames("PhantomToTracker"), &phantom);
    has_tip = table.ColumnGroup(kTipColumns, &tip);
  }
  int frame, label, u, v;
  std::vector<int> probe, phantom, tip;
  bool has_phantom = false, has_tip = false;
};

TrackedPoint PointOfRow(const PointsCsvColumns& columns, const CsvTable& table, const CsvRow& row) {
  TrackedPoint point;
  if (columns.frame >= 0 && !table.IsEmpty(row, columns.frame)) {
    const long long index = table.Integer(row, columns.frame);
    if (index < 0 || index > 1'000'000'000) {
      ThrowInputError(table.path(), row.line, "column frame: " + table.Text(row, columns.frame) + " is not a frame index");
    }
    point.frame = static_cast<int>(index);
  }
  if (columns.label >= 0) point.label = table.Text(row, columns.label);
  point.u = table.Number(row, columns.u, PixelCoordinateProblem);
  point.v = table.Number(row, columns.v, PixelCoordinateProblem);
  if (GroupEmpty(table, row, columns.probe)) {
    ThrowInputError(table.path(), row.line, "ProbeToTracker_00 ... _23 are empty");
  }
  point.tracker_from_probe = CheckedPose(table, row, columns.probe);
  if (columns.has_phantom && !GroupEmpty(table, row, columns.phantom)) {
    point.tracker_from_phantom = CheckedPose(table, row, columns.phantom);
  }
  if (columns.has_tip && !GroupEmpty(table, row, columns.tip)) {
    Eigen::Vector3d tip_mm;
    for (int k = 0; k < 3; ++k) tip_mm[k] = table.Number(row, columns.tip[k], PositionProblem);
    point.tip_in_tracker = tip_mm;
  }
  return point;
}

[[noreturn]] void FailNoPoints(const std::string& path) {
  ThrowInputError(path, 0, "no points: the file has a header but no rows");
}

}  // namespace

TrackedPoints ParsePointsCsv(std::string_view text, const std::string& path) {
  const CsvTable table(text, path);
  const PointsCsvColumns columns(table);
  TrackedPoints points;
  for (const CsvRow& row : table.rows()) points.push_back(PointOfRow(columns, table, row));
  if (points.empty()) FailNoPoints(path);
  return points;
}

void ForEachPointInCsv(const std::string& path, const std::function<void(const TrackedPoint& point)>& visit) {
  std::optional<PointsCsvColumns> columns;
  CsvTable::ForEachRow(path, [&](const CsvTable& table, const CsvRow& row) {
    if (!columns) columns.emplace(table);
    visit(PointOfRow(*columns, table, row));
  });
  if (!columns) {
    PointsCsvColumns header_check(CsvTable::HeaderOf(path));  // a missing column first
    FailNoPoints(path);
  }
}

TrackedPoints ReadPointsCsv(const std::string& path) { return ParsePointsCsv(ReadTextFile(path, InputKind::kCsv), path); }

std::string PointsCsvHeader(const PointsCsvLayout& layout) {
  std::vector<std::string> header = {"frame", "label", "u", "v"};
  for (const std::string& name : PoseColumnNames("ProbeToTracker")) header.push_back(name);
  if (layout.phantom) {
    for (const std::string& name : PoseColumnNames("PhantomToTracker")) header.push_back(name);
  }
  if (layout.tip) header.insert(header.end(), kTipColumns.begin(), kTipColumns.end());
  return Row(header);
}

std::string PointsCsvRow(const TrackedPoint& point, const PointsCsvLayout& layout,
                         const std::string& path, size_t index) {
  const std::string what = "point " + std::to_string(index);
  if (!IsSingleLine(point.label)) ThrowInputError(path, 0, what + ": label holds a line break");
  std::vector<std::string> cells = {point.frame >= 0 ? std::to_string(point.frame) : "",
                                    CsvCell(point.label), FormatFinite(point.u, path, what + " u"),
                                    FormatFinite(point.v, path, what + " v")};
  AddPose(point.tracker_from_probe, what + " tracker_from_probe", path, &cells);
  if (layout.phantom) {
    if (point.tracker_from_phantom) {
      AddPose(*point.tracker_from_phantom, what + " tracker_from_phantom", path, &cells);
    } else {
      cells.insert(cells.end(), 12, "");
    }
  }
  if (layout.tip) {
    for (int k = 0; k < 3; ++k) {
      cells.push_back(point.tip_in_tracker
                          ? FormatFinite((*point.tip_in_tracker)[k], path, what + " tip_in_tracker")
                          : "");
    }
  }
  return Row(cells);
}

std::string PointsCsvText(const TrackedPoints& points, const std::string& path) {
  PointsCsvLayout layout;
  for (const TrackedPoint& point : points) {
    layout.phantom = layout.phantom || point.tracker_from_phantom.has_value();
    layout.tip = layout.tip || point.tip_in_tracker.has_value();
  }
  std::string text = PointsCsvHeader(layout);
  for (size_t i = 0; i < points.size(); ++i) text += PointsCsvRow(points[i], layout, path, i);
  return text;
}

void WritePointsCsv(const TrackedPoints& points, const std::string& path) {
  WriteFileAtomically(path, PointsCsvText(points, path));
}

}  // namespace uscal
