#pragma once
// PLUS tracked sequence metafiles (docs/formats.md 1.1): .igs.mha (pixels after the header,
// ElementDataFile = LOCAL) and .igs.mhd (+ .raw or .zraw beside it), compressed or not,
// tracker-only (DimSize = 0 0 N); and PLUS's / 3D Slicer's .igs.nrrd (NRRD0004, per-frame
// key:=value fields, gzip or raw), read into the same structures. 8-bit grey only.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/data/tracked_frame.h"

namespace uscal {

class PixelBlockStream;

// What the header says (for `uscal info` and the streaming reader).
struct SequenceFileInfo {
  std::string path;
  int width = 0, height = 0;
  int frames = 0;
  std::string element_type;  // "MET_UCHAR"
  std::string orientation;   // "MFA"; empty when the header has no UltrasoundImageOrientation
  bool compressed = false;
  bool nrrd = false;         // an .igs.nrrd (NRRD header, gzip when compressed)
  std::string data_file;     // "LOCAL" or a file name (as written in the header)
  std::int64_t compressed_data_size = 0;  // CompressedDataSize, bytes; 0 when uncompressed
  std::int64_t data_offset = 0;           // where the pixels start in the data file
  std::string data_path;                  // the file that holds the pixels (path for LOCAL)
};

// Streaming reader: parses and validates the header at construction (InputError on any
// problem, before any pixel memory is allocated), then reads or inflates frame by frame, so a
// long sequence need not fit in memory.
class SequenceMetafileReader {
 public:
  explicit SequenceMetafileReader(const std::string& path);
  ~SequenceMetafileReader();
  SequenceMetafileReader(const SequenceMetafileReader&) = delete;
  SequenceMetafileReader& operator=(const SequenceMetafileReader&) = delete;

  const SequenceFileInfo& info() const { return info_; }
  // Fills `frame` (image, status, timestamps, transforms, other fields) for the next frame;
  // false after the last frame. Throws InputError on truncated/corrupt data.
  bool ReadNextFrame(TrackedFrame* frame);
  // width/height/orientation/extra_header, no frames.
  TrackedSequence sequence_header() const;

 private:
  friend TrackedSequence ReadSequenceMetafile(const std::string& path);
  friend TrackedSequence ReadSequenceMetafileWithoutPixels(const std::string& path);
  void ParseHeader();
  std::uint64_t frame_bytes() const;

  SequenceFileInfo info_;
  TrackedSequence header_;
  std::vector<TrackedFrame> frames_;  // metadata of frames not yet read (images empty)
  int next_frame_ = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> header_file_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> data_file_;
  std::unique_ptr<PixelBlockStream> pixels_;
};

// Whole file into memory: all pixels in ONE block; each frame's GrayImage points into it (no
// per-frame copies).
TrackedSequence ReadSequenceMetafile(const std::string& path);

// Poses, timestamps and fields of every frame, no pixels (every image empty; width and
// height are the file's): for commands that need only the tracking (pivot, calibration from
// lines), so that a long recording costs kilobytes per frame, not its pixels. The header is
// validated as by the full reader; the pixel data is not read.
TrackedSequence ReadSequenceMetafileWithoutPixels(const std::string& path);

struct SequenceWriteOptions {
  bool compress = true;        // one zlib stream for all pixels (.mha data or .zraw)
  int compression_level = 1;   // zlib 1 (fastest, the default: speckle barely compresses more
                               // at 9) to 9 (smallest)
  bool IsValid(std::string* why) const;
};

// .igs.mha (LOCAL data), .igs.mhd (+ .raw / .zraw beside it) or .igs.nrrd (PLUS's NRRD
// form, gzip or raw, pixels after the header), atomic (AtomicFileWriter).
// Frames with an empty image get a blank pixel slot. Throws InputError on a path with another
// extension, frames of the wrong size, or values that cannot be written.
void WriteSequenceMetafile(const TrackedSequence& sequence, const std::string& path,
                           const SequenceWriteOptions& options = {});

}  // namespace uscal
