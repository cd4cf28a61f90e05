#include "core/segmentation/wire_segmenter.h"

#include <stdexcept>

namespace uscal {

std::string WireSegmentationProblem(const PhantomDefinition& phantom,
                                    const PlusSegmentationParameters& parameters, int width,
                                    int height) {
  if (width <= 0 || height <= 0) return "the sequence has no images";
  try {
    WireDotFinderSetup::Make(parameters, width, height);
    NWireLabeler labeler(phantom, parameters);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  if (parameters.number_of_maximum_fiducial_point_candidates <
      3 * static_cast<int>(phantom.patterns.size())) {
    return "NumberOfMaximumFiducialPointCandidates " +
           std::to_string(parameters.number_of_maximum_fiducial_point_candidates) +
           " is fewer than the " + std::to_string(3 * phantom.patterns.size()) +
           " wires of the phantom";
  }
  return "";
}

namespace {
const PhantomDefinition& Checked(const PhantomDefinition& phantom,
                                 const PlusSegmentationParameters& parameters, int width,
                                 int height) {
  const std::string problem = WireSegmentationProblem(phantom, parameters, width, height);
  if (!problem.empty()) throw std::invalid_argument(problem);
  return phantom;
}
}  // namespace

WireSegmenter::WireSegmenter(const PhantomDefinition& phantom,
                             const PlusSegmentationParameters& parameters, int width, int height)
    : phantom_(Checked(phantom, parameters, width, height)),
      setup_(WireDotFinderSetup::Make(parameters, width, height)),
      labeler_(phantom, parameters) {}

WireSegmentation WireSegmenter::Segment(const GrayImage& image,
                                        WireDotFinderBuffers* buffers) const {
  WireSegmentation result;
  if (image.empty() || image.width() != setup_.width || image.height() != setup_.height)
    return result;
  result.candidates = FindDotCandidates(image, setup_, buffers);
  labeler_.Label(&result);
  for (LabelledWireDot& dot : result.dots) {
    DotCandidate& candidate = result.candidates[dot.candidate];
    RefineDotCentre(image, setup_, buffers, &candidate);
    dot.position = candidate.position;
  }
  return result;
}

}  // namespace uscal
