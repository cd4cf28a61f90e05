#include "tests/test_support.h"

#include <filesystem>

namespace uscal::testing {

std::string SharedDataPath(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(USCAL_SHARED_DATA_DIR) / name;
  return std::filesystem::exists(path) ? std::filesystem::canonical(path).string() : "";
}

std::string TempDir(const std::string& test_name) {
  const std::filesystem::path dir =
      std::filesystem::path(USCAL_BINARY_DIR) / "test-output" / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace uscal::testing
