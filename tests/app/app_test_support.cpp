#include "tests/app/app_test_support.h"

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

namespace uscal::testing {

std::string UscalPath() { return std::string(USCAL_BINARY_DIR) + "/app/uscal"; }
std::string StudioPath() { return std::string(USCAL_BINARY_DIR) + "/app/uscal-studio"; }

CliRun RunOnTerminal(const std::string& command) {
  CliRun run;
  int terminal = -1;
  winsize size{};
  size.ws_row = 40;
  size.ws_col = 120;
  const pid_t child = ::forkpty(&terminal, nullptr, nullptr, &size);
  if (child < 0) return run;
  if (child == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(terminal, buffer, sizeof(buffer));
    if (n > 0) {
      run.out.append(buffer, static_cast<size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO: the child closed the terminal
    }
  }
  ::close(terminal);
  int status = 0;
  ::waitpid(child, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string SimulatedPlaneScan(const std::string& dir, int frames) {
  const std::string path = dir + "/plane.igs.mha";
  const CliRun run = RunShell(dir, UscalPath() + " simulate --phantom single-wall --frames " +
                                       std::to_string(frames) + " --seed 3 --out " + path);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return path;
}

}  // namespace uscal::testing
