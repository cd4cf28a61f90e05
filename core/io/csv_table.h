#pragma once
// The CSV dialect of uscal's own files (docs/formats.md 2.1, 2.2): comma separated, the first line
// that is not a comment is the header, lines starting with '#' are comments, blank lines are
// skipped, columns are found by name. A cell may be double-quoted ("a,b", "say ""hi""") but not
// span lines. Every accessor throws InputError naming the file, the line and the column.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uscal {

struct CsvRow {
  int line = 0;  // 1-based line in the file
  std::vector<std::string> cells;
};

class CsvTable {
 public:
  // Throws InputError on a missing header, duplicate column names, a row whose cell count
  // differs from the header's, or a broken quote.
  CsvTable(std::string_view text, std::string path);

  // The same checks on a file streamed line by line (TextLineReader: no size cap, one line in
  // memory): `visit` gets each data row with the table, which holds the header only (rows()
  // stays empty). Throws as the constructor does, and when a visitor throws.
  // The header of a file, read up to its header line (rows() empty).
  static CsvTable HeaderOf(const std::string& path);
  static void ForEachRow(const std::string& path,
                         const std::function<void(const CsvTable& table, const CsvRow& row)>& visit);

  const std::vector<CsvRow>& rows() const { return rows_; }
  const std::string& path() const { return path_; }

  // Index of a column; throws "missing column NAME" when it is required and absent.
  int Column(const std::string& name) const;
  // -1 when absent.
  int OptionalColumn(const std::string& name) const;
  // Throws "missing column(s) A, B" unless all or none of `names` are present; false if none.
  bool ColumnGroup(const std::vector<std::string>& names, std::vector<int>* columns) const;

  const std::string& Header(int column) const { return header_[column]; }
  const std::string& Text(const CsvRow& row, int column) const;
  bool IsEmpty(const CsvRow& row, int column) const;
  double Number(const CsvRow& row, int column) const;
  // A number checked for what it means (value_checks.h: PixelCoordinateProblem, ...):
  // "file:line: column u: 1e+300 px is beyond 100,000 pixels".
  double Number(const CsvRow& row, int column, std::string (*problem)(double)) const;
  long long Integer(const CsvRow& row, int column) const;

 private:
  explicit CsvTable(std::string path);  // no header yet (ForEachRow)
  // One line of the file: false for a blank line, a comment or the header (which it stores);
  // true with `row` filled for a data row.
  bool TakeLine(std::string_view line, int line_number, CsvRow* row);
  [[noreturn]] void Fail(const CsvRow& row, int column, const std::string& what) const;

  std::string path_;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

// The cell as CSV: quoted when it holds a comma, a quote or leading/trailing blanks. `text`
// must not hold a line break (see IsSingleLine).
std::string CsvCell(std::string_view text);
// False when `text` holds a line break or NUL, which no cell can.
bool IsSingleLine(std::string_view text);

}  // namespace uscal
