// Reading of PLUS tracked sequence metafiles (docs/formats.md 1.1) and of their .igs.nrrd form,
// whose header is read into the same keys (nrrd_sequence_header.h). Every size the header
// claims is checked against the bytes that are really there before anything is allocated, so
// a header that lies costs an error message, not gigabytes.
#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/io/metafile_header.h"
#include "core/io/nrrd_sequence_header.h"
#include "core/io/pixel_block_stream.h"
#include "core/io/sequence_frame_fields.h"
#include "core/io/sequence_header_keys.h"
#include "core/io/sequence_metafile.h"
#include "core/io/text_fields.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

// zlib's deflate never does better than about 1032:1 (zlib FAQ): a stream of C bytes cannot
// inflate to more than this, whatever DimSize says.
constexpr std::uint64_t kMaxInflateRatio = 1032;
// Larger than any ultrasound frame; keeps W * H * N far from overflowing 64 bits.
constexpr long long kMaxImageSide = 1 << 16;

using FilePtr = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

FilePtr OpenForReading(const std::string& path) {
  CheckInputFile(path, InputKind::kBinary);
  FilePtr file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) ThrowInputError(path, 0, "cannot open file");
  return file;
}

std::int64_t FileSize(std::FILE* file, const std::string& path) {
  const long here = std::ftell(file);
  if (here < 0 || std::fseek(file, 0, SEEK_END) != 0) ThrowInputError(path, 0, "cannot seek");
  const long size = std::ftell(file);
  if (size < 0 || std::fseek(file, here, SEEK_SET) != 0) ThrowInputError(path, 0, "cannot seek");
  return size;
}

class HeaderView {
 public:
  HeaderView(const MetafileHeader& header, const std::string& path)
      : header_(header), path_(path) {}

  const MetafileHeaderEntry& Required(const char* key) const {
    const MetafileHeaderEntry* entry = header_.Find(key);
    if (entry == nullptr) ThrowInputError(path_, 0, std::string("missing key ") + key);
    return *entry;
  }
  void Expect(const char* key, const std::string& expected, bool required) const {
    const MetafileHeaderEntry* entry = required ? &Required(key) : header_.Find(key);
    if (entry != nullptr && entry->value != expected) {
      ThrowInputError(path_, entry->line, std::string(key) + " = " + entry->value +
                                              " is not supported (uscal reads " + expected + ")");
    }
  }
  bool Bool(const char* key, bool fallback) const {
    const MetafileHeaderEntry* entry = header_.Find(key);
    if (entry == nullptr) return fallback;
    if (entry->value == "True" || entry->value == "true") return true;
    if (entry->value == "False" || entry->value == "false") return false;
    ThrowInputError(path_, entry->line,
                    std::string(key) + ": expected True or False, found '" + entry->value + "'");
  }
  std::vector<long long> Integers(const MetafileHeaderEntry& entry, size_t count) const {
    const std::vector<std::string_view> tokens = SplitBlanks(entry.value);
    if (tokens.size() != count) {
      ThrowInputError(path_, entry.line, entry.key + ": expected " + std::to_string(count) +
                                             " integers, found " + std::to_string(tokens.size()));
    }
    std::vector<long long> numbers;
    for (const std::string_view token : tokens) {
      const std::optional<long long> number = ParseInteger(token);
      if (!number || *number < 0) {
        ThrowInputError(path_, entry.line, entry.key + ": '" + std::string(token) +
                                               "' is not a non-negative integer");
      }
      numbers.push_back(*number);
    }
    return numbers;
  }

 private:
  const MetafileHeader& header_;
  const std::string& path_;
};

}  // namespace

SequenceMetafileReader::SequenceMetafileReader(const std::string& path)
    : header_file_(nullptr, &std::fclose), data_file_(nullptr, &std::fclose) {
  info_.path = path;
  header_file_ = OpenForReading(path);
  ParseHeader();
}

SequenceMetafileReader::~SequenceMetafileReader() = default;

std::uint64_t SequenceMetafileReader::frame_bytes() const {
  return static_cast<std::uint64_t>(info_.width) * static_cast<std::uint64_t>(info_.height);
}

