#pragma once
// The flags of `uscal` itself, given before or after the subcommand (docs/cli.md):
// --version, --help-all; --verbose: every log line (the components' state transitions,
// requests they refused, warnings) on stderr; --quiet: no progress lines; --max-input-mb N:
// the largest text input read (core/util/input_file.h).
#include <CLI/CLI.hpp>
#include <string>

namespace uscal::cli {

void AddGlobalFlags(CLI::App& app);

// After a parse error of `app`: "unknown subcommand 'X' of uscal evaluate (one of ...)" when
// the first word left over names no subcommand where one is expected, "give a subcommand of
// ..." when none was given; "" for any other error.
std::string SubcommandError(const CLI::App& app);

}  // namespace uscal::cli
