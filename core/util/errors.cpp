#include "core/util/errors.h"

namespace uscal {

std::string InputErrorText(const std::string& file, int line, const std::string& message) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  return text + ": " + message;
}

void ThrowInputError(const std::string& file, int line, const std::string& message) {
  throw InputError(InputErrorText(file, line, message));
}

}  // namespace uscal
