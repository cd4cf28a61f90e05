#pragma once
// Incremental recording of a tracked sequence (used by devices/ for `uscal record`). After
// every AddFrame() returns, the .igs.mha on disk is a complete, readable sequence of the frames
// so far, so a crash of the app or a device loses nothing already received.
//
// Layout: an uncompressed .igs.mha whose header region has a reserved size. It holds the fixed
// keys, the per-frame fields of frames 0..n-1, `DimSize = W H n`, then `ReservedHeaderSpace =`
// followed by spaces up to the last line, `ElementDataFile = LOCAL`; the pixels start at the
// end of the region. (The padding has a line of its own because VTK's MetaIO fails on a numeric
// line with long trailing padding but reads an empty value padded with spaces; our reader drops
// the key.) Adding a frame writes its pixels after the others, then, in ONE write over the old
// DimSize line: the frame's fields, the new DimSize line and `ReservedHeaderSpace =`. The old
// text there is shorter, so only spaces remain after it. Before that write the file is the old
// sequence (pixels past the data are ignored), after it the new one. When the region is full
// the whole file is rewritten with twice the room to a temporary file renamed over it
// (amortised O(n)).
#include <cstdint>
#include <string>

#include "core/data/tracked_frame.h"

namespace uscal {

class SequenceRecorder {
 public:
  // Creates (or replaces) `path`, a valid sequence of 0 frames. Throws InputError if it cannot.
  SequenceRecorder(const std::string& path, int width, int height, std::string orientation = "MF");
  ~SequenceRecorder();
  SequenceRecorder(const SequenceRecorder&) = delete;
  SequenceRecorder& operator=(const SequenceRecorder&) = delete;

  // Throws InputError on an image of the wrong size or a failed write (the file then still
  // holds the frames before this one).
  void AddFrame(const TrackedFrame& frame);
  int frames_written() const { return frames_; }
  // Final tidy-up (fsync, close); the file was already valid before. AddFrame() does not
  // fsync (the data is in the kernel's cache, which survives a crash of the process, not a
  // power cut).
  void Close();

 private:
  void WriteAt(std::uint64_t offset, const void* data, std::size_t size);
  // "DimSize = W H n\nReservedHeaderSpace =", what the commit write ends with.
  std::string DimSizeLines(int frames) const;
  // DimSizeLines(frames) + padding + "\nElementDataFile = LOCAL\n", ending at the region's end.
  std::string DimSizeTail(int frames, std::size_t start) const;
  // Rewrites the file (header, then the pixels copied from the current file) with a header
  // region of `capacity` bytes, to a temporary file renamed over the current one.
  void Rewrite(std::size_t capacity);

  std::string path_;
  TrackedSequence header_;       // width, height, orientation; no frames
  std::string fixed_text_;       // the fixed keys (no DimSize), as written
  std::string frame_text_;       // per-frame fields of all frames so far
  std::size_t capacity_ = 0;     // bytes of the header region; pixels start here
  int frames_ = 0;
  int fd_ = -1;
};

}  // namespace uscal
