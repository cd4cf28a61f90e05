#include "core/util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "core/util/errors.h"
#include "core/util/log.h"

namespace uscal {

namespace {

constexpr std::uint64_t kMegabyte = 1'000'000;
constexpr const char* kLatin1Warning =
    "not UTF-8; read as Latin-1 (ISO 8859-1), check the accented letters";

std::atomic<std::uint64_t>& LimitOverride() {
  static std::atomic<std::uint64_t> limit{[] {
    const char* text = std::getenv("USCAL_MAX_INPUT_MB");
    const long long megabytes = text != nullptr ? std::atoll(text) : 0;
    return megabytes > 0 ? static_cast<std::uint64_t>(megabytes) * kMegabyte : 0;
  }()};
  return limit;
}

struct InputRegistry {
  std::mutex mutex;
  bool on = false;
  std::map<std::pair<dev_t, ino_t>, std::string> files;  // (device, inode) -> path as given
};

InputRegistry& Inputs() {
  static InputRegistry registry;
  return registry;
}

void Remember(const struct stat& status, const std::string& path) {
  InputRegistry& registry = Inputs();
  std::lock_guard<std::mutex> lock(registry.mutex);
  if (registry.on) registry.files.emplace(std::make_pair(status.st_dev, status.st_ino), path);
}

const char* KindName(InputKind kind) {
  switch (kind) {
    case InputKind::kCsv:
      return "a CSV file";
    case InputKind::kJson:
      return "a JSON file";
    case InputKind::kXml:
      return "an XML file";
    case InputKind::kText:
      return "a text file";
    case InputKind::kBinary:
      return "a file";
  }
  return "a file";
}

std::string WhatIsNotRegular(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (pipe), not a file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a file";
  if (S_ISSOCK(mode)) return "is a socket, not a file";
  return "is not a regular file";
}

std::string Megabytes(std::uint64_t bytes) {
  return std::to_string((bytes + kMegabyte - 1) / kMegabyte) + " MB";
}

// Empty when `status` is of a regular file within the cap of `kind`.
std::string StatProblem(const struct stat& status, InputKind kind) {
  if (!S_ISREG(status.st_mode)) return WhatIsNotRegular(status.st_mode);
  const std::uint64_t limit = InputSizeLimit(kind);
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (limit > 0 && size > limit) {
    return "is " + Megabytes(size) + ", more than the " + Megabytes(limit) + " " + KindName(kind) +
           " may have (raise it with --max-input-mb)";
  }
  return "";
}

bool EndsWithNoCase(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         std::equal(suffix.begin(), suffix.end(), text.end() - suffix.size(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

int LineAt(std::string_view text, size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

std::string Latin1ToUtf8(std::string_view text) {
  std::string utf8;
  utf8.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      utf8 += c;
    } else {
      utf8 += static_cast<char>(0xC0 | (byte >> 6));
      utf8 += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return utf8;
}

}  // namespace

InputKind InputKindOf(const std::string& path) {
  if (EndsWithNoCase(path, ".csv")) return InputKind::kCsv;
  if (EndsWithNoCase(path, ".json")) return InputKind::kJson;
  if (EndsWithNoCase(path, ".xml")) return InputKind::kXml;
  return InputKind::kText;
}

std::uint64_t InputSizeLimit(InputKind kind) {
  if (kind == InputKind::kBinary) return 0;
  if (const std::uint64_t limit = LimitOverride().load(); limit > 0) return limit;
  return kind == InputKind::kCsv ? 256 * kMegabyte : 16 * kMegabyte;
}

void SetInputSizeLimitOverride(std::uint64_t bytes) { LimitOverride().store(bytes); }

std::string InputFileProblem(const std::string& path, InputKind kind) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) {
    return std::string("cannot open file: ") +
           (errno == ENOENT ? "no such file" : std::strerror(errno));
  }
  if (std::string problem = StatProblem(status, kind); !problem.empty()) return problem;
  if (::access(path.c_str(), R_OK) != 0)
    return std::string("cannot open file: ") + std::strerror(errno);
  return "";
}

std::uint64_t CheckInputFile(const std::string& path, InputKind kind) {
  if (const std::string problem = InputFileProblem(path, kind); !problem.empty()) {
    ThrowInputError(path, 0, problem);
  }
  struct stat status {};
  ::stat(path.c_str(), &status);
  Remember(status, path);
  return static_cast<std::uint64_t>(status.st_size);
}

void RememberInputs(bool on) {
  InputRegistry& registry = Inputs();
  std::lock_guard<std::mutex> lock(registry.mutex);
  registry.on = on;
  if (!on) registry.files.clear();
}

std::string InputAt(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return "";
  InputRegistry& registry = Inputs();
  std::lock_guard<std::mutex> lock(registry.mutex);
  const auto it = registry.files.find({status.st_dev, status.st_ino});
  return it == registry.files.end() ? "" : it->second;
}

void ForgetInput(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return;
  InputRegistry& registry = Inputs();
  std::lock_guard<std::mutex> lock(registry.mutex);
  registry.files.erase({status.st_dev, status.st_ino});
}

std::string ReadInputFile(const std::string& path, InputKind kind) {
  CheckInputFile(path, kind);
  // O_NONBLOCK: should the path have become a FIFO since the check, open() must not wait.
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor < 0) ThrowInputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat status {};
  std::string bytes;
  try {
    if (::fstat(descriptor, &status) != 0) ThrowInputError(path, 0, "cannot read: fstat failed");
    if (const std::string problem = StatProblem(status, kind); !problem.empty())
      ThrowInputError(path, 0, problem);
    // A file that grows while it is read is read up to its cap, then refused.
    const std::uint64_t limit = InputSizeLimit(kind);
    bytes.resize(static_cast<size_t>(status.st_size));
    size_t have = 0;
    while (true) {
      if (have == bytes.size()) bytes.resize(std::max<size_t>(4096, bytes.size() * 2));
      const ssize_t got = ::read(descriptor, bytes.data() + have, bytes.size() - have);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) ThrowInputError(path, 0, std::string("read error: ") + std::strerror(errno));
      if (got == 0) break;
      have += static_cast<size_t>(got);
      if (limit > 0 && have > limit) {
        ThrowInputError(path, 0,
                        "grew past the " + Megabytes(limit) + " " + KindName(kind) +
                            " may have while it was read");
      }
    }
    bytes.resize(have);
  } catch (...) {
    ::close(descriptor);
    throw;
  }
  ::close(descriptor);
  return bytes;
}

size_t FirstInvalidUtf8(std::string_view text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const size_t size = text.size();
  size_t i = 0;
  while (i < size) {
    const unsigned char lead = bytes[i];
    if (lead < 0x80) {
      ++i;
      continue;
    }
    size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;   // no overlong forms
      if (lead == 0xED) high = 0x9F;  // no surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;  // nothing beyond U+10FFFF
    } else {
      return i;
    }
    if (i + length > size || bytes[i + 1] < low || bytes[i + 1] > high) return i;
    for (size_t k = 2; k < length; ++k) {
      if ((bytes[i + k] & 0xC0) != 0x80) return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

namespace {

// Text has no control bytes but tab, line feed, vertical tab, form feed and carriage return:
// anything else (NUL, ESC, DEL, ...) means binary data, not text in some other encoding.
void RefuseBinary(std::string_view text, const std::string& path, int first_line) {
  const auto is_binary = [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte < 0x20 && (byte < '\t' || byte > '\r')) || byte == 0x7F;
  };
  const auto at = std::find_if(text.begin(), text.end(), is_binary);
  if (at == text.end()) return;
  char what[48];
  std::snprintf(what, sizeof(what), *at == '\0' ? "a NUL byte" : "control byte 0x%02X",
                static_cast<unsigned char>(*at));
  ThrowInputError(path, first_line - 1 + LineAt(text, static_cast<size_t>(at - text.begin())),
                  std::string("binary data (") + what + ") in a text file");
}

// One warning per file and process, however often the file is read.
void WarnLatin1(const std::string& path, int line) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  std::lock_guard<std::mutex> lock(mutex);
  if (warned.insert(path).second) LogWarning(InputErrorText(path, line, kLatin1Warning));
}

}  // namespace

std::string CleanInputText(std::string text, const std::string& path) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  RefuseBinary(text, path, 1);
  const size_t invalid = FirstInvalidUtf8(text);
  if (invalid == std::string::npos) return text;
  WarnLatin1(path, LineAt(text, invalid));
  return Latin1ToUtf8(text);
}

