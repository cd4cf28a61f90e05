#include "app/cli/roi_flags.h"

#include "core/session/roi_text.h"
#include "core/util/errors.h"

namespace uscal::cli {

int RoiFlags::count() const { return !roi.empty() + !roi_polygon.empty() + !roi_sector.empty(); }

void AddRoiFlags(CLI::App* cmd, RoiFlags* flags) {
  cmd->add_option("--roi", flags->roi, "rectangle ROI X,Y,W,H (pixels)");
  cmd->add_option("--roi-polygon", flags->roi_polygon, "polygon ROI \"x,y;x,y;...\" (pixels)");
  cmd->add_option("--roi-sector", flags->roi_sector,
                  "sector ROI APEX_X,APEX_Y,INNER_R,OUTER_R,FROM_DEG,TO_DEG (curvilinear probes; "
                  "angles from the image's down axis, positive towards +u)");
}

RegionOfInterest ParseRoi(const RoiFlags& flags) {
  if (flags.count() > 1) throw InputError("--roi: give one of --roi, --roi-polygon, --roi-sector");
  if (!flags.roi.empty()) return ParseRectangleRoiText(flags.roi, "--roi").ToRegion();
  if (!flags.roi_polygon.empty()) {
    return ParsePolygonRoiText(flags.roi_polygon, "--roi-polygon").ToRegion();
  }
  if (!flags.roi_sector.empty()) {
    return ParseSectorRoiText(flags.roi_sector, "--roi-sector").ToRegion();
  }
  return RegionOfInterest();
}

}  // namespace uscal::cli
