#pragma once
// Writes that never leave a partial file: data goes to a temporary file beside the target,
// which is renamed over the target only when all is written and flushed ("-": stdout, at Commit).
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace uscal {

class AtomicFileWriter {
 public:
  // Opens "<path>.tmp-<pid>" for writing; throws InputError if the folder is not writable.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();  // removes the temporary file unless Commit() succeeded
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void Write(std::string_view bytes);
  void Write(const void* data, size_t size);
  // Flushes, syncs and renames over the target. Throws InputError on any failure.
  void Commit();

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

// Whole-file convenience: content written atomically to path.
void WriteFileAtomically(const std::string& path, std::string_view content);

// Several files written as one: every temporary file is opened and written before any is
// renamed, so a folder that cannot be written (or a full disk) leaves none of them behind,
// not the first few. Each entry is (path, content).
void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string ReadWholeFile(const std::string& path);

}  // namespace uscal
