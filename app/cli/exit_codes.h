#pragma once
// Exit codes of the CLI contract (shared docs, cli.md).
#include <functional>

namespace uscal::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;       // bad usage or bad input: one line on stderr
constexpr int kExitUnidentifiable = 3; // the data cannot determine the answer

// Runs `body`, turning InputError into exit 2 and UnidentifiableError into exit 3, each with
// one line "uscal: <message>" on stderr.
int RunReportingErrors(const std::function<int()>& body);

}  // namespace uscal::cli
