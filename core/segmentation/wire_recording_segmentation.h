#pragma once
// The wire-dot segmentation of a whole recording file, streamed (a WireSegmentationJob fed by
// a SequenceMetafileReader): what `uscal calibrate --plus-config` runs on the calibration and
// the validation recordings before calibrating.
#include <string>

#include "core/segmentation/wire_phantom_setup.h"
#include "core/segmentation/wire_segmentation_job.h"
#include "core/util/job_control.h"

namespace uscal {

struct SegmentedRecording {
  WireSegmentationJobReport report;
  int width = 0, height = 0;  // of the recording's images
};

// Throws InputError (the file, what) when the recording cannot be read or its images cannot
// be segmented with `setup` (a clip rectangle outside them, ...).
SegmentedRecording SegmentWireRecording(const std::string& sequence_path,
                                        const WirePhantomSetup& setup,
                                        const WireSegmentationJobOptions& options,
                                        JobControl* control);

}  // namespace uscal
