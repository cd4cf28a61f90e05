#pragma once
// Runs a Python peer of tests/devices/slow/ (pyigtl_server.py, igtl_hostile_peer.py: pyigtl
// from PyPI, in the build tree's venv) and reads the port it serves on. Tests skip with a
// message when the venv or pyigtl is missing.
#include <cstdio>
#include <string>

namespace uscal::testing {

// The venv's python, or "" when it cannot import pyigtl (`why` says how to get it).
std::string PyigtlPython(std::string* why);

class PyigtlServer {
 public:
  // Starts the server script with these arguments; port() is 0 when it did not start.
  PyigtlServer(const std::string& python, const std::string& arguments,
               const std::string& script = "pyigtl_server.py");
  ~PyigtlServer();  // waits for the server to end (it ends by itself)
  PyigtlServer(const PyigtlServer&) = delete;
  PyigtlServer& operator=(const PyigtlServer&) = delete;
  int port() const { return port_; }

 private:
  std::FILE* pipe_ = nullptr;
  int port_ = 0;
};

}  // namespace uscal::testing
