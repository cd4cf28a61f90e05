#pragma once
// Automatic wire-dot segmentation of one B-scan of an N-wire phantom: candidate dots
// (wire_dot_finder.h), then lines, patterns and labels (n_wire_labeler.h). Built once for a
// phantom, its parameters and an image size; Segment is const and may run on many threads,
// each with its own buffers.
#include <string>

#include "core/data/gray_image.h"
#include "core/data/phantom_definition.h"
#include "core/io/plus_config.h"
#include "core/segmentation/n_wire_labeler.h"
#include "core/segmentation/wire_dot_finder.h"
#include "core/segmentation/wire_segmentation.h"

namespace uscal {

// Empty when the parameters can segment width x height images of `phantom`; else why not.
std::string WireSegmentationProblem(const PhantomDefinition& phantom,
                                    const PlusSegmentationParameters& parameters, int width,
                                    int height);

class WireSegmenter {
 public:
  // Throws std::invalid_argument with WireSegmentationProblem's text.
  WireSegmenter(const PhantomDefinition& phantom, const PlusSegmentationParameters& parameters,
                int width, int height);

  // An empty image, or one of another size, is "no_image".
  WireSegmentation Segment(const GrayImage& image, WireDotFinderBuffers* buffers) const;

  const WireDotFinderSetup& setup() const { return setup_; }
  const PhantomDefinition& phantom() const { return phantom_; }

 private:
  PhantomDefinition phantom_;
  WireDotFinderSetup setup_;
  NWireLabeler labeler_;
};

}  // namespace uscal
