#include "app/cli/global_flags.h"

#include <cstdint>
#include <vector>

#include "app/cli/progress_line.h"
#include "app/version.h"
#include "core/util/input_file.h"
#include "core/util/log.h"

namespace uscal::cli {

namespace {

// Warnings and errors always; the rest with --verbose. Through PrintLineAboveProgress so a
// log line never lands in the middle of a progress line.
void SendLogToStderr(bool verbose) {
  SetLogSink([verbose](LogLevel level, const std::string& line) {
    if (verbose || level >= LogLevel::kWarning) {
      PrintLineAboveProgress(std::string(LogLevelName(level)) + ": " + line);
    }
  });
}

// The command line of `app` as typed: "uscal evaluate".
std::string CommandPath(const CLI::App& app) {
  const CLI::App* parent = app.get_parent();
  return parent == nullptr ? app.get_name() : CommandPath(*parent) + " " + app.get_name();
}

}  // namespace

void AddGlobalFlags(CLI::App& app) {
  app.set_version_flag("--version", app::VersionReport("uscal"), "print the version and exit");
  app.set_help_all_flag("--help-all", "print the help of every subcommand and exit");
  app.add_flag_callback("--verbose", [] { SendLogToStderr(true); },
                        "log every event on stderr (state transitions of the components)");
  app.add_flag_callback("--quiet", [] { SetProgressLinesQuiet(true); },
                        "no progress lines (they are drawn only on a terminal anyway)");
  // Set as soon as it is parsed, before the subcommand reads anything.
  app.add_option_function<long long>(
         "--max-input-mb",
         [](long long megabytes) {
           SetInputSizeLimitOverride(static_cast<std::uint64_t>(megabytes) * 1'000'000);
         },
         "largest text input read, MB (default 256 for CSV, 16 for JSON, XML and other text; "
         "also USCAL_MAX_INPUT_MB)")
      ->check(CLI::PositiveNumber)
      ->trigger_on_parse();
  app.fallthrough();  // the flags above after the subcommand too
  SendLogToStderr(false);
}

std::string SubcommandError(const CLI::App& app) {
  const CLI::App* level = &app;
  while (true) {
    const std::vector<const CLI::App*> parsed =
        level->get_subcommands([](const CLI::App* sub) { return sub->parsed(); });
    if (parsed.empty()) break;
    level = parsed.front();
  }
  std::string names;
  for (const CLI::App* sub : level->get_subcommands({})) {
    if (!sub->get_name().empty()) names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (names.empty()) return "";
  // With fallthrough, a word no subcommand took may have been passed up to a parent.
  std::vector<std::string> left;
  for (const CLI::App* holder = level; holder != nullptr && left.empty();
       holder = holder->get_parent()) {
    left = holder->remaining();
  }
  if (left.empty()) return "give a subcommand of " + CommandPath(*level) + ": " + names;
  if (left.front().empty() || left.front()[0] == '-') return "";
  return "unknown subcommand '" + left.front() + "' of " + CommandPath(*level) + " (one of " +
         names + ")";
}

}  // namespace uscal::cli
