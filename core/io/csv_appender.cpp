#include "core/io/csv_appender.h"

#include <cerrno>
#include <cstring>

#include "core/util/errors.h"

namespace uscal {

CsvAppender::CsvAppender(std::string path, const std::string& header) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(path_ + ": cannot create the observations file (" + std::strerror(errno) +
                     ")");
  }
  Append(header);
}

CsvAppender::~CsvAppender() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvAppender::Append(const std::string& rows) {
  // One write and a flush per call: after a kill -9 the kernel still holds every flushed row.
  if (std::fwrite(rows.data(), 1, rows.size(), file_) != rows.size() || std::fflush(file_) != 0) {
    throw InputError(path_ + ": writing the observations failed (" + std::strerror(errno) + ")");
  }
}

}  // namespace uscal
