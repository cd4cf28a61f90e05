#pragma once
// Running the built programs as a user does, for the tests of app/.
#include <string>

#include "tests/test_support.h"

namespace uscal::testing {

// The built uscal and uscal-studio.
std::string UscalPath();
std::string StudioPath();

// `command` on a pseudo-terminal (stdin, stdout and stderr the same terminal): what the
// terminal showed, and the exit code.
CliRun RunOnTerminal(const std::string& command);

// A small simulated single-wall scan written by the CLI into dir (frames frames).
std::string SimulatedPlaneScan(const std::string& dir, int frames);

}  // namespace uscal::testing
