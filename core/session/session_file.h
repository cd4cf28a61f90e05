#pragma once
// The session file (JSON): a SessionDocument, written atomically (AtomicFileWriter) so a
// crash mid-write leaves the previous file intact. Keys are documented in docs/gui.md.
// Reading checks every key and value: a bad file is an InputError naming the file and the
// key ("session.json: roi.width: expected a number"), never a half-restored session.
#include <string>

#include "core/session/session_document.h"

namespace uscal {

inline constexpr const char* kSessionFormat = "uscal-session";
// Version 2 added annotations, wire_ranges and tip_in_stylus; version 1 files still open.
inline constexpr int kSessionVersion = 2;

std::string SessionToJson(const SessionDocument& document);
// `file` names the source in error messages.
SessionDocument SessionFromJson(const std::string& text, const std::string& file);

void WriteSessionFile(const SessionDocument& document, const std::string& path);
SessionDocument ReadSessionFile(const std::string& path);

}  // namespace uscal
