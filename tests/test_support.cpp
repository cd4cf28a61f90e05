#include "tests/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/util/atomic_file.h"

namespace uscal::testing {

std::string SharedDataPath(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(USCAL_SHARED_DATA_DIR) / name;
  return std::filesystem::exists(path) ? std::filesystem::canonical(path).string() : "";
}

CliRun RunUscal(const std::string& dir, const std::string& arguments) {
  return RunShell(dir, std::string(USCAL_BINARY_DIR) + "/app/uscal " + arguments);
}

CliRun RunShell(const std::string& dir, const std::string& command) {
  const std::string redirected =
      command + " </dev/null >" + dir + "/out.txt 2>" + dir + "/err.txt";
  const int status = std::system(redirected.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadWholeFile(dir + "/out.txt");
  run.err = ReadWholeFile(dir + "/err.txt");
  return run;
}

std::string TempDir(const std::string& test_name) {
  const std::filesystem::path dir =
      std::filesystem::path(USCAL_BINARY_DIR) / "test-output" /
      (test_name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace uscal::testing
