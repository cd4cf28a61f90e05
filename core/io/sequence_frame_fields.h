#pragma once
// The per-frame fields of a PLUS tracked sequence metafile (docs/formats.md 1.1):
// `Seq_Frame%04d_<Name> = value`, shared by the reader, the writer and the recorder.
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/data/tracked_frame.h"

namespace uscal {

// Splits "Seq_Frame0012_ImageStatus" into 12 and "ImageStatus". False when the key does not
// start with "Seq_Frame"; throws InputError (naming path and line) when it does but the index
// is not the zero-padded form PLUS writes (4 or more digits) or the name is empty.
bool ParseFrameFieldKey(const std::string& key, const std::string& path, int line, int* index,
                        std::string* name);

// What one frame's fields have set so far, to catch contradictions and a status without its
// matrix.
struct FrameFieldsSeen {
  std::set<std::string> matrices;  // PLUS transform names ("ProbeToTracker")
  std::set<std::string> statuses;
  std::map<std::string, int> matrix_lines;  // where each matrix is, for messages
  int line = 0;                    // a line of this frame, for messages
};

// Applies one field to `frame`: <From>To<To>Transform (16 numbers, row-major 4x4),
// <From>To<To>TransformStatus (OK|INVALID), Timestamp, UnfilteredTimestamp, FrameNumber,
// ImageStatus; anything else is kept verbatim in frame->fields. Throws InputError naming
// path, line and key on a value that does not parse.
void ApplyFrameField(const std::string& key, const std::string& name, const std::string& value,
                     const std::string& path, int line, TrackedFrame* frame,
                     FrameFieldsSeen* seen);

// After all fields of a frame: a matrix without a status is OK (PLUS omits nothing, other
// writers may); a status without a matrix is allowed only for INVALID.
void FinishFrameFields(const FrameFieldsSeen& seen, int index, const std::string& path,
                       TrackedFrame* frame);

// The frame's fields as header lines, each ending in '\n', values printed so that they read
// back exactly. Throws InputError naming `path` for a transform or field that cannot be
// written (non-finite numbers, a name or value that would not read back).
std::string FormatFrameFields(const TrackedFrame& frame, int index, const std::string& path);
// The same as (full key, value) pairs, for the .igs.nrrd writer ("Seq_Frame0000_Timestamp").
std::vector<std::pair<std::string, std::string>> FrameFieldPairs(const TrackedFrame& frame,
                                                                 int index,
                                                                 const std::string& path);

}  // namespace uscal
