#include "app/cli/roi_flags.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/util/errors.h"

namespace uscal::cli {
namespace {

// The numbers of `text` separated by `separator`; InputError naming `flag` otherwise.
std::vector<double> ParseNumbers(const std::string& text, char separator, const std::string& flag) {
  std::vector<double> numbers;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    const std::string item = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    char* parsed_end = nullptr;
    const double value = std::strtod(item.c_str(), &parsed_end);
    const bool blank_rest = std::string(parsed_end).find_first_not_of(" \t") == std::string::npos;
    if (item.find_first_not_of(" \t") == std::string::npos || !blank_rest || !std::isfinite(value)) {
      throw InputError(flag + ": '" + item + "' in '" + text + "' is not a number");
    }
    numbers.push_back(value);
    if (end == std::string::npos) return numbers;
    start = end + 1;
  }
}

RegionOfInterest ParseRectangle(const std::string& text) {
  const std::vector<double> n = ParseNumbers(text, ',', "--roi");
  if (n.size() != 4) throw InputError("--roi: expected X,Y,W,H (4 numbers), got '" + text + "'");
  for (double value : n) {
    if (value != std::floor(value) || std::abs(value) > 1e6) {
      throw InputError("--roi: X,Y,W,H must be whole pixels, got '" + text + "'");
    }
  }
  return RegionOfInterest::Rectangle(static_cast<int>(n[0]), static_cast<int>(n[1]),
                                     static_cast<int>(n[2]), static_cast<int>(n[3]));
}

RegionOfInterest ParsePolygon(const std::string& text) {
  std::vector<Eigen::Vector2d> vertices;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find(';', start);
    const std::string vertex = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::vector<double> xy = ParseNumbers(vertex, ',', "--roi-polygon");
    if (xy.size() != 2) throw InputError("--roi-polygon: vertex '" + vertex + "' is not x,y");
    vertices.emplace_back(xy[0], xy[1]);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return RegionOfInterest::Polygon(std::move(vertices));
}

RegionOfInterest ParseSector(const std::string& text) {
  const std::vector<double> n = ParseNumbers(text, ',', "--roi-sector");
  if (n.size() != 6) {
    throw InputError("--roi-sector: expected APEX_X,APEX_Y,INNER_R,OUTER_R,FROM_DEG,TO_DEG, got '" + text + "'");
  }
  return RegionOfInterest::Sector({n[0], n[1]}, n[2], n[3], n[4], n[5]);
}

}  // namespace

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
  if (!flags.roi.empty()) return ParseRectangle(flags.roi);
  if (!flags.roi_polygon.empty()) return ParsePolygon(flags.roi_polygon);
  if (!flags.roi_sector.empty()) return ParseSector(flags.roi_sector);
  return RegionOfInterest();
}


}  // namespace uscal::cli