void SequenceMetafileReader::ParseHeader() {
  const std::string& path = info_.path;
  info_.nrrd = StartsWithNrrdMagic(header_file_.get());
  const MetafileHeader header = info_.nrrd ? ReadNrrdSequenceHeader(header_file_.get(), path)
                                           : ReadMetafileHeader(header_file_.get(), path);
  const HeaderView view(header, path);

  view.Expect("ObjectType", "Image", true);
  view.Expect("NDims", "3", true);
  view.Expect("ElementType", "MET_UCHAR", true);
  view.Expect("ElementNumberOfChannels", "1", false);
  view.Expect("HeaderSize", "0", false);
  if (!view.Bool("BinaryData", true)) {
    ThrowInputError(path, view.Required("BinaryData").line, "BinaryData = False (text pixels) is not supported");
  }
  info_.element_type = "MET_UCHAR";
  info_.compressed = view.Bool("CompressedData", false);

  const MetafileHeaderEntry& dim_size = view.Required("DimSize");
  const std::vector<long long> dims = view.Integers(dim_size, 3);
  if (dims[0] > kMaxImageSide || dims[1] > kMaxImageSide || dims[2] > std::numeric_limits<int>::max()) {
    ThrowInputError(path, dim_size.line, "DimSize " + dim_size.value + " is too large");
  }
  if ((dims[0] == 0) != (dims[1] == 0)) {
    ThrowInputError(path, dim_size.line,
                    "DimSize " + dim_size.value + ": width and height must both be 0 (tracker-only) or both positive");
  }
  info_.width = static_cast<int>(dims[0]);
  info_.height = static_cast<int>(dims[1]);
  info_.frames = static_cast<int>(dims[2]);

  if (const MetafileHeaderEntry* orientation = header.Find("UltrasoundImageOrientation")) {
    if (!IsSupportedOrientation(orientation->value)) {
      ThrowInputError(path, orientation->line,
                      "UltrasoundImageOrientation " + orientation->value +
                          " is not supported (B-mode MF, MN, UF, UN, optionally +A/D, or XX; RF "
                          "orientations such as FM are not images uscal reads)");
    }
    info_.orientation = orientation->value;
  }
  header_.width = info_.width;
  header_.height = info_.height;
  header_.orientation = !info_.orientation.empty() ? info_.orientation
                        : header_.has_images()    ? "MF"
                                                  : "XX";

  // Per-frame fields; count them first so that DimSize's frame count can be checked against
  // what the header really describes before a vector of that size is made.
  int frame_lines = 0;
  for (const MetafileHeaderEntry& entry : header.entries) {
    if (entry.key.rfind("Seq_Frame", 0) == 0) ++frame_lines;
  }
  if (info_.frames > frame_lines) {
    ThrowInputError(path, dim_size.line,
                    "DimSize says " + std::to_string(info_.frames) + " frames but the header has " +
                        std::to_string(frame_lines) +
                        " per-frame fields (every frame of a tracked sequence has Seq_FrameNNNN_ fields)");
  }
  frames_.resize(static_cast<size_t>(info_.frames));
  std::vector<FrameFieldsSeen> seen(frames_.size());
  for (const MetafileHeaderEntry& entry : header.entries) {
    int index = 0;
    std::string name;
    if (ParseFrameFieldKey(entry.key, path, entry.line, &index, &name)) {
      if (index >= info_.frames) {
        ThrowInputError(path, entry.line, entry.key + ": frame " + std::to_string(index) +
                                              " but DimSize says " + std::to_string(info_.frames) +
                                              " frames");
      }
      ApplyFrameField(entry.key, name, entry.value, path, entry.line, &frames_[index], &seen[index]);
    } else if (!IsInterpretedHeaderKey(entry.key)) {
      header_.extra_header.emplace_back(entry.key, entry.value);
    }
  }
  for (int i = 0; i < info_.frames; ++i) {
    if (seen[i].line == 0) {
      ThrowInputError(path, dim_size.line, "DimSize says " + std::to_string(info_.frames) +
                                               " frames but frame " + std::to_string(i) +
                                               " has no Seq_Frame fields");
    }
    FinishFrameFields(seen[i], i, path, &frames_[i]);
  }

  // Where the pixels are, and whether they can be there.
  const MetafileHeaderEntry& data_entry = header.entries.back();  // ElementDataFile
  info_.data_file = data_entry.value;
  std::FILE* data = header_file_.get();
  info_.data_path = path;
  if (info_.data_file == "LOCAL") {
    info_.data_offset = header.data_offset;
  } else {
    if (info_.data_file.empty() || info_.data_file == "LIST" ||
        info_.data_file.find('%') != std::string::npos) {
      ThrowInputError(path, data_entry.line, "ElementDataFile = " + info_.data_file +
                                                 " is not supported (LOCAL or one file name)");
    }
    const std::filesystem::path data_path =
        std::filesystem::path(path).parent_path() / std::filesystem::path(info_.data_file);
    info_.data_path = data_path.string();
    if (const std::string problem = InputFileProblem(info_.data_path, InputKind::kBinary); !problem.empty()) {
      ThrowInputError(path, data_entry.line, "ElementDataFile " + info_.data_file + ": cannot open " +
                                                 info_.data_path + " (" + problem + ")");
    }
    data_file_ = OpenForReading(info_.data_path);
    data = data_file_.get();
  }
  const std::int64_t available = FileSize(data, info_.data_path) - info_.data_offset;
  const std::uint64_t total = frame_bytes() * static_cast<std::uint64_t>(info_.frames);
  const std::string needs = "DimSize " + dim_size.value + " needs " + std::to_string(total) + " bytes of pixels";
  if (info_.compressed) {
    info_.compressed_data_size = available;
    if (const MetafileHeaderEntry* size_entry = header.Find("CompressedDataSize")) {
      info_.compressed_data_size = view.Integers(*size_entry, 1)[0];
      if (info_.compressed_data_size > available) {
        ThrowInputError(path, size_entry->line,
                        "CompressedDataSize = " + size_entry->value + " but only " +
                            std::to_string(available) + " bytes follow the header (truncated?)");
      }
    }
    if (total > static_cast<std::uint64_t>(info_.compressed_data_size) * kMaxInflateRatio + 64) {
      ThrowInputError(path, dim_size.line,
                      needs + ", more than " + std::to_string(info_.compressed_data_size) +
                          " compressed bytes can hold (zlib inflates at most ~1032:1)");
    }
  } else if (total > static_cast<std::uint64_t>(std::max<std::int64_t>(available, 0))) {
    ThrowInputError(path, dim_size.line,
                    needs + " but only " + std::to_string(std::max<std::int64_t>(available, 0)) +
                        " follow the header (truncated?)");
  }
  pixels_ = std::make_unique<PixelBlockStream>(data, info_.data_path, info_.data_offset,
                                               info_.compressed, info_.compressed_data_size, total);
}

