#include "tests/devices/slow/pyigtl_peer.h"

#include <cstdlib>
#include <filesystem>

namespace uscal::testing {

std::string PyigtlPython(std::string* why) {
  const std::string python = std::string(USCAL_BINARY_DIR) + "/.venv/bin/python3";
  if (!std::filesystem::exists(python) ||
      std::system((python + " -c 'import pyigtl' > /dev/null 2>&1").c_str()) != 0) {
    *why = "pyigtl is not installed in " + std::string(USCAL_BINARY_DIR) +
           "/.venv: scripts/test.sh installs it (python3 -m venv build/.venv && "
           "build/.venv/bin/pip install pyigtl)";
    return "";
  }
  return python;
}

PyigtlServer::PyigtlServer(const std::string& python, const std::string& arguments,
                           const std::string& script) {
  const std::string command =
      python + " " + USCAL_SOURCE_DIR + "/tests/devices/slow/" + script + " " + arguments;
  pipe_ = ::popen(command.c_str(), "r");
  if (pipe_ == nullptr) return;
  char line[64] = {0};
  if (std::fgets(line, sizeof(line), pipe_) != nullptr) std::sscanf(line, "PORT %d", &port_);
}

PyigtlServer::~PyigtlServer() {
  if (pipe_ != nullptr) ::pclose(pipe_);
}

}  // namespace uscal::testing
