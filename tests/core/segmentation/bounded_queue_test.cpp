// The queue between the batch job's reader and its workers: every item delivered exactly
// once, never more than `capacity` waiting, and no thread left waiting, whatever the
// capacity and the number of consumers (the producer is woken only at half empty).
#include "core/segmentation/bounded_queue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace uscal {
namespace {

TEST(BoundedQueueTest, EveryItemArrivesOnceAndTheQueueStaysWithinItsCapacity) {
  constexpr int kItems = 20000;
  for (size_t capacity : {1u, 2u, 3u, 4u, 7u, 16u}) {
    for (int consumers : {1, 2, 3}) {
      BoundedQueue<int> queue(capacity);
      std::atomic<int> pushed{0}, popped{0}, most_waiting{0};
      std::mutex mutex;
      std::vector<int> received;
      std::vector<std::thread> pool;
      for (int c = 0; c < consumers; ++c) {
        pool.emplace_back([&] {
          int item = 0;
          std::vector<int> mine;
          while (queue.Pop(&item)) {
            ++popped;
            mine.push_back(item);
          }
          std::lock_guard<std::mutex> lock(mutex);
          received.insert(received.end(), mine.begin(), mine.end());
        });
      }
      for (int i = 0; i < kItems; ++i) {
        ASSERT_TRUE(queue.Push(i));
        ++pushed;
        // Pushed and not yet popped: at most the capacity, plus one being popped.
        most_waiting = std::max(most_waiting.load(), pushed.load() - popped.load());
      }
      queue.Close();
      for (std::thread& thread : pool) thread.join();
      std::sort(received.begin(), received.end());
      ASSERT_EQ(received.size(), static_cast<size_t>(kItems)) << capacity << " " << consumers;
      for (int i = 0; i < kItems; ++i) ASSERT_EQ(received[i], i);
      EXPECT_LE(most_waiting.load(), static_cast<int>(capacity) + consumers)
          << "capacity " << capacity << ", consumers " << consumers;
      EXPECT_FALSE(queue.Push(kItems)) << "closed";
    }
  }
}

}  // namespace
}  // namespace uscal
