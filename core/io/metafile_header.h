#pragma once
// The text header of a MetaImage file (docs/formats.md 1.1): one `Key = Value` a line, ending
// with the ElementDataFile line, after which the pixel data of a LOCAL file starts.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace uscal {

struct MetafileHeaderEntry {
  std::string key;
  std::string value;  // trimmed: real files pad values with trailing spaces
  int line = 0;       // 1-based, for messages
};

struct MetafileHeader {
  std::vector<MetafileHeaderEntry> entries;  // file order, ElementDataFile last
  std::int64_t data_offset = 0;              // first byte after the ElementDataFile line

  // nullptr when the key is absent.
  const MetafileHeaderEntry* Find(std::string_view key) const;
};

// Reads from the start of `file` up to and including the ElementDataFile line. Throws
// InputError naming `path` and the line on a line that is not `Key = Value`, a key given
// twice, a line longer than kMaxHeaderLineBytes, or a header without ElementDataFile.
// Trailing blanks are dropped while reading, so padding costs no memory.
MetafileHeader ReadMetafileHeader(std::FILE* file, const std::string& path);

inline constexpr size_t kMaxHeaderLineBytes = size_t{1} << 20;

// One header line without its '\n' and trailing blanks; false at end of file with nothing
// read. Throws InputError on a NUL byte or a line longer than kMaxHeaderLineBytes.
bool ReadHeaderLine(std::FILE* file, const std::string& path, int line_number, std::string* line);

}  // namespace uscal
