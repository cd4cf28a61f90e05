#pragma once
// The text header of a PLUS / 3D Slicer Sequences .igs.nrrd (NRRD0004): "field: value"
// lines (dimension, type, encoding, sizes, kinds, ...) and "key:=value" pairs (the
// ultrasound image orientation and the per-frame fields Seq_Frame0000_<Name>:=value), ended
// by a blank line after which the pixels of a file without "data file" start.
#include <cstdio>
#include <string>

#include "core/data/tracked_frame.h"
#include "core/io/metafile_header.h"

namespace uscal {

// True when `file` starts with "NRRD" (it is rewound to its start either way).
bool StartsWithNrrdMagic(std::FILE* file);

// Reads the header and gives it as the metafile keys the sequence reader interprets:
// NDims, DimSize, ElementType = MET_UCHAR, CompressedData (encoding gz), BinaryData,
// UltrasoundImageOrientation, the frame fields (PLUS's nrrd "Status" is the metafile's
// "ImageStatus"), other key:=value pairs, and ElementDataFile (LOCAL or the data file) last.
// Throws InputError naming the file, line and field on anything uscal cannot read: another
// dimension, type, encoding or kinds, a byte or line skip, a field given twice, a header that
// ends before its blank line.
MetafileHeader ReadNrrdSequenceHeader(std::FILE* file, const std::string& path);

// The header an .igs.nrrd of `sequence` starts with, ending with its blank line: PLUS's fields
// (dimension 3, kinds domain domain list, type uint8, encoding gz or raw) and key:=value pairs.
// Throws InputError naming `path` for values that cannot be written.
std::string NrrdSequenceHeaderText(const TrackedSequence& sequence, bool gzip,
                                   const std::string& path);

}  // namespace uscal
