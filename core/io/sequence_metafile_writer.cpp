// Writing of PLUS tracked sequence metafiles (docs/formats.md 1.1) and .igs.nrrd, in PLUS's key
// order, through AtomicFileWriter so that a failed write never leaves a partial file.
#include <zlib.h>

#include <vector>

#include "core/io/nrrd_sequence_header.h"
#include "core/io/sequence_frame_fields.h"
#include "core/io/sequence_header_keys.h"
#include "core/io/sequence_metafile.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The frame's pixels, or a blank slot for a frame without an image.
class FramePixels {
 public:
  FramePixels(const TrackedSequence& sequence, const std::string& path)
      : sequence_(sequence), path_(path),
        blank_(static_cast<size_t>(sequence.width) * sequence.height, 0) {}

  const std::uint8_t* Of(size_t index) const {
    const GrayImage& image = sequence_.frames[index].image;
    if (image.empty()) return blank_.data();
    if (image.width() != sequence_.width || image.height() != sequence_.height) {
      ThrowInputError(path_, 0, "frame " + std::to_string(index) + " is " +
                                    std::to_string(image.width()) + " x " +
                                    std::to_string(image.height()) + " but the sequence is " +
                                    std::to_string(sequence_.width) + " x " +
                                    std::to_string(sequence_.height));
    }
    return image.data();
  }
  size_t frame_bytes() const { return blank_.size(); }

 private:
  const TrackedSequence& sequence_;
  const std::string& path_;
  std::vector<std::uint8_t> blank_;
};

// All frames as ONE zlib stream (what PLUS and MetaIO expect), frame by frame; a gzip stream
// for NRRD's "encoding: gz".
std::vector<std::uint8_t> Deflate(const FramePixels& pixels, size_t frames, int level, bool gzip,
                                  const std::string& path) {
  z_stream zlib{};
  if (deflateInit2(&zlib, level, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    ThrowInputError(path, 0, "cannot start zlib");
  }
  std::vector<std::uint8_t> out(std::max<size_t>(1024, pixels.frame_bytes() / 4));
  size_t used = 0;
  for (size_t i = 0; i <= frames; ++i) {
    const bool last = i == frames;
    zlib.next_in = last ? nullptr : const_cast<std::uint8_t*>(pixels.Of(i));
    zlib.avail_in = last ? 0 : static_cast<uInt>(pixels.frame_bytes());
    int status = Z_OK;
    do {
      if (used == out.size()) out.resize(out.size() * 2);
      zlib.next_out = out.data() + used;
      zlib.avail_out = static_cast<uInt>(std::min<size_t>(out.size() - used, 1u << 30));
      const uInt before = zlib.avail_out;
      status = deflate(&zlib, last ? Z_FINISH : Z_NO_FLUSH);
      used += before - zlib.avail_out;
    } while (last ? status != Z_STREAM_END : zlib.avail_in > 0 || zlib.avail_out == 0);
  }
  deflateEnd(&zlib);
  out.resize(used);
  return out;
}

void WritePixels(const FramePixels& pixels, size_t frames, const std::vector<std::uint8_t>* compressed,
                 AtomicFileWriter* writer) {
  if (compressed != nullptr) {
    writer->Write(compressed->data(), compressed->size());
    return;
  }
  for (size_t i = 0; i < frames; ++i) writer->Write(pixels.Of(i), pixels.frame_bytes());
}

}  // namespace

bool SequenceWriteOptions::IsValid(std::string* why) const {
  if (compression_level < 1 || compression_level > 9) {
    *why = "compression_level must be 1..9, not " + std::to_string(compression_level);
    return false;
  }
  return true;
}

void WriteSequenceMetafile(const TrackedSequence& sequence, const std::string& path,
                           const SequenceWriteOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError(path, 0, why);
  const bool nrrd = EndsWith(path, ".nrrd");
  const bool local = EndsWith(path, ".mha") || nrrd;
  if (!local && !EndsWith(path, ".mhd")) {
    ThrowInputError(path, 0, "a tracked sequence must end in .igs.mha, .igs.mhd or .igs.nrrd");
  }
  if (sequence.width < 0 || sequence.height < 0 || (sequence.width == 0) != (sequence.height == 0)) {
    ThrowInputError(path, 0, "image size " + std::to_string(sequence.width) + " x " +
                                 std::to_string(sequence.height) + " cannot be written");
  }
  const size_t frames = sequence.frames.size();
  const FramePixels pixels(sequence, path);
  if (!sequence.has_images()) {
    for (size_t i = 0; i < frames; ++i) {
      if (!sequence.frames[i].image.empty()) {
        ThrowInputError(path, 0, "frame " + std::to_string(i) + " has an image but the sequence is tracker-only (0 x 0)");
      }
    }
  }
  const bool compress = options.compress && sequence.has_images();
  std::vector<std::uint8_t> compressed;
  if (compress) compressed = Deflate(pixels, frames, options.compression_level, nrrd, path);
  if (nrrd) {
    AtomicFileWriter writer(path);
    writer.Write(NrrdSequenceHeaderText(sequence, compress, path));
    WritePixels(pixels, frames, compress ? &compressed : nullptr, &writer);
    writer.Commit();
    return;
  }

  std::string header;
  for (const auto& [key, value] :
       FixedHeaderKeys(sequence, static_cast<int>(frames), compress,
                       compress ? static_cast<std::int64_t>(compressed.size()) : -1, path)) {
    header += HeaderLine(key, value);
  }
  for (size_t i = 0; i < frames; ++i) {
    header += FormatFrameFields(sequence.frames[i], static_cast<int>(i), path);
  }
  if (local) {
    AtomicFileWriter writer(path);
    writer.Write(header + HeaderLine("ElementDataFile", "LOCAL"));
    WritePixels(pixels, frames, compress ? &compressed : nullptr, &writer);
    writer.Commit();
    return;
  }
  // .mhd: the pixels beside it, named like it (S.igs.mhd -> S.igs.zraw / S.igs.raw); the data
  // file first, so the header never points at a file that is not there yet.
  const std::string stem = path.substr(0, path.size() - 4);
  const std::string data_path = stem + (compress ? ".zraw" : ".raw");
  const std::string data_name = data_path.substr(data_path.find_last_of('/') + 1);
  AtomicFileWriter data_writer(data_path);
  WritePixels(pixels, frames, compress ? &compressed : nullptr, &data_writer);
  data_writer.Commit();
  WriteFileAtomically(path, header + HeaderLine("ElementDataFile", data_name));
}

}  // namespace uscal
