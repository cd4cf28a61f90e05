#pragma once
// What every reader checks before it trusts a file: that it is a readable regular file (not a
// folder, a FIFO that blocks forever or a device that never ends, such as /dev/zero), that a
// text file is no larger than its kind can sensibly be (checked before a byte is read), and
// that its text is UTF-8. One place, so that every reader refuses the same things with the
// same words. Readers of formats that are not text (pixels) use CheckInputFile alone.
#include <cstdint>
#include <string>
#include <string_view>

namespace uscal {

// The kind of an input file, for its size cap: 256 MB for CSV (millions of rows), 16 MB for
// JSON and XML (definitions and results), 16 MB for other small text (.tfm, markdown);
// binary data (pixels) has no cap here, its readers check the sizes their headers claim.
enum class InputKind { kCsv, kJson, kXml, kText, kBinary };

// CSV, JSON or XML by the file's extension (case-insensitive); kText otherwise.
InputKind InputKindOf(const std::string& path);

// The cap in bytes for a kind (0 = none): the default above, or the override.
std::uint64_t InputSizeLimit(InputKind kind);
// One cap for every text kind (uscal --max-input-mb, or USCAL_MAX_INPUT_MB in the
// environment); 0 restores the defaults.
void SetInputSizeLimitOverride(std::uint64_t bytes);

// Throws InputError naming the file unless it exists, is a regular file (or a symbolic link to
// one), can be read, and is within the cap of its kind. The message says why:
// "cannot open file: no such file",
// "is a directory, not a file", "is a FIFO (pipe), not a file", "is a device, not a file",
// "is 300 MB, more than the 256 MB a CSV file may have (--max-input-mb)". Returns the size.
std::uint64_t CheckInputFile(const std::string& path, InputKind kind);
// The same reason without the path, empty when the file can be read (for a reader that names
// the file in its own words, such as a metafile's ElementDataFile).
std::string InputFileProblem(const std::string& path, InputKind kind);

// The bytes of a checked file (CheckInputFile first).
std::string ReadInputFile(const std::string& path, InputKind kind = InputKind::kBinary);

// The text of a checked file of a text kind: a UTF-8 byte order mark is dropped; binary bytes
// (NUL and the control bytes other than tab, line and page breaks) are refused with the line
// ("file:3: binary data (a NUL byte) in a text file"); text that is not valid UTF-8
// is read as Latin-1 (converted to UTF-8) with one warning that names the file and the line of
// the first such byte, so no reader and no JSON writer ever sees invalid UTF-8.
std::string ReadTextFile(const std::string& path, InputKind kind);
std::string ReadTextFile(const std::string& path);  // kind by extension (InputKindOf)

// The same for text already in memory (a parser given a buffer, a fuzzer): BOM dropped, binary
// bytes refused, Latin-1 converted with a warning naming `path` (once per path and process).
std::string CleanInputText(std::string text, const std::string& path);

// A checked text file read line by line in bounded memory, for files larger than the caps
// (uscal info on a points CSV of millions of rows): no size cap, a line of at most 1 MB; the
// same BOM, binary-byte and Latin-1 rules as ReadTextFile, applied line by line.
class TextLineReader {
 public:
  explicit TextLineReader(std::string path);
  ~TextLineReader();
  TextLineReader(const TextLineReader&) = delete;
  TextLineReader& operator=(const TextLineReader&) = delete;

  // The next line without its '\n'; false at the end.
  bool Next(std::string* line);
  int line_number() const { return line_number_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int descriptor_ = -1;
  std::string buffer_;
  size_t start_ = 0;
  bool at_end_ = false;
  bool warned_ = false;
  int line_number_ = 0;
};

// Outputs that would overwrite an input (uscal detect-lines X.igs.mha --out X.igs.mha). When
// remembering is on (the CLI turns it on; a long-lived GUI, which saves over what it opened,
// does not), every file that CheckInputFile passes is remembered by device and inode, and
// AtomicFileWriter refuses to replace one: "OUT: is an input of this command (IN); ...".
void RememberInputs(bool on);
// Empty, or the input path that `path` is (the same file, by any name or link).
std::string InputAt(const std::string& path);
// For a file read in order to be updated in place (a report appended to).
void ForgetInput(const std::string& path);

// The same for one line of a text read line by line (line_number from 1: a BOM is dropped from
// line 1); `warned` keeps the Latin-1 warning to one per file.
void CleanInputLine(std::string* line, const std::string& path, int line_number, bool* warned);

// Offset of the first byte that breaks UTF-8 (overlong forms, surrogates and values beyond
// U+10FFFF included), or npos when all of `text` is valid.
size_t FirstInvalidUtf8(std::string_view text);

}  // namespace uscal
