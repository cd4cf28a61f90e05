#include "core/simulation/simulator.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include "core/simulation/frame_simulator.h"

namespace uscal {
namespace {

// Renders every frame, spreading frames over threads; each frame has its own random
// stream, so the pixels do not depend on the thread count. False when cancelled.
bool RenderFrames(const BScanRenderer& renderer, const std::vector<FrameScene>& scenes,
                  TrackedSequence* sequence, const JobControl* control) {
  const int n = static_cast<int>(scenes.size());
  const size_t frame_bytes = static_cast<size_t>(sequence->width) * sequence->height;
  std::shared_ptr<uint8_t> block(new uint8_t[frame_bytes * std::max(n, 1)],
                                 std::default_delete<uint8_t[]>());
  for (int i = 0; i < n; ++i) {
    // Views into the one block, as a sequence read from a file holds its frames.
    sequence->frames[i].image = GrayImage(
        sequence->width, sequence->height,
        std::shared_ptr<uint8_t>(block, block.get() + frame_bytes * static_cast<size_t>(i)));
  }
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  const auto work = [&] {
    for (int i = next++; i < n && !Cancelled(control); i = next++) {
      renderer.Render(scenes[i], i, sequence->frames[i].image.mutable_data());
      ReportProgress(control, "rendering B-scans", ++done, n);
    }
  };
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 16);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  return !Cancelled(control);
}

}  // namespace

SimulatedScan Simulate(const SimulationOptions& options, const JobControl* control) {
  FrameSimulator simulator(options);
  const int n = simulator.frame_count();
  const bool images = simulator.renders_images();
  SimulatedScan scan;
  TrackedSequence& sequence = scan.sequence;
  sequence.width = images ? options.width : 0;
  sequence.height = images ? options.height : 0;
  sequence.orientation = images ? "MF" : "XX";
  sequence.frames.resize(n);
  std::vector<FrameScene> scenes(images ? n : 0);
  for (int i = 0; i < n; ++i) simulator.Next(&sequence.frames[i], images ? &scenes[i] : nullptr);
  if (images && !RenderFrames(simulator.renderer(), scenes, &sequence, control)) {
    return SimulatedScan();
  }
  scan.truth = simulator.TakeTruth();
  return scan;
}

}  // namespace uscal
