#pragma once
// Reads the pixel block of a metafile, raw or as ONE zlib stream (docs/formats.md 1.1), straight
// into the caller's memory: no intermediate copy of the decompressed pixels.
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace uscal {

class PixelBlockStream {
 public:
  // `file` is positioned by the stream itself at `offset`. `compressed_size` bytes of zlib
  // data from `offset` when compressed; `total_bytes` is what DimSize promises.
  PixelBlockStream(std::FILE* file, std::string path, std::int64_t offset, bool compressed,
                   std::int64_t compressed_size, std::uint64_t total_bytes);
  ~PixelBlockStream();
  PixelBlockStream(const PixelBlockStream&) = delete;
  PixelBlockStream& operator=(const PixelBlockStream&) = delete;

  // Fills dest[0, size) with the next pixels. Throws InputError on truncated or corrupt data.
  void Read(std::uint8_t* dest, std::size_t size);
  // After the last Read: throws InputError if the compressed stream holds more pixels than
  // DimSize says, or does not end properly.
  void ExpectEnd();

 private:
  void Inflate(std::uint8_t* dest, std::size_t size);
  bool RefillInput();   // false when no compressed byte is left
  void InflateStep();   // one inflate() call; throws on corrupt data
  [[noreturn]] void Fail(const std::string& what) const;

  std::FILE* file_;
  std::string path_;
  bool compressed_;
  std::uint64_t total_bytes_;
  std::uint64_t delivered_ = 0;       // bytes handed out by completed Read() calls
  std::int64_t compressed_left_ = 0;
  bool stream_ended_ = false;
  z_stream zlib_{};
  bool zlib_open_ = false;
  std::vector<std::uint8_t> input_;
};

}  // namespace uscal
