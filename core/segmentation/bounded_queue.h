#pragma once
// A blocking first-in first-out queue of bounded capacity between one producer and several
// consumers: the producer waits while it is full, so memory stays bounded however fast the
// producer is (the streaming batch of LineDetectionJob holds at most `capacity` decoded
// frames). Close() wakes everyone: Pop() then drains what is left and returns false.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <utility>

namespace uscal {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // Blocks while full; false (item dropped) when the queue was closed.
  bool Push(T item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }

  // Blocks while empty and open; false when closed and drained.
  bool Pop(T* item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    if (items_.empty()) return false;
    *item = std::move(items_.front());
    items_.pop_front();
    // The producer is woken when the queue is down to half, not after every item: it then
    // refills it in one go, one wake-up (a system call) per half queue instead of per item.
    // In `uscal bench detect-lines` (batch_job_*) that measured a few per cent, within the
    // machine's noise (docs/line-detection.md).
    if (items_.size() <= capacity_ / 2) not_full_.notify_one();
    return true;
  }

  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  size_t capacity() const { return capacity_; }

 private:
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace uscal
