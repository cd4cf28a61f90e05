#pragma once
// The tracked points CSV (docs/formats.md 2.1): one row per image point with the poses it was seen
// with. Columns by name, order free, unknown columns ignored.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "core/data/tracked_point.h"

namespace uscal {

// Throws InputError (file, line, column, what) on missing columns or cells that do not parse.
TrackedPoints ReadPointsCsv(const std::string& path);
// The same from text already in memory; `path` names it in messages.
TrackedPoints ParsePointsCsv(std::string_view text, const std::string& path);
// The same checks with the file streamed, one row in memory at a time and no size cap: for
// files of millions of rows that need not be held (uscal info).
void ForEachPointInCsv(const std::string& path, const std::function<void(const TrackedPoint& point)>& visit);

// Columns frame, label, u, v, ProbeToTracker_00.._23, then PhantomToTracker_00.._23 and
// TipInTracker_x,y,z when any point has them (cells empty for points without). Atomic.
void WritePointsCsv(const TrackedPoints& points, const std::string& path);
std::string PointsCsvText(const TrackedPoints& points, const std::string& path);

// The same row by row, for a file written as points arrive (the live calibration's
// observations, csv_appender.h): the optional column groups are chosen up front.
struct PointsCsvLayout {
  bool phantom = false;  // PhantomToTracker_00.._23 (empty cells for a point without)
  bool tip = false;      // TipInTracker_x,y,z
};
std::string PointsCsvHeader(const PointsCsvLayout& layout);
// One line; `index` names the point in messages. Throws InputError for a label with a line
// break or a value that is not finite.
std::string PointsCsvRow(const TrackedPoint& point, const PointsCsvLayout& layout,
                         const std::string& path, size_t index);

}  // namespace uscal
