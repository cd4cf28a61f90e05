#pragma once
// The ROI typed as text: what `--roi X,Y,W,H`, `--roi-polygon "x,y;x,y;..."` and
// `--roi-sector APEX_X,APEX_Y,INNER_R,OUTER_R,FROM_DEG,TO_DEG` take (cli.md), and what the
// studio's Live tab takes in its ROI field. One parser for both, so the two never differ.
#include <string>

#include "core/session/roi_shape.h"

namespace uscal {

// Each throws InputError starting with `what` (the flag or field) for malformed text.
RoiShape ParseRectangleRoiText(const std::string& text, const std::string& what);  // whole px
RoiShape ParsePolygonRoiText(const std::string& text, const std::string& what);
RoiShape ParseSectorRoiText(const std::string& text, const std::string& what);
// Any of the three, told apart by their form: a ';' makes a polygon, six numbers a sector,
// anything else must be a rectangle.
RoiShape ParseRoiText(const std::string& text, const std::string& what);

}  // namespace uscal
