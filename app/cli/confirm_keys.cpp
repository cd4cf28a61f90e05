#include "app/cli/confirm_keys.h"

#include <poll.h>
#include <unistd.h>

#include <utility>

namespace uscal::cli {

ConfirmKeys::ConfirmKeys(std::function<void()> on_press) : on_press_(std::move(on_press)) {
  termios settings{};
  if (::isatty(STDIN_FILENO) == 1 && ::tcgetattr(STDIN_FILENO, &settings) == 0) {
    saved_ = settings;
    settings.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    settings.c_cc[VMIN] = 1;
    settings.c_cc[VTIME] = 0;
    ::tcsetattr(STDIN_FILENO, TCSANOW, &settings);
  }
  thread_ = std::thread([this] { Run(); });
}

ConfirmKeys::~ConfirmKeys() {
  running_.store(false);
  thread_.join();
  if (saved_) ::tcsetattr(STDIN_FILENO, TCSANOW, &*saved_);
}

void ConfirmKeys::Run() {
  while (running_.load()) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char key = 0;
    if (::read(STDIN_FILENO, &key, 1) != 1) return;  // stdin closed: no more presses
    if (key == ' ' || key == '\n' || key == '\r') on_press_();
  }
}

}  // namespace uscal::cli
