#pragma once
// From candidate dots to labelled wire dots: PLUS's line and pattern finding (FidLineFinder,
// FidLabeling; Lasso et al. 2014) checked by the N geometry (Comeau et al. 2000; Pagoulatos
// et al. 2001). Three candidates are a line when the middle one is within the collinearity
// tolerance of the line through the outer two. K lines (one per N pattern) form the phantom
// when every pair is parallel at the distance of the pattern planes without too much shift,
// or crosses at the angle of the planes. The lines are labelled as PLUS labels them: patterns
// from the top of the image down, in each the rightmost dot first. The N geometry then checks
// the labelling: in each line the middle dot's ratio along the line, |first middle| / |first
// last|, fixes where the image crosses the diagonal wire; that point must lie on the wire, and
// the distances between the K crossing points must match the distances between the middle dots
// in the image (at the approximate pixel spacing). Of the combinations that pass, the one that
// fits the geometry best is taken.
#include <Eigen/Core>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/io/plus_config.h"
#include "core/segmentation/wire_segmentation.h"

namespace uscal {

// One N pattern's geometry, computed once from the definition.
struct NWireGeometry {
  double outer_distance_mm = 0;          // between the parallel outer wires
  double ratio_low = 0, ratio_high = 1;  // range of the middle dot's ratio along the pattern
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // of the pattern's plane, unit
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();   // first wire's front end

  // Where the image crosses the diagonal wire when the middle dot is at `ratio`.
  Eigen::Vector3d MiddleWirePoint(double ratio) const;

  Eigen::Vector3d diagonal_from, diagonal_to;
  double distance_from_mm = 0, distance_to_mm = 0;  // of the diagonal's ends from the first wire
};

class NWireLabeler {
 public:
  // Throws std::invalid_argument when the phantom has no N pattern (e.g. the three-wire one).
  NWireLabeler(const PhantomDefinition& phantom, const PlusSegmentationParameters& parameters);

  // Fills triplets, accepted_triplets, dots, geometry_error_mm and status of `result` from its
  // candidates.
  void Label(WireSegmentation* result) const;

  const std::vector<NWireGeometry>& geometry() const { return geometry_; }

 private:
  std::vector<DotTriplet> FindTriplets(const std::vector<DotCandidate>& candidates) const;
  bool PairFits(const std::vector<DotCandidate>& c, const DotTriplet& a, const DotTriplet& b) const;
  // RMS misfit (mm) of the labelled lines to the N geometry; negative when a middle dot is off
  // its wire. `lines` are in pattern order.
  double GeometryError(const std::vector<DotCandidate>& c,
                       const std::vector<const DotTriplet*>& lines,
                       std::vector<std::array<int, 3>>* ordered) const;

  PhantomDefinition phantom_;
  PlusSegmentationParameters parameters_;
  std::vector<NWireGeometry> geometry_;
  double min_pair_distance_px_ = 0, max_pair_distance_px_ = 0;
  double min_pair_angle_ = 0, max_pair_angle_ = 0;  // radians, between pattern planes
  double min_line_length_px_ = 0, max_line_length_px_ = 0;
};

}  // namespace uscal
