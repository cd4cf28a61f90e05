#include "core/io/csv_table.h"

#include <algorithm>

#include "core/io/text_fields.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

// Splits one line into cells; false on an unterminated quote.
bool SplitCsvLine(std::string_view line, std::vector<std::string>* cells) {
  cells->clear();
  std::string cell;
  bool quoted = false;
  bool was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && Trim(cell).empty()) {
      quoted = true;
      was_quoted = true;
      cell.clear();
    } else if (c == ',') {
      cells->push_back(was_quoted ? cell : std::string(Trim(cell)));
      cell.clear();
      was_quoted = false;
    } else {
      cell += c;
    }
  }
  if (quoted) return false;
  cells->push_back(was_quoted ? cell : std::string(Trim(cell)));
  return true;
}

}  // namespace

CsvTable::CsvTable(std::string_view text, std::string path) : path_(std::move(path)) {
  int line_number = 0;
  size_t start = 0;
  CsvRow row;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (TakeLine(line, ++line_number, &row)) rows_.push_back(std::move(row));
  }
  if (header_.empty()) ThrowInputError(path_, 0, "no header line (empty file?)");
}

CsvTable::CsvTable(std::string path) : path_(std::move(path)) {}

void CsvTable::ForEachRow(const std::string& path,
                          const std::function<void(const CsvTable& table, const CsvRow& row)>& visit) {
  CsvTable table{std::string(path)};
  TextLineReader reader(path);
  std::string line;
  CsvRow row;
  while (reader.Next(&line)) {
    if (table.TakeLine(line, reader.line_number(), &row)) visit(table, row);
  }
  if (table.header_.empty()) ThrowInputError(path, 0, "no header line (empty file?)");
}

CsvTable CsvTable::HeaderOf(const std::string& path) {
  CsvTable table{std::string(path)};
  TextLineReader reader(path);
  std::string line;
  CsvRow row;
  while (table.header_.empty() && reader.Next(&line)) table.TakeLine(line, reader.line_number(), &row);
  if (table.header_.empty()) ThrowInputError(path, 0, "no header line (empty file?)");
  return table;
}

bool CsvTable::TakeLine(std::string_view line, int line_number, CsvRow* row) {
  const std::string_view trimmed = Trim(line);
  if (trimmed.empty() || trimmed[0] == '#') return false;
  if (line.find('\0') != std::string_view::npos) {
    ThrowInputError(path_, line_number, "binary data in a CSV file");
  }
  row->line = line_number;
  if (!SplitCsvLine(line, &row->cells)) {
    ThrowInputError(path_, line_number, "unterminated quote (a cell may not span lines)");
  }
  if (header_.empty()) {
    header_ = std::move(row->cells);
    for (size_t i = 0; i < header_.size(); ++i) {
      if (header_[i].empty()) {
        ThrowInputError(path_, line_number, "header column " + std::to_string(i + 1) + " has no name");
      }
      if (std::find(header_.begin(), header_.begin() + i, header_[i]) != header_.begin() + i) {
        ThrowInputError(path_, line_number, "column " + header_[i] + " appears twice in the header");
      }
    }
    return false;
  }
  if (row->cells.size() != header_.size()) {
    ThrowInputError(path_, line_number,
                    std::to_string(row->cells.size()) + " cells but the header has " +
                        std::to_string(header_.size()) + " columns");
  }
  return true;
}

int CsvTable::OptionalColumn(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? -1 : static_cast<int>(it - header_.begin());
}

int CsvTable::Column(const std::string& name) const {
  const int column = OptionalColumn(name);
  if (column < 0) ThrowInputError(path_, 0, "missing column " + name);
  return column;
}

bool CsvTable::ColumnGroup(const std::vector<std::string>& names, std::vector<int>* columns) const {
  columns->clear();
  std::string missing;
  for (const std::string& name : names) {
    columns->push_back(OptionalColumn(name));
    if (columns->back() < 0) missing += (missing.empty() ? "" : ", ") + name;
  }
  if (missing.empty()) return true;
  if (std::all_of(columns->begin(), columns->end(), [](int c) { return c < 0; })) return false;
  ThrowInputError(path_, 0, "missing column(s) " + missing + " (give all of " + names.front() +
                                " ... " + names.back() + " or none)");
}

void CsvTable::Fail(const CsvRow& row, int column, const std::string& what) const {
  ThrowInputError(path_, row.line, "column " + header_[column] + ": " + what);
}

const std::string& CsvTable::Text(const CsvRow& row, int column) const { return row.cells[column]; }

bool CsvTable::IsEmpty(const CsvRow& row, int column) const { return row.cells[column].empty(); }

double CsvTable::Number(const CsvRow& row, int column) const {
  const std::optional<double> number = ParseFiniteDouble(row.cells[column]);
  if (!number) Fail(row, column, "'" + row.cells[column] + "' is not a finite number");
  return *number;
}

double CsvTable::Number(const CsvRow& row, int column, std::string (*problem)(double)) const {
  const double number = Number(row, column);
  if (const std::string why = problem(number); !why.empty()) Fail(row, column, why);
  return number;
}

long long CsvTable::Integer(const CsvRow& row, int column) const {
  const std::optional<long long> number = ParseInteger(row.cells[column]);
  if (!number) Fail(row, column, "'" + row.cells[column] + "' is not an integer");
  return *number;
}

bool IsSingleLine(std::string_view text) {
  return text.find_first_of(std::string_view("\n\r\0", 3)) == std::string_view::npos;
}

std::string CsvCell(std::string_view text) {
  const bool needs_quotes = text.find_first_of(",\"") != std::string_view::npos ||
                            Trim(text).size() != text.size() || (!text.empty() && text[0] == '#');
  if (!needs_quotes) return std::string(text);
  std::string cell = "\"";
  for (const char c : text) {
    if (c == '"') cell += '"';
    cell += c;
  }
  return cell + "\"";
}

}  // namespace uscal
