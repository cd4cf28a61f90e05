#pragma once
// The ROI flags of the line detector (`uscal detect-lines`, `uscal record --live-calibrate`):
// --roi X,Y,W,H, --roi-polygon "x,y;x,y;...", --roi-sector APEX_X,APEX_Y,INNER_R,OUTER_R,FROM,TO.
#include <CLI/CLI.hpp>

#include <string>

#include "core/segmentation/region_of_interest.h"

namespace uscal::cli {

struct RoiFlags {
  std::string roi;
  std::string roi_polygon;
  std::string roi_sector;

  int count() const;  // how many of the three were given
  bool given() const { return count() == 1; }
};

void AddRoiFlags(CLI::App* cmd, RoiFlags* flags);
// The ROI given; an empty one (no boundary) when none was. InputError naming the flag for
// malformed text or more than one flag.
RegionOfInterest ParseRoi(const RoiFlags& flags);

}  // namespace uscal::cli
