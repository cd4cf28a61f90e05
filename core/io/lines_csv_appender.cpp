#include "core/io/lines_csv_appender.h"

#include <cerrno>
#include <cstring>

#include "core/io/lines_csv.h"
#include "core/util/errors.h"

namespace uscal {

LinesCsvAppender::LinesCsvAppender(std::string path) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(path_ + ": cannot create the observations file (" + std::strerror(errno) +
                     ")");
  }
  Put(LinesCsvHeader());
}

LinesCsvAppender::~LinesCsvAppender() {
  if (file_ != nullptr) std::fclose(file_);
}

void LinesCsvAppender::Append(const LineRecord& record) { Put(LinesCsvRow(record, path_)); }

void LinesCsvAppender::Put(const std::string& text) {
  // One write and a flush per row: after a kill -9 the kernel still holds every flushed row.
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
    throw InputError(path_ + ": writing the observations failed (" + std::strerror(errno) + ")");
  }
}

}  // namespace uscal
