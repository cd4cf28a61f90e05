#include "core/io/nrrd_sequence_header.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

#include "core/io/text_fields.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

// Fields of the NRRD format that describe the space the samples live in: PLUS writes them
// with identity values and never uses them (the pixel size lives in the calibration).
constexpr std::array<const char*, 7> kIgnoredFields = {
    "space dimension", "space", "space directions", "space origin", "spacings",
    "content",         "endian"};

struct Field {
  std::string value;
  int line = 0;
};

class NrrdFields {
 public:
  explicit NrrdFields(const std::string& path) : path_(path) {}

  void Add(const std::string& name, const std::string& value, int line) {
    const auto [it, inserted] = fields_.emplace(name, Field{value, line});
    if (!inserted) {
      ThrowInputError(path_, line,
                      "field '" + name + "' given twice (first on line " +
                          std::to_string(it->second.line) + ")");
    }
  }
  const Field* Find(const std::string& name) const {
    const auto it = fields_.find(name);
    return it == fields_.end() ? nullptr : &it->second;
  }
  const Field& Required(const std::string& name) const {
    const Field* field = Find(name);
    if (field == nullptr) ThrowInputError(path_, 0, "missing NRRD field '" + name + "'");
    return *field;
  }
  // Field names are case-insensitive in practice (PLUS compares them so); "datafile" is the
  // NRRD spelling without a blank.
  static std::string Normalized(std::string name) {
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name == "datafile") return "data file";
    if (name == "lineskip") return "line skip";
    if (name == "byteskip") return "byte skip";
    return name;
  }
  bool Known(const std::string& name) const {
    static const std::array<const char*, 9> interpreted = {"dimension", "type",      "encoding",
                                                           "sizes",     "kinds",     "data file",
                                                           "line skip", "byte skip", "block size"};
    return std::find(interpreted.begin(), interpreted.end(), name) != interpreted.end() ||
           std::find(kIgnoredFields.begin(), kIgnoredFields.end(), name) != kIgnoredFields.end();
  }

 private:
  const std::string& path_;
  std::map<std::string, Field> fields_;
};

bool IsUint8(const std::string& type) {
  return type == "uchar" || type == "unsigned char" || type == "uint8" || type == "uint8_t";
}

// "W H N" from "sizes" and "kinds": dimension 3 (domain domain list|time) or 4 with a third
// domain of size 1 (a 3-D frame of one slice); PLUS writes the first.
std::string DimSizeOf(const NrrdFields& fields, const std::string& path) {
  const Field& dimension = fields.Required("dimension");
  const std::optional<long long> dims = ParseInteger(dimension.value);
  if (!dims || (*dims != 3 && *dims != 4)) {
    ThrowInputError(
        path, dimension.line,
        "dimension: " + dimension.value + " is not supported (uscal reads 3: x, y, frame)");
  }
  const Field& sizes = fields.Required("sizes");
  const std::vector<std::string_view> tokens = SplitBlanks(sizes.value);
  if (tokens.size() != static_cast<size_t>(*dims)) {
    ThrowInputError(path, sizes.line,
                    "sizes: expected " + std::to_string(*dims) + " numbers (dimension " +
                        dimension.value + "), found " + std::to_string(tokens.size()));
  }
  if (const Field* kinds = fields.Find("kinds")) {
    const std::vector<std::string_view> words = SplitBlanks(kinds->value);
    bool ok = words.size() == tokens.size() && (words.back() == "list" || words.back() == "time");
    for (size_t i = 0; ok && i + 1 < words.size(); ++i)
      ok = words[i] == "domain" || words[i] == "space";
    if (!ok) {
      ThrowInputError(
          path, kinds->line,
          "kinds: '" + kinds->value + "' is not supported (uscal reads domain domain list)");
    }
  }
  if (*dims == 4 && tokens[2] != "1" && tokens[2] != "0") {
    ThrowInputError(
        path, sizes.line,
        "sizes: " + sizes.value + ": a 3-D frame (more than one slice) is not supported");
  }
  return std::string(tokens[0]) + " " + std::string(tokens[1]) + " " + std::string(tokens.back());
}

}  // namespace

bool StartsWithNrrdMagic(std::FILE* file) {
  char magic[4] = {0, 0, 0, 0};
  const size_t got = std::fread(magic, 1, sizeof(magic), file);
  std::rewind(file);
  return got == 4 && std::string_view(magic, 4) == "NRRD";
}

