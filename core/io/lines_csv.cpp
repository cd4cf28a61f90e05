#include "core/io/lines_csv.h"

#include "core/io/csv_table.h"
#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

const std::vector<std::string> kEndColumns = {"x1", "y1", "x2", "y2"};

int CountCell(const CsvTable& table, const CsvRow& row, int column, const std::string& name) {
  const long long count = table.Integer(row, column);
  if (count < 0 || count > 2'000'000'000) {
    ThrowInputError(table.path(), row.line,
                    "column " + name + ": " + table.Text(row, column) + " is not a count");
  }
  return static_cast<int>(count);
}

}  // namespace

LineRecords ParseLinesCsv(std::string_view text, const std::string& path) {
  const CsvTable table(text, path);
  const int frame = table.Column("frame");
  const int accepted = table.Column("accepted");
  std::vector<int> ends;
  for (const std::string& name : kEndColumns) ends.push_back(table.Column(name));
  const int consensus = table.Column("consensus");
  const int m = table.Column("m");
  const int reason = table.Column("reason");

  LineRecords records;
  for (const CsvRow& row : table.rows()) {
    LineRecord record;
    const long long index = table.Integer(row, frame);
    if (index < 0 || index > 1'000'000'000) {
      ThrowInputError(path, row.line, "column frame: " + table.Text(row, frame) + " is not a frame index");
    }
    record.frame = static_cast<int>(index);
    const std::string& flag = table.Text(row, accepted);
    if (flag != "0" && flag != "1") {
      ThrowInputError(path, row.line, "column accepted: expected 1 or 0, found '" + flag + "'");
    }
    record.accepted = flag == "1";
    int empty_ends = 0;
    for (const int column : ends) empty_ends += table.IsEmpty(row, column) ? 1 : 0;
    if (empty_ends != 0 && empty_ends != 4) {
      ThrowInputError(path, row.line, "x1, y1, x2, y2 must all be numbers or all be empty");
    }
    record.has_line = empty_ends == 0;
    if (record.has_line) {
      record.x1 = table.Number(row, ends[0], PixelCoordinateProblem);
      record.y1 = table.Number(row, ends[1], PixelCoordinateProblem);
      record.x2 = table.Number(row, ends[2], PixelCoordinateProblem);
      record.y2 = table.Number(row, ends[3], PixelCoordinateProblem);
    }
    if (record.accepted && !record.has_line) {
      ThrowInputError(path, row.line, "accepted is 1 but the line's ends are empty");
    }
    record.consensus = CountCell(table, row, consensus, "consensus");
    record.m = CountCell(table, row, m, "m");
    record.reason = table.Text(row, reason);
    records.push_back(std::move(record));
  }
  if (records.empty()) ThrowInputError(path, 0, "no lines: the file has a header but no rows");
  return records;
}

LineRecords ReadLinesCsv(const std::string& path) { return ParseLinesCsv(ReadTextFile(path, InputKind::kCsv), path); }

std::string LinesCsvHeader() { return "frame,accepted,x1,y1,x2,y2,consensus,m,reason\n"; }

std::string LinesCsvRow(const LineRecord& record, const std::string& path) {
  const std::string what = "line of frame " + std::to_string(record.frame);
  if (!IsSingleLine(record.reason)) ThrowInputError(path, 0, what + ": reason holds a line break");
  if (record.accepted && !record.has_line) ThrowInputError(path, 0, what + ": accepted without a line");
  std::string text = std::to_string(record.frame) + "," + (record.accepted ? "1" : "0");
  for (const double end : {record.x1, record.y1, record.x2, record.y2}) {
    text += "," + (record.has_line ? FormatFinite(end, path, what) : std::string());
  }
  return text + "," + std::to_string(record.consensus) + "," + std::to_string(record.m) + "," +
         CsvCell(record.reason) + "\n";
}

std::string LinesCsvText(const LineRecords& lines, const std::string& path) {
  std::string text = LinesCsvHeader();
  for (const LineRecord& record : lines) text += LinesCsvRow(record, path);
  return text;
}

void WriteLinesCsv(const LineRecords& lines, const std::string& path) {
  WriteFileAtomically(path, LinesCsvText(lines, path));
}

}  // namespace uscal
