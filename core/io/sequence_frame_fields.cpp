#include "core/io/sequence_frame_fields.h"

#include <cstdio>

#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

const std::string kPrefix = "Seq_Frame";
const std::string kTransformSuffix = "Transform";
const std::string kStatusSuffix = "TransformStatus";

// "Seq_Frame0012_": PLUS's %04d, more digits from frame 10000 on.
std::string FramePrefix(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "Seq_Frame%04d_", index);
  return buffer;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "ProbeToTracker" when `name` is "<From>To<To><suffix>", else "".
std::string TransformKeyOf(const std::string& name, const std::string& suffix) {
  if (!EndsWith(name, suffix)) return "";
  TransformName parsed;
  const std::string body = name.substr(0, name.size() - suffix.size());
  return ParsePlusTransformName(body, &parsed) && parsed.PlusName() == body ? body : "";
}

TransformStatus ParseStatus(const std::string& value, const std::string& key,
                            const std::string& path, int line) {
  if (value == "OK") return TransformStatus::kOk;
  if (value == "INVALID") return TransformStatus::kInvalid;
  ThrowInputError(path, line, key + ": expected OK or INVALID, found '" + value + "'");
}

double ParseNumber(const std::string& value, const std::string& key, const std::string& path,
                   int line) {
  const std::optional<double> number = ParseFiniteDouble(value);
  if (!number) ThrowInputError(path, line, key + ": '" + value + "' is not a finite number");
  return *number;
}

Eigen::Matrix4d ParseMatrix(const std::string& value, const std::string& key,
                            const std::string& path, int line) {
  const std::vector<std::string_view> tokens = SplitBlanks(value);
  if (tokens.size() != 16) {
    ThrowInputError(path, line,
                    key + ": expected 16 numbers (4x4 row-major), found " +
                        std::to_string(tokens.size()));
  }
  Eigen::Matrix4d matrix;
  for (int i = 0; i < 16; ++i) {
    const std::optional<double> number = ParseFiniteDouble(tokens[i]);
    if (!number) {
      ThrowInputError(path, line,
                      key + ": number " + std::to_string(i + 1) + " ('" + std::string(tokens[i]) +
                          "') is not a finite number");
    }
    matrix(i / 4, i % 4) = *number;
  }
  return matrix;
}

const char* StatusText(bool ok) { return ok ? "OK" : "INVALID"; }

std::string MatrixText(const Eigen::Matrix4d& m, const std::string& key, const std::string& path) {
  std::string text;
  for (int i = 0; i < 16; ++i) {
    if (i > 0) text += ' ';
    text += FormatFinite(m(i / 4, i % 4), path, key + ": matrix");
  }
  return text;
}

// True when the reader would give `name` a meaning of its own, so it cannot be a free field.
bool IsReservedName(const std::string& name) {
  return name == "Timestamp" || name == "UnfilteredTimestamp" || name == "FrameNumber" ||
         name == "ImageStatus" || !TransformKeyOf(name, kTransformSuffix).empty() ||
         !TransformKeyOf(name, kStatusSuffix).empty();
}

bool IsWritableName(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    if (c == '=' || c == '\n' || c == '\r' || c == ' ' || c == '\t' || c == '\0') return false;
  }
  return true;
}

bool IsWritableValue(const std::string& value) {
  return value.find_first_of(std::string("\n\r\0", 3)) == std::string::npos &&
         std::string_view(value) == Trim(value);
}

}  // namespace

bool ParseFrameFieldKey(const std::string& key, const std::string& path, int line, int* index,
                        std::string* name) {
  if (key.compare(0, kPrefix.size(), kPrefix) != 0) return false;
  size_t i = kPrefix.size();
  while (i < key.size() && key[i] >= '0' && key[i] <= '9') ++i;
  const std::string digits = key.substr(kPrefix.size(), i - kPrefix.size());
  const std::optional<long long> number = ParseInteger(digits);
  if (!number || *number > 99999999 || i >= key.size() || key[i] != '_' || i + 1 == key.size()) {
    ThrowInputError(path, line, key + ": expected Seq_FrameNNNN_<Name> with a frame index");
  }
  *index = static_cast<int>(*number);
  const std::string canonical = FramePrefix(*index);
  if (key.compare(0, canonical.size(), canonical) != 0) {
    ThrowInputError(path, line, key + ": frame index must be zero padded to 4 digits, as " +
                                    canonical);
  }
  *name = key.substr(i + 1);
  return true;
}

