#include "core/io/sequence_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/io/sequence_frame_fields.h"
#include "core/io/sequence_header_keys.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

const std::string kDataLine = "\nElementDataFile = LOCAL\n";
// Room for the fields of about a hundred frames before the first rewrite.
constexpr std::size_t kInitialCapacity = 64 * 1024;
// Pixels are copied between files in pieces of this size during a rewrite.
constexpr std::size_t kCopyChunkBytes = 4 * 1024 * 1024;

}  // namespace

SequenceRecorder::SequenceRecorder(const std::string& path, int width, int height,
                                   std::string orientation)
    : path_(path) {
  if (width < 0 || height < 0 || (width == 0) != (height == 0) || width > 65536 ||
      height > 65536) {
    ThrowInputError(path, 0, "cannot record images of " + std::to_string(width) + " x " +
                                 std::to_string(height) + " pixels");
  }
  header_.width = width;
  header_.height = height;
  // PLUS writes XX for a tracker-only file, whatever orientation the (absent) video had.
  header_.orientation = width == 0 ? "XX" : std::move(orientation);
  for (const auto& [key, value] : FixedHeaderKeys(header_, 0, false, -1, path)) {
    if (key != "DimSize") fixed_text_ += HeaderLine(key, value);
  }
  std::size_t capacity = kInitialCapacity;
  while (capacity < 2 * (fixed_text_.size() + DimSizeTail(0, 0).size())) capacity *= 2;
  Rewrite(capacity);
}

SequenceRecorder::~SequenceRecorder() {
  if (fd_ >= 0) ::close(fd_);
}

std::string SequenceRecorder::DimSizeLines(int frames) const {
  return "DimSize = " + DimSizeValue(header_, frames) + "\nReservedHeaderSpace =";
}

std::string SequenceRecorder::DimSizeTail(int frames, std::size_t start) const {
  const std::string line = DimSizeLines(frames);
  const std::size_t used = start + line.size() + kDataLine.size();
  return line + std::string(capacity_ > used ? capacity_ - used : 0, ' ') + kDataLine;
}

void SequenceRecorder::WriteAt(std::uint64_t offset, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t written = ::pwrite(fd_, bytes, size, static_cast<off_t>(offset));
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      ThrowInputError(path_, 0, std::string("recording write failed: ") + std::strerror(errno));
    }
    bytes += written;
    offset += static_cast<std::uint64_t>(written);
    size -= static_cast<std::size_t>(written);
  }
}

void SequenceRecorder::Rewrite(std::size_t capacity) {
  const std::size_t old_capacity = capacity_;
  capacity_ = capacity;
  const std::size_t start = fixed_text_.size() + frame_text_.size();
  AtomicFileWriter writer(path_);
  writer.Write(fixed_text_ + frame_text_ + DimSizeTail(frames_, start));
  const std::uint64_t pixel_bytes =
      static_cast<std::uint64_t>(header_.width) * header_.height * static_cast<std::uint64_t>(frames_);
  std::vector<char> chunk(pixel_bytes > 0 ? kCopyChunkBytes : 0);
  for (std::uint64_t done = 0; done < pixel_bytes;) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(chunk.size(), pixel_bytes - done));
    const ssize_t got = ::pread(fd_, chunk.data(), want, static_cast<off_t>(old_capacity + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) ThrowInputError(path_, 0, "cannot read back recorded pixels");
    writer.Write(chunk.data(), static_cast<std::size_t>(got));
    done += static_cast<std::uint64_t>(got);
  }
  writer.Commit();
  if (fd_ >= 0) ::close(fd_);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) ThrowInputError(path_, 0, std::string("cannot reopen recording: ") + std::strerror(errno));
}

void SequenceRecorder::AddFrame(const TrackedFrame& frame) {
  if (fd_ < 0) ThrowInputError(path_, 0, "recording is closed");
  const std::size_t frame_bytes = static_cast<std::size_t>(header_.width) * header_.height;
  if (!frame.image.empty() && (frame.image.width() != header_.width || frame.image.height() != header_.height)) {
    ThrowInputError(path_, 0, "frame " + std::to_string(frames_) + " is " +
                                  std::to_string(frame.image.width()) + " x " +
                                  std::to_string(frame.image.height()) + " but the recording is " +
                                  std::to_string(header_.width) + " x " + std::to_string(header_.height));
  }
  const std::string fields = FormatFrameFields(frame, frames_, path_);
  const std::size_t start = fixed_text_.size() + frame_text_.size();
  const std::string dim_lines = DimSizeLines(frames_ + 1);
  const std::size_t needed = start + fields.size() + dim_lines.size() + kDataLine.size();
  if (needed > capacity_) {
    std::size_t capacity = capacity_;
    while (capacity < needed) capacity *= 2;
    Rewrite(capacity);
  }
  // Pixels first: bytes past the pixel block of the frames in DimSize are ignored by readers.
  if (frame_bytes > 0) {
    const std::uint64_t offset = capacity_ + static_cast<std::uint64_t>(frames_) * frame_bytes;
    if (frame.image.empty()) {
      WriteAt(offset, std::vector<std::uint8_t>(frame_bytes, 0).data(), frame_bytes);
    } else {
      WriteAt(offset, frame.image.data(), frame_bytes);
    }
  }
  // Then the commit: the new fields and DimSize lines in one write, over the old DimSize lines
  // (the new text is longer, so none of the old is left) and part of the padding.
  WriteAt(start, (fields + dim_lines).data(), fields.size() + dim_lines.size());
  frame_text_ += fields;
  ++frames_;
}

void SequenceRecorder::Close() {
  if (fd_ < 0) return;
  const bool synced = ::fsync(fd_) == 0;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) ThrowInputError(path_, 0, std::string("recording close failed: ") + std::strerror(errno));
}

}  // namespace uscal