TrackedSequence SequenceMetafileReader::sequence_header() const { return header_; }

bool SequenceMetafileReader::ReadNextFrame(TrackedFrame* frame) {
  if (next_frame_ >= info_.frames) return false;
  *frame = std::move(frames_[next_frame_]);
  if (header_.has_images()) {
    std::shared_ptr<std::uint8_t> pixels(new std::uint8_t[frame_bytes()],
                                         std::default_delete<std::uint8_t[]>());
    pixels_->Read(pixels.get(), frame_bytes());
    frame->image = GrayImage(info_.width, info_.height, std::move(pixels));
  }
  ++next_frame_;
  if (next_frame_ == info_.frames) pixels_->ExpectEnd();
  return true;
}

TrackedSequence ReadSequenceMetafileWithoutPixels(const std::string& path) {
  SequenceMetafileReader reader(path);
  TrackedSequence sequence = reader.sequence_header();
  sequence.frames = std::move(reader.frames_);
  return sequence;
}

TrackedSequence ReadSequenceMetafile(const std::string& path) {
  SequenceMetafileReader reader(path);
  TrackedSequence sequence = reader.sequence_header();
  sequence.frames = std::move(reader.frames_);
  const std::uint64_t frame_bytes = reader.frame_bytes();
  const std::uint64_t total = frame_bytes * sequence.frames.size();
  if (total > 0) {
    // One block for all frames, inflated into directly; frames alias into it.
    std::shared_ptr<std::uint8_t> block(new std::uint8_t[total], std::default_delete<std::uint8_t[]>());
    reader.pixels_->Read(block.get(), total);
    for (size_t i = 0; i < sequence.frames.size(); ++i) {
      sequence.frames[i].image = GrayImage(sequence.width, sequence.height,
                                           std::shared_ptr<std::uint8_t>(block, block.get() + i * frame_bytes));
    }
  }
  reader.pixels_->ExpectEnd();
  return sequence;
}

}  // namespace uscal
