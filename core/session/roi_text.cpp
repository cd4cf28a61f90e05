#include "core/session/roi_text.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/util/errors.h"

namespace uscal {
namespace {

// The numbers of `text` separated by `separator`; InputError naming `what` otherwise.
std::vector<double> ParseNumbers(const std::string& text, char separator, const std::string& what) {
  std::vector<double> numbers;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    const std::string item =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    char* parsed_end = nullptr;
    const double value = std::strtod(item.c_str(), &parsed_end);
    const bool blank_rest =
        std::string(parsed_end).find_first_not_of(" \t") == std::string::npos;
    if (item.find_first_not_of(" \t") == std::string::npos || !blank_rest ||
        !std::isfinite(value)) {
      throw InputError(what + ": '" + item + "' in '" + text + "' is not a number");
    }
    numbers.push_back(value);
    if (end == std::string::npos) return numbers;
    start = end + 1;
  }
}

}  // namespace

RoiShape ParseRectangleRoiText(const std::string& text, const std::string& what) {
  const std::vector<double> n = ParseNumbers(text, ',', what);
  if (n.size() != 4) {
    throw InputError(what + ": expected X,Y,W,H (4 numbers), got '" + text + "'");
  }
  for (double value : n) {
    if (value != std::floor(value) || std::abs(value) > 1e6) {
      throw InputError(what + ": X,Y,W,H must be whole pixels, got '" + text + "'");
    }
  }
  return RoiShape::Rectangle(static_cast<int>(n[0]), static_cast<int>(n[1]),
                             static_cast<int>(n[2]), static_cast<int>(n[3]));
}

RoiShape ParsePolygonRoiText(const std::string& text, const std::string& what) {
  std::vector<Eigen::Vector2d> vertices;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find(';', start);
    const std::string vertex =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::vector<double> xy = ParseNumbers(vertex, ',', what);
    if (xy.size() != 2) throw InputError(what + ": vertex '" + vertex + "' is not x,y");
    vertices.emplace_back(xy[0], xy[1]);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return RoiShape::Polygon(std::move(vertices));
}

RoiShape ParseSectorRoiText(const std::string& text, const std::string& what) {
  const std::vector<double> n = ParseNumbers(text, ',', what);
  if (n.size() != 6) {
    throw InputError(what +
                     ": expected APEX_X,APEX_Y,INNER_R,OUTER_R,FROM_DEG,TO_DEG, got '" + text +
                     "'");
  }
  return RoiShape::Sector({n[0], n[1]}, n[2], n[3], n[4], n[5]);
}

RoiShape ParseRoiText(const std::string& text, const std::string& what) {
  if (text.find(';') != std::string::npos) return ParsePolygonRoiText(text, what);
  size_t commas = 0;
  for (char c : text) commas += c == ',';
  if (commas == 5) return ParseSectorRoiText(text, what);
  return ParseRectangleRoiText(text, what);
}

}  // namespace uscal
