// libFuzzer target: the tracked sequence metafile reader (formats.md 1.1), header and pixel
// data. The reader takes a path, so each input goes to a file of this process first. What it
// reads is written back (compressed) and must read back the same.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

std::string TempPath(const char* suffix) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/uscal_fuzz_" + std::to_string(::getpid()) + suffix;
}

bool SameSequence(const uscal::TrackedSequence& a, const uscal::TrackedSequence& b) {
  if (a.width != b.width || a.height != b.height || a.frames.size() != b.frames.size()) return false;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    const uscal::TrackedFrame& x = a.frames[i];
    const uscal::TrackedFrame& y = b.frames[i];
    if (x.timestamp != y.timestamp || x.image_ok != y.image_ok || x.fields != y.fields ||
        x.frame_number != y.frame_number || x.transforms.size() != y.transforms.size()) {
      return false;
    }
    for (const auto& [name, transform] : x.transforms) {
      const auto it = y.transforms.find(name);
      if (it == y.transforms.end() || it->second.matrix != transform.matrix ||
          it->second.status != transform.status) {
        return false;
      }
    }
    if (a.has_images() && std::memcmp(x.image.data(), y.image.data(), x.image.size_bytes()) != 0) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string input = TempPath(".igs.mha");
  static const std::string output = TempPath("_out.igs.mha");
  std::FILE* file = std::fopen(input.c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  uscal::TrackedSequence sequence;
  try {
    sequence = uscal::ReadSequenceMetafile(input);
  } catch (const uscal::InputError&) {
    return 0;
  }
  try {
    uscal::WriteSequenceMetafile(sequence, output);
  } catch (const uscal::InputError&) {
    return 0;  // e.g. an extra key that cannot be written back
  }
  USCAL_FUZZ_CHECK(SameSequence(sequence, uscal::ReadSequenceMetafile(output)));
  return 0;
}
