#pragma once
// `--out -` (docs/cli.md): a text output (CSV, XML, JSON, .tfm, Markdown) goes to standard
// output (core/util/atomic_file.h) and the command's summary to stderr, so the data can be
// piped. Binary outputs and folders refuse "-" with one line.
#include <cstdio>
#include <string>

namespace uscal::cli {

bool IsStandardOutput(const std::string& path);

// InputError "<flag> -: <what> cannot go to standard output; give <instead>" for "-".
void RefuseStandardOutput(const std::string& flag, const std::string& path, const std::string& what,
                          const std::string& instead = "a file name");

// Where a command prints its summary: stderr when `out` is standard output, else stdout.
std::FILE* SummaryStream(const std::string& out);

}  // namespace uscal::cli
