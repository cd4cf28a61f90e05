#include "core/io/pixel_block_stream.h"

#include <algorithm>
#include <limits>

#include "core/util/errors.h"

namespace uscal {

namespace {
// Large enough that the inflate loop, not the reads, sets the pace.
constexpr std::size_t kInputChunkBytes = std::size_t{1} << 20;
}  // namespace

PixelBlockStream::PixelBlockStream(std::FILE* file, std::string path, std::int64_t offset,
                                   bool compressed, std::int64_t compressed_size,
                                   std::uint64_t total_bytes)
    : file_(file),
      path_(std::move(path)),
      compressed_(compressed),
      total_bytes_(total_bytes),
      compressed_left_(compressed_size) {
  if (offset > std::numeric_limits<long>::max() || std::fseek(file_, offset, SEEK_SET) != 0) {
    Fail("cannot seek to the pixel data");
  }
  if (compressed_) {
    // 15 + 32: zlib or gzip framing, told apart by the stream's header (a metafile's
    // CompressedData is zlib, an .igs.nrrd's "encoding: gz" is gzip).
    if (inflateInit2(&zlib_, 15 + 32) != Z_OK) Fail("cannot start zlib");
    zlib_open_ = true;
    input_.resize(static_cast<std::size_t>(std::min<std::int64_t>(
        std::max<std::int64_t>(compressed_size, 1), kInputChunkBytes)));
  }
}

PixelBlockStream::~PixelBlockStream() {
  if (zlib_open_) inflateEnd(&zlib_);
}

void PixelBlockStream::Fail(const std::string& what) const { ThrowInputError(path_, 0, what); }

void PixelBlockStream::Read(std::uint8_t* dest, std::size_t size) {
  if (size > total_bytes_ - delivered_) Fail("internal: read past the pixel block");
  if (compressed_) {
    Inflate(dest, size);
  } else if (std::fread(dest, 1, size, file_) != size) {
    Fail("pixel data ends early (file truncated?): DimSize needs " +
         std::to_string(total_bytes_) + " bytes");
  }
  delivered_ += size;
}

bool PixelBlockStream::RefillInput() {
  if (zlib_.avail_in > 0) return true;
  const std::size_t want = static_cast<std::size_t>(
      std::min<std::int64_t>(compressed_left_, static_cast<std::int64_t>(input_.size())));
  const std::size_t got = want > 0 ? std::fread(input_.data(), 1, want, file_) : 0;
  compressed_left_ -= static_cast<std::int64_t>(got);
  zlib_.next_in = input_.data();
  zlib_.avail_in = static_cast<uInt>(got);
  return got > 0;
}

void PixelBlockStream::InflateStep() {
  const int status = inflate(&zlib_, Z_NO_FLUSH);
  if (status == Z_STREAM_END) {
    stream_ended_ = true;
  } else if (status != Z_OK) {
    Fail(std::string("compressed pixel data is corrupt (zlib: ") +
         (zlib_.msg != nullptr ? zlib_.msg : "error " + std::to_string(status)) + ")");
  }
}

void PixelBlockStream::Inflate(std::uint8_t* dest, std::size_t size) {
  const std::uint8_t* const start = dest;
  // zlib counts in uInt: feed the output in pieces it can count.
  while (size > 0) {
    const uInt piece = static_cast<uInt>(std::min<std::size_t>(size, std::size_t{1} << 30));
    zlib_.next_out = dest;
    zlib_.avail_out = piece;
    while (zlib_.avail_out > 0) {
      if (stream_ended_) {
        const std::uint64_t got = delivered_ + static_cast<std::uint64_t>(dest - start) + (piece - zlib_.avail_out);
        Fail("compressed pixel data holds only " + std::to_string(got) + " of the " +
             std::to_string(total_bytes_) + " bytes DimSize needs");
      }
      if (!RefillInput()) {
        Fail("compressed pixel data ends early (truncated?): CompressedDataSize or the file "
             "ends before the " + std::to_string(total_bytes_) + " bytes DimSize needs");
      }
      InflateStep();
    }
    dest += piece;
    size -= piece;
  }
}

void PixelBlockStream::ExpectEnd() {
  if (!compressed_ || stream_ended_ || total_bytes_ == 0) return;
  // The stream must end here: one more byte of output means DimSize is too small.
  std::uint8_t extra = 0;
  zlib_.next_out = &extra;
  zlib_.avail_out = 1;
  while (!stream_ended_ && zlib_.avail_out == 1) {
    if (!RefillInput()) Fail("compressed pixel data does not end properly (truncated zlib stream)");
    InflateStep();
  }
  if (zlib_.avail_out == 0) {
    Fail("compressed pixel data holds more than the " + std::to_string(total_bytes_) +
         " bytes DimSize says");
  }
}

}  // namespace uscal