MetafileHeader ReadNrrdSequenceHeader(std::FILE* file, const std::string& path) {
  std::string line;
  if (!ReadHeaderLine(file, path, 1, &line)) ThrowInputError(path, 1, "empty file");
  if (line.size() != 8 || line.rfind("NRRD000", 0) != 0 || line[7] < '1' || line[7] > '5') {
    ThrowInputError(path, 1, "'" + line.substr(0, 40) + "' is not a NRRD magic line (NRRD0001..5)");
  }
  NrrdFields fields(path);
  MetafileHeader header;
  std::map<std::string, int> line_of_key;
  auto add = [&](std::string key, std::string value, int line_number) {
    const auto [it, inserted] = line_of_key.emplace(key, line_number);
    if (!inserted) {
      ThrowInputError(
          path, line_number,
          "key " + key + " given twice (first on line " + std::to_string(it->second) + ")");
    }
    header.entries.push_back({std::move(key), std::move(value), line_number});
  };
  bool ended = false;
  int line_number = 1;
  while (ReadHeaderLine(file, path, ++line_number, &line)) {
    if (Trim(line).empty()) {
      ended = true;  // the pixels of a LOCAL file start after this line
      break;
    }
    if (line[0] == '#') continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos || colon == 0) {
      ThrowInputError(path, line_number, "expected 'field: value' or 'key:=value'");
    }
    const std::string name(Trim(std::string_view(line).substr(0, colon)));
    if (colon + 1 < line.size() && line[colon + 1] == '=') {
      std::string value(Trim(std::string_view(line).substr(colon + 2)));
      if (name == "ultrasound image orientation") {
        add("UltrasoundImageOrientation", std::move(value), line_number);
      } else if (name == "ultrasound image type") {
        if (value != "BRIGHTNESS") {
          ThrowInputError(path, line_number,
                          "ultrasound image type " + value +
                              " is not supported (uscal reads BRIGHTNESS, B-mode)");
        }
      } else if (name.rfind("Seq_Frame", 0) == 0 && name.size() > 7 &&
                 name.compare(name.size() - 7, 7, "_Status") == 0) {
        add(name.substr(0, name.size() - 6) + "ImageStatus", std::move(value), line_number);
      } else {
        add(name, std::move(value), line_number);
      }
      continue;
    }
    const std::string field = NrrdFields::Normalized(name);
    if (!fields.Known(field)) {
      ThrowInputError(path, line_number, "NRRD field '" + name + "' is not supported");
    }
    fields.Add(field, std::string(Trim(std::string_view(line).substr(colon + 1))), line_number);
  }
  const Field* data_file = fields.Find("data file");
  if (!ended && data_file == nullptr) {
    ThrowInputError(path, line_number, "the header ends without its blank line (truncated?)");
  }
  for (const char* skip : {"line skip", "byte skip"}) {
    const Field* field = fields.Find(skip);
    if (field != nullptr && field->value != "0") {
      ThrowInputError(path, field->line,
                      std::string(skip) + ": " + field->value + " is not supported (0)");
    }
  }
  const Field& type = fields.Required("type");
  if (!IsUint8(type.value)) {
    ThrowInputError(path, type.line,
                    "type: " + type.value + " is not supported (uscal reads uint8, 8-bit B-mode)");
  }
  const Field& encoding = fields.Required("encoding");
  const bool gzip = encoding.value == "gz" || encoding.value == "gzip";
  if (!gzip && encoding.value != "raw") {
    ThrowInputError(path, encoding.line,
                    "encoding: " + encoding.value + " is not supported (raw or gz)");
  }
  const Field& sizes = fields.Required("sizes");
  add("ObjectType", "Image", 1);
  add("NDims", "3", fields.Required("dimension").line);
  add("DimSize", DimSizeOf(fields, path), sizes.line);
  add("ElementType", "MET_UCHAR", type.line);
  add("BinaryData", "True", encoding.line);
  add("CompressedData", gzip ? "True" : "False", encoding.line);
  add("ElementDataFile", data_file != nullptr ? data_file->value : "LOCAL",
      data_file != nullptr ? data_file->line : line_number);
  const long offset = std::ftell(file);
  if (offset < 0) ThrowInputError(path, 0, "cannot tell the position after the header");
  header.data_offset = data_file != nullptr ? 0 : offset;
  return header;
}

}  // namespace uscal
