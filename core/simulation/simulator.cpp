#include "core/simulation/simulator.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <numeric>
#include <thread>

#include "core/simulation/bscan_renderer.h"
#include "core/simulation/random_streams.h"
#include "core/simulation/rigid_transform.h"
#include "core/simulation/scan_trajectory.h"
#include "core/simulation/tracker_noise.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// round(fraction * n) distinct frames, ascending.
std::vector<int> ChooseFrames(int n, double fraction, std::mt19937_64 rng) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(std::min<size_t>(all.size(), static_cast<size_t>(std::llround(fraction * n))));
  std::sort(all.begin(), all.end());
  return all;
}

bool Contains(const std::vector<int>& sorted, int value) {
  return std::binary_search(sorted.begin(), sorted.end(), value);
}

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
  std::string why;
  if (!options.IsValid(&why)) throw InputError("simulation options: " + why);
  const ProbeModel probe(options);
  const PhantomModel phantom = MakePhantomModel(options);
  const ScanTrajectory trajectory(options, probe, phantom);
  const int n = trajectory.frame_count();
  const bool pivot = options.phantom == Phantom::kPivot;
  const bool pointer = options.phantom == Phantom::kPointer;
  const bool images = options.render_images && !pivot;
  const Eigen::Matrix4d plane_from_probe = RigidInverse(probe.ProbeFromPlane());

  SimulatedScan scan;
  SimulationTruth& truth = scan.truth;
  truth.phantom = options.phantom;
  truth.seed = options.seed;
  truth.probe_from_image = probe.probe_from_image();
  truth.tracker_from_phantom = trajectory.TrackerFromPhantom(0);
  truth.width = pivot ? 0 : options.width;
  truth.height = pivot ? 0 : options.height;
  truth.options = options;
  if (pointer || pivot) truth.tip_in_stylus = kTipInStylus;
  if (pivot) truth.pivot_in_tracker = truth.tracker_from_phantom.topRightCorner<3, 1>();
  truth.outlier_frames =
      ChooseFrames(n, options.outlier_fraction, MakeStream(options.seed, RandomStream::kOutliers));
  truth.dropout_frames =
      ChooseFrames(n, options.dropout_fraction, MakeStream(options.seed, RandomStream::kDropouts));

  TrackedSequence& sequence = scan.sequence;
  sequence.width = images ? options.width : 0;
  sequence.height = images ? options.height : 0;
  sequence.orientation = images ? "MF" : "XX";
  sequence.frames.resize(n);
  std::vector<FrameScene> scenes(images ? n : 0);
  std::mt19937_64 noise = MakeStream(options.seed, RandomStream::kTrackerNoise);
  std::mt19937_64 outliers = MakeStream(options.seed, RandomStream::kOutliers, 1);
  const auto noisy = [&](const Eigen::Matrix4d& pose) {
    return AddTrackerNoise(pose, options.noise_position_mm, options.noise_rotation_deg, noise);
  };

  for (int i = 0; i < n; ++i) {
    const double t = trajectory.FrameTime(i);
    // The image is taken at t; the tracker's reading that goes with it is of time t - latency.
    const double t_tracker = t - options.latency_s;
    const Eigen::Matrix4d tracker_from_phantom = trajectory.TrackerFromPhantom(t);
    const Eigen::Matrix4d phantom_from_plane = trajectory.PhantomFromPlane(i, t);
    const Eigen::Matrix4d read_tracker_from_phantom = trajectory.TrackerFromPhantom(t_tracker);
    TrackedFrame& frame = sequence.frames[i];
    frame.timestamp = t;
    frame.frame_number = i;
    truth.true_tracker_from_phantom.push_back(tracker_from_phantom);

    const bool outlier = Contains(truth.outlier_frames, i);
    const bool dropout = Contains(truth.dropout_frames, i);
    // The primary sensor (the probe's; the stylus's for the pivot) carries outliers and
    // dropouts.
    const auto record_primary = [&](const TransformName& name, const Eigen::Matrix4d& pose) {
      Eigen::Matrix4d reported = noisy(pose);
      if (outlier) reported = AddGrossError(reported, outliers);
      if (dropout) {
        frame.SetTransform(name, Eigen::Matrix4d::Identity(), TransformStatus::kInvalid);
      } else {
        frame.SetTransform(name, reported);
      }
    };
    if (!pivot) {
      truth.true_tracker_from_probe.push_back(tracker_from_phantom * phantom_from_plane *
                                              plane_from_probe);
      record_primary(kTrackerFromProbe, read_tracker_from_phantom *
                                            trajectory.PhantomFromPlane(i, t_tracker) *
                                            plane_from_probe);
    }
    if (options.moving_phantom) {
      frame.SetTransform(kTrackerFromPhantom, noisy(read_tracker_from_phantom));
    }
    std::optional<Eigen::Vector3d> tip_in_phantom;
    Eigen::Matrix4d phantom_from_stylus = Eigen::Matrix4d::Identity();
    if (pointer || pivot) {
      phantom_from_stylus = trajectory.PhantomFromStylus(i, t);
      truth.true_tracker_from_stylus.push_back(tracker_from_phantom * phantom_from_stylus);
      const Eigen::Matrix4d read_tracker_from_stylus =
          read_tracker_from_phantom * trajectory.PhantomFromStylus(i, t_tracker);
      if (pivot) {
        record_primary(kTrackerFromStylus, read_tracker_from_stylus);
      } else {
        frame.SetTransform(kTrackerFromStylus, noisy(read_tracker_from_stylus));
      }
      tip_in_phantom = TransformPoint(phantom_from_stylus, kTipInStylus);
    }
    const Eigen::Matrix4d plane_from_phantom = RigidInverse(phantom_from_plane);
    truth.features.push_back(pivot ? FeatureTruth{i, {}, {}}
                                   : ComputeFeatures(i, phantom, probe, plane_from_phantom,
                                                     tip_in_phantom));
    if (images) {
      scenes[i].plane_from_phantom = plane_from_phantom;
      if (pointer) {
        // The shaft runs from the tip to the stylus frame's origin (at the handle).
        scenes[i].stylus_shaft =
            Wire{"stylus", *tip_in_phantom, phantom_from_stylus.topRightCorner<3, 1>()};
      }
    }
  }
  if (images) {
    const BScanRenderer renderer(probe, phantom, options.seed, options.echo);
    if (!RenderFrames(renderer, scenes, &sequence, control)) return SimulatedScan();
  }
  return scan;
}

}  // namespace uscal
