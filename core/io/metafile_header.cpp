#include "core/io/metafile_header.h"

#include <unordered_map>

#include "core/io/text_fields.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

const MetafileHeaderEntry* MetafileHeader::Find(std::string_view key) const {
  for (const MetafileHeaderEntry& entry : entries) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

// One line without its '\n'; false at end of file with nothing read. Blanks are held back
// until something else follows them, so trailing padding is never stored.
bool ReadHeaderLine(std::FILE* file, const std::string& path, int line_number, std::string* line) {
  line->clear();
  size_t pending_blanks = 0;
  int c = 0;
  bool any = false;
  while ((c = getc_unlocked(file)) != EOF) {
    any = true;
    if (c == '\n') return true;
    if (c == ' ' || c == '\t' || c == '\r') {
      ++pending_blanks;
      continue;
    }
    if (c == '\0') ThrowInputError(path, line_number, "binary data inside the text header");
    line->append(pending_blanks, ' ');
    pending_blanks = 0;
    line->push_back(static_cast<char>(c));
    if (line->size() > kMaxHeaderLineBytes) {
      ThrowInputError(path, line_number, "header line longer than 1 MiB: not a metafile header");
    }
  }
  return any;
}

MetafileHeader ReadMetafileHeader(std::FILE* file, const std::string& path) {
  MetafileHeader header;
  std::unordered_map<std::string, int> line_of_key;
  std::string line;
  bool warned = false;
  for (int line_number = 1;; ++line_number) {
    if (!ReadHeaderLine(file, path, line_number, &line)) {
      ThrowInputError(path, line_number,
                      "header ends without an ElementDataFile line (truncated or not a metafile)");
    }
    CleanInputLine(&line, path, line_number, &warned);  // a BOM, Latin-1 field values
    if (Trim(line).empty()) continue;
    const size_t equals = line.find('=');
    if (equals == std::string::npos) {
      ThrowInputError(path, line_number,
                      header.entries.empty()
                          ? "not a sequence file: line 1 is neither 'Key = Value' (MetaImage) "
                            "nor NRRD000N"
                          : "expected 'Key = Value'");
    }
    MetafileHeaderEntry entry{std::string(Trim(std::string_view(line).substr(0, equals))),
                              std::string(Trim(std::string_view(line).substr(equals + 1))),
                              line_number};
    if (entry.key.empty()) ThrowInputError(path, line_number, "empty key before '='");
    const auto [it, inserted] = line_of_key.emplace(entry.key, line_number);
    if (!inserted) {
      ThrowInputError(path, line_number,
                      "key " + entry.key + " given twice (first on line " +
                          std::to_string(it->second) + ")");
    }
    const bool last = entry.key == "ElementDataFile";
    header.entries.push_back(std::move(entry));
    if (last) break;
  }
  const long offset = std::ftell(file);
  if (offset < 0) ThrowInputError(path, 0, "cannot tell the position after the header");
  header.data_offset = offset;
  return header;
}

}  // namespace uscal
