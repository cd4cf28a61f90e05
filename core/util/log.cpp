#include "core/util/log.h"

#include <iostream>
#include <mutex>

namespace uscal {

namespace {
std::mutex& SinkMutex() {
  static std::mutex mutex;
  return mutex;
}
LogSink& Sink() {
  static LogSink sink = [](LogLevel level, const std::string& line) {
    if (level >= LogLevel::kWarning) std::cerr << LogLevelName(level) << ": " << line << "\n";
  };
  return sink;
}
}  // namespace

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kError: return "error";
  }
  return "?";
}

LogSink SetLogSink(LogSink sink) {
  std::lock_guard<std::mutex> lock(SinkMutex());
  LogSink previous = std::move(Sink());
  Sink() = std::move(sink);
  return previous;
}

void Log(LogLevel level, const std::string& line) {
  std::lock_guard<std::mutex> lock(SinkMutex());
  if (Sink()) Sink()(level, line);
}

}  // namespace uscal
