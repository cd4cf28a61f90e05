// The header of an .igs.nrrd as PLUS's vtkPlusNrrdSequenceIO writes it (NRRD0004, fields,
// then key:=value pairs, a blank line before the pixels).
#include "core/io/nrrd_sequence_header.h"
#include "core/io/sequence_frame_fields.h"
#include "core/io/sequence_header_keys.h"
#include "core/util/errors.h"

namespace uscal {

std::string NrrdSequenceHeaderText(const TrackedSequence& sequence, bool gzip,
                                   const std::string& path) {
  if (!IsSupportedOrientation(sequence.orientation)) {
    ThrowInputError(path, 0,
                    "orientation '" + sequence.orientation +
                        "' cannot be written (MF, MN, UF, UN, +A/D, or XX)");
  }
  const int frames = static_cast<int>(sequence.frames.size());
  std::string text =
      "NRRD0004\n# Complete NRRD file format specification at:\n"
      "# http://teem.sourceforge.net/nrrd/format.html\n# File written by uscal\n"
      "dimension: 3\nencoding: " +
      std::string(gzip ? "gz" : "raw") + "\nendian: little\n" + "kinds: " + kSequenceKinds +
      "\nsizes: " + DimSizeValue(sequence, frames) +
      "\nspace dimension: 2\nspace directions: (1,0) (0,1) none\nspace origin: (0,0)\n"
      "type: uint8\n";
  if (sequence.has_images()) {
    text += "ultrasound image orientation:=" + sequence.orientation +
            "\nultrasound image type:=BRIGHTNESS\n";
  }
  // The metafile's extra keys, except its geometry (NRRD has its own, above).
  for (const auto& [key, value] : FixedHeaderKeys(sequence, frames, false, -1, path)) {
    if (!IsInterpretedHeaderKey(key) && !IsGeometryKey(key)) text += key + ":=" + value + "\n";
  }
  for (int i = 0; i < frames; ++i) {
    for (const auto& [key, value] : FrameFieldPairs(sequence.frames[i], i, path)) {
      // PLUS's NRRD name of the image status.
      const bool status = key.size() > 12 && key.compare(key.size() - 12, 12, "_ImageStatus") == 0;
      text += (status ? key.substr(0, key.size() - 11) + "Status" : key) + ":=" + value + "\n";
    }
  }
  return text + "\n";
}

}  // namespace uscal
