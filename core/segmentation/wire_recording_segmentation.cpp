#include "core/segmentation/wire_recording_segmentation.h"

#include "core/io/sequence_metafile.h"
#include "core/segmentation/wire_segmenter.h"
#include "core/util/errors.h"

namespace uscal {

SegmentedRecording SegmentWireRecording(const std::string& sequence_path,
                                        const WirePhantomSetup& setup,
                                        const WireSegmentationJobOptions& options,
                                        JobControl* control) {
  SequenceMetafileReader reader(sequence_path);
  const SequenceFileInfo& info = reader.info();
  const std::string problem =
      WireSegmentationProblem(setup.phantom, setup.parameters, info.width, info.height);
  if (!problem.empty()) ThrowInputError(sequence_path, 0, "cannot segment: " + problem);
  const WireSegmenter segmenter(setup.phantom, setup.parameters, info.width, info.height);
  WireSegmentationJob job(
      segmenter, options, [&reader](TrackedFrame* frame) { return reader.ReadNextFrame(frame); },
      info.frames);
  SegmentedRecording recording;
  recording.report = job.Run(control);
  recording.width = info.width;
  recording.height = info.height;
  return recording;
}

}  // namespace uscal
