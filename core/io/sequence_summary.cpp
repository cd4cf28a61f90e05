#include "core/io/sequence_summary.h"

#include <algorithm>
#include <cstdio>

#include "core/geometry/frames.h"

namespace uscal {

SequenceSummaryReport SummarizeSequence(const std::string& path) {
  SequenceMetafileReader reader(path);
  SequenceSummaryReport report;
  report.file = reader.info();
  int frames = 0;
  TrackedFrame frame;
  while (reader.ReadNextFrame(&frame)) {
    (frame.image_ok ? report.images_ok : report.images_invalid)++;
    if (frames == 0) report.first_timestamp = frame.timestamp;
    report.last_timestamp = frame.timestamp;
    for (SequenceSummaryReport::TransformCount& count : report.transforms) {
      const auto it = frame.transforms.find(count.name);
      (it != frame.transforms.end() && it->second.ok() ? count.ok : count.invalid)++;
    }
    // A name first seen now was absent (INVALID) from the frames before.
    for (const auto& entry : frame.transforms) {
      const std::string& name = entry.first;  // a structured binding cannot be captured in C++17
      const bool ok = entry.second.ok();
      const bool known = std::any_of(report.transforms.begin(), report.transforms.end(),
                                     [&](const auto& count) { return count.name == name; });
      if (!known) report.transforms.push_back({name, ok ? 1 : 0, frames + (ok ? 0 : 1)});
    }
    ++frames;
  }
  const double span = report.last_timestamp - report.first_timestamp;
  if (frames > 1 && span > 0) report.frames_per_second = (frames - 1) / span;
  return report;
}

std::string SequenceSummaryReport::FullReport() const {
  char buffer[256];
  std::string text = "file: " + file.path + "\n";
  text += std::string("format: PLUS tracked sequence ") +
          (file.nrrd ? "NRRD (.igs.nrrd)" : "metafile") + ", " +
          (file.compressed ? "compressed" : "uncompressed") + ", pixels in " +
          (file.data_file == "LOCAL" ? std::string("the same file") : file.data_file) + "\n";
  text += "frames: " + std::to_string(file.frames) + "\n";
  if (file.width > 0) {
    text += "image size: " + std::to_string(file.width) + " x " + std::to_string(file.height) + "\n";
  } else {
    text += "image size: none (tracker-only, DimSize 0 0 " + std::to_string(file.frames) + ")\n";
  }
  text += "pixel type: " + file.element_type + " (8-bit grey, 1 channel)\n";
  text += "orientation: " + (file.orientation.empty() ? std::string("not given (MF assumed)") : file.orientation) + "\n";
  text += "transforms: " + std::to_string(transforms.size()) + "\n";
  for (const TransformCount& count : transforms) {
    TransformName name;
    const std::string ours = ParsePlusTransformName(count.name, &name) ? " (" + name.TargetFromSource() + ")" : "";
    text += "  " + count.name + ours + ": " + std::to_string(count.ok) + " OK, " +
            std::to_string(count.invalid) + " INVALID\n";
  }
  text += "image status: " + std::to_string(images_ok) + " OK, " + std::to_string(images_invalid) + " INVALID\n";
  if (file.frames > 0) {
    std::snprintf(buffer, sizeof(buffer), "timestamps: %.6f .. %.6f s (%.3f s)\n", first_timestamp,
                  last_timestamp, last_timestamp - first_timestamp);
    text += buffer;
    if (frames_per_second > 0) {
      std::snprintf(buffer, sizeof(buffer), "rate: %.2f frames/s\n", frames_per_second);
      text += buffer;
    }
  }
  return text;
}

}  // namespace uscal
