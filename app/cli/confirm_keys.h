#pragma once
// The keys that confirm a live cross-wire suggestion in a terminal (space or Enter), read on
// their own thread. On a terminal the keys count without Enter (no line buffering, no
// echo); the terminal's settings are restored on destruction. From a pipe every space and
// newline counts.
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include <termios.h>

namespace uscal::cli {

class ConfirmKeys {
 public:
  // `on_press` runs on the reading thread.
  explicit ConfirmKeys(std::function<void()> on_press);
  ~ConfirmKeys();
  ConfirmKeys(const ConfirmKeys&) = delete;
  ConfirmKeys& operator=(const ConfirmKeys&) = delete;

 private:
  void Run();
  std::function<void()> on_press_;
  std::optional<termios> saved_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace uscal::cli
