#pragma once
// One function per subcommand (cli.md). Each adds its CLI11 subcommand to `app` with a
// callback that does the work; a callback returns its exit code through `*exit_code`.
#include <CLI/CLI.hpp>

namespace uscal::cli {

// Declarations are added here, one line per subcommand, e.g.
// void AddInfoCommand(CLI::App& app, int* exit_code);
void AddBenchCommand(CLI::App& app, int* exit_code);

}  // namespace uscal::cli
