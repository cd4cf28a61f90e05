#include "core/util/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

// "<name>.tmp-<pid>" files beside `path` whose process is gone: what a killed writer left (a
// kill -9 runs no destructor). A live process's temporary file is its own business.
void RemoveStaleTemporaries(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  const std::string prefix = target.filename().string() + ".tmp-";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

// The path "-" is standard output (`--out -`, docs/cli.md). Its bytes wait in an anonymous
// temporary file and are copied out on Commit(), so a job that fails writes nothing there
// either, as with a file.
constexpr const char* kStandardOutputPath = "-";

bool CopyToStandardOutput(std::FILE* file) {
  if (std::fflush(file) != 0 || std::fseek(file, 0, SEEK_SET) != 0) return false;
  char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0) {
    if (std::fwrite(buffer, 1, n, stdout) != n) return false;
  }
  return std::ferror(file) == 0 && std::fflush(stdout) == 0;
}

}  // namespace

// Before the temporary file is opened: a target that is an input of this process (the CLI
// remembers its inputs, input_file.h) is refused, and dead writers' temporaries are removed.
AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  if (path_ == kStandardOutputPath) {
    file_ = std::tmpfile();
    if (file_ == nullptr) ThrowInputError("standard output", 0, std::strerror(errno));
    return;  // temp_path_ stays empty: nothing to rename or remove
  }
  if (const std::string input = InputAt(path_); !input.empty()) {
    ThrowInputError(path_, 0,
                    "is an input of this command (" + input + "); choose another output path");
  }
  RemoveStaleTemporaries(path_);
  temp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    ThrowInputError(path_, 0, std::string("cannot write: ") + std::strerror(errno));
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
    if (!temp_path_.empty()) std::remove(temp_path_.c_str());
  }
}

void AtomicFileWriter::Write(std::string_view bytes) { Write(bytes.data(), bytes.size()); }

void AtomicFileWriter::Write(const void* data, size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) failed_ = true;
}

void AtomicFileWriter::Commit() {
  if (file_ == nullptr) ThrowInputError(path_, 0, "internal: commit called twice");
  bool ok = !failed_ && std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  if (temp_path_.empty()) {  // standard output
    ok = CopyToStandardOutput(file_) && ok;
    std::fclose(file_);
    file_ = nullptr;
    if (!ok) ThrowInputError("standard output", 0, "write failed");
    return;
  }
  ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  if (!ok || std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    std::string why = std::strerror(errno);
    std::remove(temp_path_.c_str());
    ThrowInputError(path_, 0, "write failed: " + why);
  }
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  AtomicFileWriter writer(path);
  writer.Write(content);
  writer.Commit();
}

void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<AtomicFileWriter>> writers;
  for (const auto& [path, content] : files) {
    writers.push_back(std::make_unique<AtomicFileWriter>(path));
    writers.back()->Write(content);
  }
  for (auto& writer : writers) writer->Commit();
}

std::string ReadWholeFile(const std::string& path) { return ReadInputFile(path); }

}  // namespace uscal
