#pragma once
// What the wire-dot segmentation found in one frame: the candidate dots, the collinear
// triplets, the accepted N patterns and one labelled dot per wire, with a status.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/segmentation/wire_dot_finder.h"

namespace uscal {

struct LabelledWireDot {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // pixels, sub-pixel
  int wire = -1;                                       // index into PhantomDefinition::wires
  int pattern = -1;                                    // index into PhantomDefinition::patterns
  int candidate = -1;                                  // index into WireSegmentation::candidates
  std::string label;                                   // the wire's name
};

// Three collinear candidates (indices into candidates), ends first, middle second.
struct DotTriplet {
  std::array<int, 3> dots = {0, 0, 0};
  double intensity = 0;
};

struct WireSegmentation {
  // "ok", or why not: no_image, too_few_dots, too_few_lines, no_pattern.
  std::string status = "no_image";
  std::vector<DotCandidate> candidates;
  std::vector<DotTriplet> triplets;    // every collinear triplet
  std::vector<int> accepted_triplets;  // indices into triplets, one per pattern
  std::vector<LabelledWireDot> dots;   // one per wire when ok, in wire order
  double geometry_error_mm = 0;        // RMS misfit of the middle dots to the N geometry (ok only)

  bool ok() const { return status == "ok"; }
  // "ok: 9 dots, 14 candidates, geometry 0.31 mm" or "no_pattern: 12 candidates, 5 triplets".
  std::string BriefReport() const;
};

}  // namespace uscal
