#include "core/io/points_csv.h"

#include "core/io/csv_table.h"
#include "core/io/pose_columns.h"
#include "core/io/text_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

const std::vector<std::string> kTipColumns = {"TipInTracker_x", "TipInTracker_y", "TipInTracker_z"};

// The numbers of a column group in one row: all empty (nullopt) or all numbers.
std::optional<std::vector<double>> GroupNumbers(const CsvTable& table, const CsvRow& row,
                                                const std::vector<int>& columns) {
  int empty = 0;
  for (const int column : columns) empty += table.IsEmpty(row, column) ? 1 : 0;
  if (empty == static_cast<int>(columns.size())) return std::nullopt;
  std::vector<double> numbers;
  for (const int column : columns) numbers.push_back(table.Number(row, column));
  return numbers;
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

}  // namespace

TrackedPoints ParsePointsCsv(std::string_view text, const std::string& path) {
  const CsvTable table(text, path);
  const int frame = table.OptionalColumn("frame");
  const int label = table.OptionalColumn("label");
  const int u = table.Column("u");
  const int v = table.Column("v");
  std::vector<int> probe, phantom, tip;
  if (!table.ColumnGroup(PoseColumnNames("ProbeToTracker"), &probe)) {
    ThrowInputError(path, 0, "missing columns ProbeToTracker_00 ... ProbeToTracker_23 (required)");
  }
  const bool has_phantom = table.ColumnGroup(PoseColumnNames("PhantomToTracker"), &phantom);
  const bool has_tip = table.ColumnGroup(kTipColumns, &tip);

  TrackedPoints points;
  for (const CsvRow& row : table.rows()) {
    TrackedPoint point;
    if (frame >= 0 && !table.IsEmpty(row, frame)) {
      const long long index = table.Integer(row, frame);
      if (index < 0 || index > 1'000'000'000) {
        ThrowInputError(path, row.line, "column frame: " + table.Text(row, frame) + " is not a frame index");
      }
      point.frame = static_cast<int>(index);
    }
    if (label >= 0) point.label = table.Text(row, label);
    point.u = table.Number(row, u);
    point.v = table.Number(row, v);
    const std::optional<std::vector<double>> probe_numbers = GroupNumbers(table, row, probe);
    if (!probe_numbers) ThrowInputError(path, row.line, "ProbeToTracker_00 ... _23 are empty");
    point.tracker_from_probe = PoseFromRows(*probe_numbers);
    if (has_phantom) {
      if (const auto numbers = GroupNumbers(table, row, phantom)) point.tracker_from_phantom = PoseFromRows(*numbers);
    }
    if (has_tip) {
      if (const auto numbers = GroupNumbers(table, row, tip)) {
        point.tip_in_tracker = Eigen::Vector3d((*numbers)[0], (*numbers)[1], (*numbers)[2]);
      }
    }
    points.push_back(std::move(point));
  }
  return points;
}

TrackedPoints ReadPointsCsv(const std::string& path) { return ParsePointsCsv(ReadWholeFile(path), path); }

std::string PointsCsvText(const TrackedPoints& points, const std::string& path) {
  bool any_phantom = false;
  bool any_tip = false;
  for (const TrackedPoint& point : points) {
    any_phantom = any_phantom || point.tracker_from_phantom.has_value();
    any_tip = any_tip || point.tip_in_tracker.has_value();
  }
  std::vector<std::string> header = {"frame", "label", "u", "v"};
  for (const std::string& name : PoseColumnNames("ProbeToTracker")) header.push_back(name);
  if (any_phantom) {
    for (const std::string& name : PoseColumnNames("PhantomToTracker")) header.push_back(name);
  }
  if (any_tip) header.insert(header.end(), kTipColumns.begin(), kTipColumns.end());
  std::string text = Row(header);
  for (size_t i = 0; i < points.size(); ++i) {
    const TrackedPoint& point = points[i];
    if (!IsSingleLine(point.label)) {
      ThrowInputError(path, 0, "point " + std::to_string(i) + ": label holds a line break");
    }
    const std::string what = "point " + std::to_string(i);
    std::vector<std::string> cells = {point.frame >= 0 ? std::to_string(point.frame) : "",
                                      CsvCell(point.label), FormatFinite(point.u, path, what + " u"),
                                      FormatFinite(point.v, path, what + " v")};
    AddPose(point.tracker_from_probe, what + " tracker_from_probe", path, &cells);
    if (any_phantom) {
      if (point.tracker_from_phantom) {
        AddPose(*point.tracker_from_phantom, what + " tracker_from_phantom", path, &cells);
      } else {
        cells.insert(cells.end(), 12, "");
      }
    }
    if (any_tip) {
      for (int k = 0; k < 3; ++k) {
        cells.push_back(point.tip_in_tracker
                            ? FormatFinite((*point.tip_in_tracker)[k], path, what + " tip_in_tracker")
                            : "");
      }
    }
    text += Row(cells);
  }
  return text;
}

void WritePointsCsv(const TrackedPoints& points, const std::string& path) {
  WriteFileAtomically(path, PointsCsvText(points, path));
}

}  // namespace uscal
