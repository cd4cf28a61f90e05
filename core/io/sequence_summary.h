#pragma once
// What `uscal info` says about a tracked sequence: the header, and counts gathered by
// streaming every frame (constant memory; corrupt pixel data is found too).
#include <string>
#include <vector>

#include "core/io/sequence_metafile.h"

namespace uscal {

struct SequenceSummaryReport {
  SequenceFileInfo file;
  struct TransformCount {
    std::string name;  // PLUS name, "ProbeToTracker"
    int ok = 0;
    int invalid = 0;   // INVALID, or absent from a frame
  };
  std::vector<TransformCount> transforms;  // in first-seen order
  int images_ok = 0;
  int images_invalid = 0;
  double first_timestamp = 0;  // s
  double last_timestamp = 0;   // s
  double frames_per_second = 0;  // (frames - 1) / (last - first); 0 when undefined

  // One "key: value" line each: frames, image size, pixel type, orientation, transforms with
  // OK/INVALID counts, image status, timestamp range and rate.
  std::string FullReport() const;
};

// Throws InputError on anything SequenceMetafileReader refuses.
SequenceSummaryReport SummarizeSequence(const std::string& path);

}  // namespace uscal
