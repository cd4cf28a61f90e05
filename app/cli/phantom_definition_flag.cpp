#include "app/cli/phantom_definition_flag.h"

#include <filesystem>
#include <system_error>

#include "core/util/errors.h"
#include "core/util/resource_paths.h"

namespace uscal::cli {

std::string PhantomDefinitionFile(const std::string& value) {
  if (value.empty()) return value;  // not given
  const std::filesystem::path path(value);
  std::error_code error;
  if (std::filesystem::exists(path, error) || path.has_parent_path() || path.has_extension()) {
    return value;  // a file: its reader names what is wrong with it
  }
  const std::string built_in = BuiltInPhantomDefinitionPath(value);
  if (!built_in.empty() && std::filesystem::exists(built_in, error)) return built_in;
  const std::string names = BuiltInPhantomDefinitionNames();
  throw InputError("--phantom-def " + value + ": no such file, nor a built-in definition (" +
                   (names.empty() ? "none found: no resource folder" : names) + ")");
}

}  // namespace uscal::cli
