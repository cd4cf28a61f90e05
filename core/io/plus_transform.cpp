#include "core/io/plus_transform.h"

#include <pugixml.hpp>

#include <cctype>
#include <cmath>

#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/io/xml_text.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

std::string PlusDate(const std::tm& when) {
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%m%d%y_%H%M%S", &when);
  return buffer;
}

std::string PlusDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return PlusDate(local);
}

std::optional<std::tm> ParsePlusDate(const std::string& text) {
  if (text.size() != 13 || text[6] != '_') return std::nullopt;
  int fields[6];
  for (int i = 0; i < 6; ++i) {
    const size_t at = i < 3 ? 2 * i : 2 * i + 1;
    if (!std::isdigit(static_cast<unsigned char>(text[at])) ||
        !std::isdigit(static_cast<unsigned char>(text[at + 1]))) {
      return std::nullopt;
    }
    fields[i] = (text[at] - '0') * 10 + (text[at + 1] - '0');
  }
  std::tm when{};
  when.tm_mon = fields[0] - 1;
  when.tm_mday = fields[1];
  when.tm_year = fields[2] + 100;  // %y: 2000-2099
  when.tm_hour = fields[3];
  when.tm_min = fields[4];
  when.tm_sec = fields[5];
  const bool valid = when.tm_mon >= 0 && when.tm_mon < 12 && when.tm_mday >= 1 && when.tm_mday <= 31 &&
                     when.tm_hour < 24 && when.tm_min < 60 && when.tm_sec <= 60;
  return valid ? std::optional<std::tm>(when) : std::nullopt;
}

std::string PlusTransformXmlText(const PlusTransformElement& transform, const std::string& path) {
  std::string matrix;
  for (int row = 0; row < 4; ++row) {
    if (row > 0) matrix += "\n          ";
    for (int col = 0; col < 4; ++col) {
      matrix += (col > 0 ? " " : "") + FormatFinite(transform.matrix(row, col), path, "Matrix");
    }
  }
  std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<CoordinateDefinitions>\n";
  text += "  <Transform From=\"" + EscapeXml(transform.from) + "\" To=\"" + EscapeXml(transform.to) +
          "\"\n    Matrix=\"" + matrix + "\"";
  if (transform.error_mm > 0) text += "\n    Error=\"" + FormatFinite(transform.error_mm, path, "Error") + "\"";
  if (!transform.date.empty()) text += " Date=\"" + EscapeXml(transform.date) + "\"";
  return text + " />\n</CoordinateDefinitions>\n";
}

void WritePlusTransformXml(const PlusTransformElement& transform, const std::string& path) {
  WriteFileAtomically(path, PlusTransformXmlText(transform, path));
}

PlusTransformElement ParsePlusTransformXml(std::string_view text, const std::string& path,
                                           const std::string& from, const std::string& to) {
  pugi::xml_document document;
  // UTF-8 whatever the declaration says: ReadTextFile already turned Latin-1 into UTF-8.
  const pugi::xml_parse_result result =
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    ThrowInputError(path, LineOfOffset(text, result.offset),
                    std::string("not well-formed XML: ") + result.description());
  }
  // fCal's results file (<ProbeCalibrationResult>) holds the calibration in
  // <CalibrationResults>, and other Image->Probe transforms of its own elsewhere.
  const pugi::xml_node results = document.child("ProbeCalibrationResult");
  const pugi::xml_node scope = results ? results.child("CalibrationResults") : document;
  const pugi::xml_node element = scope.find_node([&](const pugi::xml_node& node) {
    return std::string(node.name()) == "Transform" && from == node.attribute("From").value() &&
           to == node.attribute("To").value();
  });
  if (!element) {
    ThrowInputError(path, 0, "no <Transform From=\"" + from + "\" To=\"" + to + "\"> element");
  }
  PlusTransformElement transform;
  transform.from = from;
  transform.to = to;
  const int line = LineOfOffset(text, element.offset_debug());
  const std::vector<std::string_view> tokens = SplitBlanks(element.attribute("Matrix").value());
  if (tokens.size() != 16) {
    ThrowInputError(path, line, "<Transform> Matrix: expected 16 numbers, found " + std::to_string(tokens.size()));
  }
  for (int i = 0; i < 16; ++i) {
    const std::optional<double> number = ParseFiniteDouble(tokens[i]);
    if (!number) ThrowInputError(path, line, "<Transform> Matrix: '" + std::string(tokens[i]) + "' is not a number");
    transform.matrix(i / 4, i % 4) = *number;
  }
  ThrowIfProblem(AffineProblem(transform.matrix), path, line, "<Transform> Matrix");
  if (const pugi::xml_attribute error = element.attribute("Error")) {
    const std::optional<double> value = ParseFiniteDouble(Trim(error.value()));
    if (!value) ThrowInputError(path, line, std::string("<Transform> Error '") + error.value() + "' is not a number");
    transform.error_mm = *value;
  }
  transform.date = element.attribute("Date").value();
  // A results file keeps its error apart: the validation mean of the 3-D reprojection error.
  const pugi::xml_attribute validation = results.child("ErrorReport")
                                             .child("ReprojectionError3DStatistics")
                                             .attribute("ValidationMeanMm");
  if (transform.error_mm == 0 && validation) {
    const std::optional<double> value = ParseFiniteDouble(Trim(validation.value()));
    if (!value || *value < 0) {
      ThrowInputError(path, 0,
                      std::string("ValidationMeanMm '") + validation.value() +
                          "' is not a non-negative number");
    }
    transform.error_mm = *value;
  }
  return transform;
}

PlusTransformElement ReadPlusTransformXml(const std::string& path, const std::string& from,
                                          const std::string& to) {
  return ParsePlusTransformXml(ReadTextFile(path, InputKind::kXml), path, from, to);
}

}  // namespace uscal