void ApplyFrameField(const std::string& key, const std::string& name, const std::string& value,
                     const std::string& path, int line, TrackedFrame* frame,
                     FrameFieldsSeen* seen) {
  if (seen->line == 0) seen->line = line;
  if (const std::string transform = TransformKeyOf(name, kStatusSuffix); !transform.empty()) {
    frame->transforms[transform].status = ParseStatus(value, key, path, line);
    seen->statuses.insert(transform);
  } else if (const std::string matrix = TransformKeyOf(name, kTransformSuffix); !matrix.empty()) {
    frame->transforms[matrix].matrix = ParseMatrix(value, key, path, line);
    seen->matrices.insert(matrix);
    seen->matrix_lines[matrix] = line;
  } else if (name == "Timestamp") {
    frame->timestamp = ParseNumber(value, key, path, line);
  } else if (name == "UnfilteredTimestamp") {
    frame->unfiltered_timestamp = ParseNumber(value, key, path, line);
  } else if (name == "FrameNumber") {
    const std::optional<long long> number = ParseInteger(value);
    if (!number) ThrowInputError(path, line, key + ": '" + value + "' is not an integer");
    frame->frame_number = *number;
  } else if (name == "ImageStatus") {
    frame->image_ok = ParseStatus(value, key, path, line) == TransformStatus::kOk;
  } else {
    frame->fields[name] = value;
  }
}

void FinishFrameFields(const FrameFieldsSeen& seen, int index, const std::string& path,
                       TrackedFrame* frame) {
  for (auto& [name, transform] : frame->transforms) {
    const bool has_matrix = seen.matrices.count(name) > 0;
    const bool has_status = seen.statuses.count(name) > 0;
    if (has_matrix && !has_status) transform.status = TransformStatus::kOk;
    // What an OK transform says is used: it must be a homogeneous matrix, and a rigid pose
    // unless it comes from the image (which carries the pixel scales). An INVALID one's matrix
    // means nothing (PLUS writes identity, others zeros) and is kept as it is.
    if (has_matrix && transform.ok()) {
      const bool from_image = name.rfind("Image", 0) == 0;
      ThrowIfProblem(from_image ? HomogeneousProblem(transform.matrix) : RigidPoseProblem(transform.matrix), path,
                     seen.matrix_lines.at(name), FramePrefix(index) + name + "Transform");
    }
    if (!has_matrix && transform.ok()) {
      const std::string key = FramePrefix(index);
      ThrowInputError(path, seen.line,
                      key + name + "TransformStatus is OK but " + key + name +
                          "Transform is missing");
    }
  }
}

std::vector<std::pair<std::string, std::string>> FrameFieldPairs(const TrackedFrame& frame,
                                                                 int index,
                                                                 const std::string& path) {
  const std::string prefix = FramePrefix(index);
  std::vector<std::pair<std::string, std::string>> pairs;
  auto add = [&](const std::string& name, const std::string& value) {
    pairs.emplace_back(prefix + name, value);
  };
  if (frame.frame_number) add("FrameNumber", std::to_string(*frame.frame_number));
  for (const auto& [name, transform] : frame.transforms) {
    TransformName parsed;
    if (!ParsePlusTransformName(name, &parsed) || parsed.PlusName() != name) {
      ThrowInputError(path, 0, prefix + name + ": not a <From>To<To> transform name");
    }
    add(name + kTransformSuffix, MatrixText(transform.matrix, prefix + name, path));
    add(name + kStatusSuffix, StatusText(transform.ok()));
  }
  add("Timestamp", FormatFinite(frame.timestamp, path, prefix + "Timestamp"));
  if (frame.unfiltered_timestamp) {
    add("UnfilteredTimestamp",
        FormatFinite(*frame.unfiltered_timestamp, path, prefix + "UnfilteredTimestamp"));
  }
  add("ImageStatus", StatusText(frame.image_ok));
  for (const auto& [name, value] : frame.fields) {
    if (!IsWritableName(name) || IsReservedName(name) || !IsWritableValue(value)) {
      ThrowInputError(path, 0, prefix + name + ": field name or value cannot be written");
    }
    add(name, value);
  }
  return pairs;
}

std::string FormatFrameFields(const TrackedFrame& frame, int index, const std::string& path) {
  std::string text;
  for (const auto& [key, value] : FrameFieldPairs(frame, index, path)) {
    text += key + " = " + value + "\n";
  }
  return text;
}

}  // namespace uscal
