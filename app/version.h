#pragma once
// The version uscal and uscal-studio print with --version: the CMake project version and the
// git description of the commit built (cmake/UscalVersion.cmake), e.g. "0.1.0 (git 0d32735)".
#include <string>

namespace uscal::app {

std::string VersionText();

// What --version prints: "<program> <VersionText()>" and, on a second line, the resource
// folder in use ("resources: /usr/share/uscal", core/util/resource_paths.h).
std::string VersionReport(const std::string& program);

// Prints VersionReport(program) on stdout and returns true when an argument is --version, so
// that uscal-studio answers before it needs a display.
bool PrintVersionIfAsked(int argc, char** argv, const std::string& program);

}  // namespace uscal::app