TextLineReader::TextLineReader(std::string path) : path_(std::move(path)) {
  CheckInputFile(path_, InputKind::kBinary);
  descriptor_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor_ < 0)
    ThrowInputError(path_, 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat status {};
  if (::fstat(descriptor_, &status) != 0 || !S_ISREG(status.st_mode)) {
    ::close(descriptor_);
    ThrowInputError(path_, 0, "is not a regular file");
  }
}

TextLineReader::~TextLineReader() { ::close(descriptor_); }

bool TextLineReader::Next(std::string* line) {
  constexpr size_t kMaxLine = 1 << 20;
  constexpr size_t kBlock = 1 << 16;
  size_t end = buffer_.find('\n', start_);
  while (end == std::string::npos && !at_end_) {
    if (buffer_.size() - start_ > kMaxLine)
      ThrowInputError(path_, line_number_ + 1, "a line longer than 1 MB");
    buffer_.erase(0, start_);
    start_ = 0;
    const size_t have = buffer_.size();
    buffer_.resize(have + kBlock);
    ssize_t got = 0;
    do {
      got = ::read(descriptor_, buffer_.data() + have, kBlock);
    } while (got < 0 && errno == EINTR);
    if (got < 0) ThrowInputError(path_, 0, std::string("read error: ") + std::strerror(errno));
    buffer_.resize(have + static_cast<size_t>(got));
    at_end_ = got == 0;
    end = buffer_.find('\n', have);
  }
  if (start_ == buffer_.size() && at_end_) return false;
  if (end == std::string::npos) end = buffer_.size();
  line->assign(buffer_, start_, end - start_);
  start_ = std::min(end + 1, buffer_.size());
  CleanInputLine(line, path_, ++line_number_, &warned_);
  return true;
}

void CleanInputLine(std::string* line, const std::string& path, int line_number, bool* warned) {
  if (line_number == 1 && line->rfind("\xEF\xBB\xBF", 0) == 0) line->erase(0, 3);
  RefuseBinary(*line, path, line_number);
  if (FirstInvalidUtf8(*line) == std::string::npos) return;
  if (!*warned) WarnLatin1(path, line_number);
  *warned = true;
  *line = Latin1ToUtf8(*line);
}

std::string ReadTextFile(const std::string& path, InputKind kind) {
  return CleanInputText(ReadInputFile(path, kind), path);
}

std::string ReadTextFile(const std::string& path) { return ReadTextFile(path, InputKindOf(path)); }

}  // namespace uscal
