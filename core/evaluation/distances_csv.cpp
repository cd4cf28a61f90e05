#include "core/evaluation/distances_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/io/value_checks.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {
namespace {

std::string Trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const size_t last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

int ColumnIndex(const std::vector<std::string>& header, const std::string& name,
                const std::string& source, int line) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  ThrowInputError(source, line, "missing column '" + name +
                                    "' (the header needs label_a,label_b,distance_mm)");
}

}  // namespace

std::vector<KnownDistance> ParseDistancesCsv(const std::string& text, const std::string& source) {
  std::istringstream stream(text);
  std::string raw;
  int line = 0;
  std::vector<std::string> header;
  int header_line = 0;
  int column_a = -1, column_b = -1, column_d = -1;
  std::vector<KnownDistance> distances;
  std::map<std::pair<std::string, std::string>, int> seen;  // unordered pair -> line
  while (std::getline(stream, raw)) {
    ++line;
    const std::string content = Trim(raw);
    if (content.empty() || content[0] == '#') continue;
    if (content.find('"') != std::string::npos) {
      ThrowInputError(source, line, "quoted fields are not supported in the distances CSV");
    }
    const std::vector<std::string> fields = SplitFields(content);
    if (header.empty()) {
      header = fields;
      header_line = line;
      column_a = ColumnIndex(header, "label_a", source, line);
      column_b = ColumnIndex(header, "label_b", source, line);
      column_d = ColumnIndex(header, "distance_mm", source, line);
      continue;
    }
    if (fields.size() != header.size()) {
      ThrowInputError(source, line,
                      "expected " + std::to_string(header.size()) + " fields as in the header (line " +
                          std::to_string(header_line) + "), found " +
                          std::to_string(fields.size()));
    }
    KnownDistance d;
    d.label_a = fields[static_cast<size_t>(column_a)];
    d.label_b = fields[static_cast<size_t>(column_b)];
    d.origin = source + ":" + std::to_string(line);
    if (d.label_a.empty() || d.label_b.empty()) {
      ThrowInputError(source, line, "label_a and label_b must not be empty");
    }
    if (d.label_a == d.label_b) {
      ThrowInputError(source, line, "label '" + d.label_a + "' is paired with itself");
    }
    const std::string& number = fields[static_cast<size_t>(column_d)];
    char* end = nullptr;
    errno = 0;
    d.distance_mm = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || errno == ERANGE ||
        !(d.distance_mm > 0) || !PositionProblem(d.distance_mm).empty()) {
      ThrowInputError(source, line,
                      "column distance_mm: '" + number + "' is not a positive number of mm within 10 m");
    }
    const auto key = d.label_a < d.label_b ? std::make_pair(d.label_a, d.label_b)
                                           : std::make_pair(d.label_b, d.label_a);
    const auto [it, inserted] = seen.emplace(key, line);
    if (!inserted) {
      ThrowInputError(source, line, "the pair " + d.label_a + "-" + d.label_b +
                                        " is given twice (also line " +
                                        std::to_string(it->second) + ")");
    }
    distances.push_back(std::move(d));
  }
  if (header.empty()) ThrowInputError(source, 0, "empty file: no header label_a,label_b,distance_mm");
  if (distances.empty()) ThrowInputError(source, 0, "no distances after the header");
  return distances;
}

std::vector<KnownDistance> ReadDistancesCsv(const std::string& path) {
  return ParseDistancesCsv(ReadTextFile(path, InputKind::kCsv), path);
}

}  // namespace uscal
