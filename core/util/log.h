#pragma once
// A very small process-wide log. Components write one line per event (state transitions,
// rejected requests, warnings); the CLI sends it to stderr with --verbose, the GUI shows it
// in its log panel. A sink is a function, so tests can capture lines.
#include <functional>
#include <string>

namespace uscal {

enum class LogLevel { kDebug, kInfo, kWarning, kError };

const char* LogLevelName(LogLevel level);

using LogSink = std::function<void(LogLevel level, const std::string& line)>;

// Replaces the sink (thread safe); returns the previous one. The default sink prints
// warnings and errors to stderr.
LogSink SetLogSink(LogSink sink);

void Log(LogLevel level, const std::string& line);
inline void LogInfo(const std::string& line) { Log(LogLevel::kInfo, line); }
inline void LogWarning(const std::string& line) { Log(LogLevel::kWarning, line); }

}  // namespace uscal
