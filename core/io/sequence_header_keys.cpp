#include "core/io/sequence_header_keys.h"

#include <algorithm>
#include <array>
#include <set>

#include "core/io/text_fields.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

// ReservedHeaderSpace is the recorder's padding (sequence_recorder.h): read and dropped.
// Kinds is rewritten by the writer from the sequence's shape.
const std::array<const char*, 14> kInterpretedKeys = {"ObjectType",
                                                      "NDims",
                                                      "BinaryData",
                                                      "BinaryDataByteOrderMSB",
                                                      "CompressedData",
                                                      "CompressedDataSize",
                                                      "DimSize",
                                                      "ElementNumberOfChannels",
                                                      "ElementType",
                                                      "UltrasoundImageOrientation",
                                                      "ElementDataFile",
                                                      "HeaderSize",
                                                      "ReservedHeaderSpace",
                                                      "Kinds"};

// Written by PLUS, meaningless for a tracked sequence (docs/formats.md 1.1): defaults unless the
// sequence carries its own value.
const std::array<std::pair<const char*, const char*>, 5> kGeometryDefaults = {{
    {"AnatomicalOrientation", "RAI"},
    {"CenterOfRotation", "0 0 0"},
    {"ElementSpacing", "1 1 1"},
    {"Offset", "0 0 0"},
    {"TransformMatrix", "1 0 0 0 1 0 0 0 1"},
}};

const std::string* FindExtra(const TrackedSequence& sequence, const std::string& key) {
  for (const auto& [name, value] : sequence.extra_header) {
    if (name == key) return &value;
  }
  return nullptr;
}

void CheckWritable(const std::string& key, const std::string& value, const std::string& path) {
  const bool key_ok = !key.empty() && key.find_first_of(std::string("= \t\r\n\0", 6)) ==
                                          std::string::npos;
  const bool value_ok = value.find_first_of(std::string("\r\n\0", 3)) == std::string::npos &&
                        std::string_view(value) == Trim(value);
  if (!key_ok || !value_ok || IsInterpretedHeaderKey(key) || key.rfind("Seq_Frame", 0) == 0) {
    ThrowInputError(path, 0, "header key '" + key + "' cannot be written as an extra key");
  }
}

}  // namespace

bool IsGeometryKey(const std::string& key) {
  return std::any_of(kGeometryDefaults.begin(), kGeometryDefaults.end(),
                     [&](const auto& entry) { return key == entry.first; });
}

bool IsInterpretedHeaderKey(const std::string& key) {
  return std::find(kInterpretedKeys.begin(), kInterpretedKeys.end(), key) !=
         kInterpretedKeys.end();
}

bool IsSupportedOrientation(const std::string& orientation) {
  if (orientation == "XX") return true;
  if (orientation.size() != 2 && orientation.size() != 3) return false;
  const bool marked = orientation[0] == 'M' || orientation[0] == 'U';
  const bool far = orientation[1] == 'F' || orientation[1] == 'N';
  const bool third = orientation.size() == 2 || orientation[2] == 'A' || orientation[2] == 'D';
  return marked && far && third;
}

std::string DimSizeValue(const TrackedSequence& sequence, int frames) {
  return std::to_string(sequence.width) + " " + std::to_string(sequence.height) + " " +
         std::to_string(frames);
}

HeaderKeys FixedHeaderKeys(const TrackedSequence& sequence, int frames, bool compressed,
                           std::int64_t compressed_size, const std::string& path) {
  if (!IsSupportedOrientation(sequence.orientation)) {
    ThrowInputError(path, 0, "orientation '" + sequence.orientation +
                                 "' cannot be written (MF, MN, UF, UN, +A/D, or XX)");
  }
  std::set<std::string> extra_keys;
  for (const auto& [key, value] : sequence.extra_header) {
    if (key == "Kinds") continue;  // written from the shape below, whatever the sequence had
    CheckWritable(key, value, path);
    if (!extra_keys.insert(key).second) {
      ThrowInputError(path, 0, "header key '" + key + "' given twice in the extra keys");
    }
  }
  auto geometry = [&](const std::string& key) -> std::string {
    if (const std::string* value = FindExtra(sequence, key)) return *value;
    for (const auto& [name, fallback] : kGeometryDefaults) {
      if (key == name) return fallback;
    }
    return "";
  };
  HeaderKeys keys = {{"ObjectType", "Image"},
                     {"NDims", "3"},
                     {"AnatomicalOrientation", geometry("AnatomicalOrientation")},
                     {"BinaryData", "True"},
                     {"BinaryDataByteOrderMSB", "False"},
                     {"CenterOfRotation", geometry("CenterOfRotation")},
                     {"CompressedData", compressed ? "True" : "False"}};
  if (compressed_size >= 0) keys.emplace_back("CompressedDataSize", std::to_string(compressed_size));
  keys.emplace_back("DimSize", DimSizeValue(sequence, frames));
  // PLUS writes the axes' kinds after DimSize (and warns when a file has none).
  keys.emplace_back("Kinds", kSequenceKinds);
  keys.emplace_back("ElementSpacing", geometry("ElementSpacing"));
  keys.emplace_back("ElementType", "MET_UCHAR");
  keys.emplace_back("Offset", geometry("Offset"));
  keys.emplace_back("TransformMatrix", geometry("TransformMatrix"));
  keys.emplace_back("UltrasoundImageOrientation", sequence.orientation);
  for (const auto& [key, value] : sequence.extra_header) {
    if (!IsGeometryKey(key) && key != "Kinds") keys.emplace_back(key, value);
  }
  return keys;
}

std::string HeaderLine(const std::string& key, const std::string& value) {
  return key + " = " + value + "\n";
}

}  // namespace uscal
