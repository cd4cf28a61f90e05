#pragma once
// The fixed (not per-frame) keys of a tracked sequence header: which ones the reader
// interprets, and the ordered list the writer and the recorder put out (PLUS's order).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/data/tracked_frame.h"

namespace uscal {

using HeaderKeys = std::vector<std::pair<std::string, std::string>>;

// Keys with a meaning for the reader (never kept in TrackedSequence::extra_header).
bool IsInterpretedHeaderKey(const std::string& key);

// MetaImage's geometry keys PLUS writes but does not use (ElementSpacing, Offset, ...).
bool IsGeometryKey(const std::string& key);

// True for an orientation uscal reads: MF, MN, UF, UN, optionally followed by A or D (PLUS's
// 3-letter forms), or XX (tracker-only). RF orientations (FM, NM, ...) are not B-mode.
bool IsSupportedOrientation(const std::string& orientation);

// ObjectType, NDims, ..., DimSize, ..., UltrasoundImageOrientation, then the sequence's extra
// header keys. Geometry keys PLUS writes but does not use (ElementSpacing, Offset, ...) take
// their value from extra_header when present. `compressed_size` < 0: no CompressedDataSize.
// Throws InputError naming `path` for an extra key that cannot be written.
HeaderKeys FixedHeaderKeys(const TrackedSequence& sequence, int frames, bool compressed,
                           std::int64_t compressed_size, const std::string& path);

std::string DimSizeValue(const TrackedSequence& sequence, int frames);

// The kinds of the three axes (x, y, frame), as PLUS writes them in .igs.mha and .igs.nrrd.
inline constexpr const char* kSequenceKinds = "domain domain list";

// "Key = Value\n".
std::string HeaderLine(const std::string& key, const std::string& value);

}  // namespace uscal
