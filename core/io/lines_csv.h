#pragma once
// The lines CSV of `uscal detect-lines --out` (docs/formats.md 2.2):
// frame,accepted,x1,y1,x2,y2,consensus,m,reason, one row per frame. Columns by name.
#include <string>
#include <string_view>

#include "core/data/line_record.h"

namespace uscal {

// Throws InputError (file, line, column, what) on missing columns or cells that do not parse.
LineRecords ReadLinesCsv(const std::string& path);
LineRecords ParseLinesCsv(std::string_view text, const std::string& path);

// Atomic. The line's ends are empty cells for a record without a line.
void WriteLinesCsv(const LineRecords& lines, const std::string& path);
std::string LinesCsvText(const LineRecords& lines, const std::string& path);
// The header line and one row (with its line break), for files written row by row.
std::string LinesCsvHeader();
std::string LinesCsvRow(const LineRecord& record, const std::string& path);

}  // namespace uscal
