#pragma once
// The two kinds of failure the user must be told about (docs/cli.md, exit codes).
// Everything else is a bug and may surface as a crash in tests.
#include <stdexcept>
#include <string>

namespace uscal {

// Bad input: a file, a line or a key that is wrong. what() is one line that names the
// file (and line or key) and says what is wrong. The CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The data cannot determine the answer (for example degenerate probe motion). what() says
// what is missing and what to do. The CLI prints it and exits with code 3.
class UnidentifiableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file: message", "file:line: message" (line > 0), the prefix used by every reader.
std::string InputErrorText(const std::string& file, int line, const std::string& message);

[[noreturn]] void ThrowInputError(const std::string& file, int line, const std::string& message);

}  // namespace uscal
