#pragma once
// A lines CSV (docs/formats.md 2.2) written row by row as frames are segmented (the live
// calibration's observations): each row is flushed to the operating system before Append
// returns, in one write() of the whole row, so a process killed at any moment leaves a file
// that ReadLinesCsv reads with every frame appended before the kill. Not atomic by design:
// like the sequence recorder, it keeps what arrived.
#include <cstdio>
#include <string>

#include "core/data/line_record.h"

namespace uscal {

class LinesCsvAppender {
 public:
  // Creates (truncates) `path` and writes the header; throws InputError when it cannot.
  explicit LinesCsvAppender(std::string path);
  ~LinesCsvAppender();
  LinesCsvAppender(const LinesCsvAppender&) = delete;
  LinesCsvAppender& operator=(const LinesCsvAppender&) = delete;

  // Throws InputError naming the file when the row cannot be written.
  void Append(const LineRecord& record);
  const std::string& path() const { return path_; }

 private:
  void Put(const std::string& text);

  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace uscal
