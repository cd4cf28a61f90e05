#pragma once
// A calibration as PLUS keeps it in the <CoordinateDefinitions> of a device-set configuration
// (docs/formats.md 1.3):
// <Transform From="Image" To="Probe" Matrix="16 numbers" Error=".." Date=".."/>.
#include <Eigen/Core>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>

namespace uscal {

struct PlusTransformElement {
  std::string from = "Image";
  std::string to = "Probe";
  // to_from_from, 4x4 row-major in the file: probe_from_image, pixel -> mm, scales included.
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  double error_mm = 0;  // written only when > 0, as PLUS does
  std::string date;     // %m%d%y_%H%M%S, e.g. "010214_115636"; not written when empty
};

// PLUS's Date format, %m%d%y_%H%M%S.
std::string PlusDate(const std::tm& when);
// The local time now in that format, for a transform computed now.
std::string PlusDateNow();
// nullopt unless `text` is in that format.
std::optional<std::tm> ParsePlusDate(const std::string& text);

// A file holding <CoordinateDefinitions> with the one <Transform> element, ready to paste
// into a PLUS device set. Atomic.
void WritePlusTransformXml(const PlusTransformElement& transform, const std::string& path);
std::string PlusTransformXmlText(const PlusTransformElement& transform, const std::string& path);

// The first <Transform From=from To=to> anywhere in the file (a whole PLUS device set works).
// Throws InputError when there is none or its Matrix is not 16 numbers.
PlusTransformElement ReadPlusTransformXml(const std::string& path, const std::string& from = "Image",
                                          const std::string& to = "Probe");
PlusTransformElement ParsePlusTransformXml(std::string_view text, const std::string& path,
                                           const std::string& from = "Image",
                                           const std::string& to = "Probe");

}  // namespace uscal
