#include "app/cli/exit_codes.h"

#include <iostream>

#include "core/util/errors.h"

namespace uscal::cli {

int RunReportingErrors(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "uscal: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const UnidentifiableError& e) {
    std::cerr << "uscal: " << e.what() << "\n";
    return kExitUnidentifiable;
  }
}

}  // namespace uscal::cli
