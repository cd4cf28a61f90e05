#include "core/util/resource_paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace uscal {

namespace {

namespace fs = std::filesystem;

bool IsDirectory(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

// <folder of the running executable>/../share/uscal (Linux: /proc/self/exe).
fs::path InstalledResourceDirectory() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return executable.parent_path().parent_path() / "share" / "uscal";
}

}  // namespace

std::string ResourceDirectory() {
  if (const char* override_dir = std::getenv("USCAL_RESOURCE_DIR");
      override_dir != nullptr && *override_dir != '\0') {
    return override_dir;
  }
  const fs::path installed = InstalledResourceDirectory();
  if (!installed.empty() && IsDirectory(installed)) return installed.lexically_normal().string();
  const fs::path source_tree = USCAL_SOURCE_RESOURCE_DIR;  // set by core/util/CMakeLists.txt
  return IsDirectory(source_tree) ? source_tree.string() : std::string();
}

std::string ResourcePath(const std::string& relative) {
  const std::string folder = ResourceDirectory();
  return folder.empty() ? std::string() : folder + "/" + relative;
}

std::string BuiltInPhantomDefinitionPath(const std::string& name) {
  return ResourcePath("phantoms/" + name + ".json");
}

std::string BuiltInPhantomDefinitionNames() {
  std::vector<std::string> names;
  std::error_code error;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(ResourcePath("phantoms"), error)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace uscal
