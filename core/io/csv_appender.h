#pragma once
// A CSV written row by row as observations arrive (the live calibration's: a lines CSV,
// docs/formats.md 2.2, or a points CSV, 2.1): each row is flushed to the operating system
// before Append returns, in one write() of the whole row, so a process killed at any moment
// leaves a file that ReadLinesCsv / ReadPointsCsv read with every row appended before the
// kill. Not atomic by design: like the sequence recorder, it keeps what arrived.
#include <cstdio>
#include <string>

namespace uscal {

class CsvAppender {
 public:
  // Creates (truncates) `path` and writes `header` (one line with its newline); throws
  // InputError when it cannot.
  CsvAppender(std::string path, const std::string& header);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;

  // `rows`: whole lines with their newlines (LinesCsvRow, PointsCsvRow). Throws InputError
  // naming the file when they cannot be written.
  void Append(const std::string& rows);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace uscal
