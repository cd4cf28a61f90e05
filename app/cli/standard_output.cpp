#include "app/cli/standard_output.h"

#include "core/util/errors.h"

namespace uscal::cli {

// The writers of core/ take "-" for standard output (core/util/atomic_file.h).
bool IsStandardOutput(const std::string& path) { return path == "-"; }

void RefuseStandardOutput(const std::string& flag, const std::string& path, const std::string& what,
                          const std::string& instead) {
  if (IsStandardOutput(path)) {
    throw InputError(flag + " -: " + what + " cannot go to standard output; give " + instead);
  }
}

std::FILE* SummaryStream(const std::string& out) { return IsStandardOutput(out) ? stderr : stdout; }

}  // namespace uscal::cli
