#include "core/simulation/frame_simulator.h"

#include <algorithm>
#include <numeric>

#include "core/simulation/random_streams.h"
#include "core/simulation/rigid_transform.h"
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

const SimulationOptions& Checked(const SimulationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("simulation options: " + why);
  return options;
}

}  // namespace

FrameSimulator::FrameSimulator(const SimulationOptions& options,
                               const AdviceFollowingOperator* person)
    : options_(Checked(options)),
      probe_(options_),
      phantom_(MakePhantomModel(options_)),
      trajectory_(std::make_unique<ScanTrajectory>(options_, probe_, phantom_, person)),
      images_(options_.render_images && options_.phantom != Phantom::kPivot),
      plane_from_probe_(RigidInverse(probe_.ProbeFromPlane())),
      noise_(MakeStream(options_.seed, RandomStream::kTrackerNoise)),
      outliers_(MakeStream(options_.seed, RandomStream::kOutliers, 1)) {
  if (images_) {
    renderer_ = std::make_unique<BScanRenderer>(probe_, phantom_, options_.seed, options_.echo);
  }
  const int n = trajectory_->frame_count();
  const bool pivot = options_.phantom == Phantom::kPivot;
  SimulationTruth& truth = truth_;
  truth.phantom = options_.phantom;
  truth.seed = options_.seed;
  truth.probe_from_image = probe_.probe_from_image();
  truth.tracker_from_phantom = trajectory_->TrackerFromPhantom(0);
  truth.width = pivot ? 0 : options_.width;
  truth.height = pivot ? 0 : options_.height;
  truth.options = options_;
  if (options_.phantom == Phantom::kPointer || pivot) truth.tip_in_stylus = kTipInStylus;
  if (pivot) truth.pivot_in_tracker = truth.tracker_from_phantom.topRightCorner<3, 1>();
  truth.outlier_frames = ChooseFrames(n, options_.outlier_fraction,
                                      MakeStream(options_.seed, RandomStream::kOutliers));
  truth.dropout_frames = ChooseFrames(n, options_.dropout_fraction,
                                      MakeStream(options_.seed, RandomStream::kDropouts));
}

void FrameSimulator::Next(TrackedFrame* out, FrameScene* scene) {
  const SimulationOptions& options = options_;
  const ScanTrajectory& trajectory = *trajectory_;
  SimulationTruth& truth = truth_;
  const bool pivot = options.phantom == Phantom::kPivot;
  const bool pointer = options.phantom == Phantom::kPointer;
  const int i = next_++;
  const auto noisy = [&](const Eigen::Matrix4d& pose) {
    return AddTrackerNoise(pose, options.noise_position_mm, options.noise_rotation_deg, noise_);
  };
  const double t = trajectory.FrameTime(i);
  // The image is taken at t; the tracker's reading that goes with it is of time t - latency.
  const double t_tracker = t - options.latency_s;
  const Eigen::Matrix4d tracker_from_phantom = trajectory.TrackerFromPhantom(t);
  const Eigen::Matrix4d phantom_from_plane = trajectory.PhantomFromPlane(i, t);
  const Eigen::Matrix4d read_tracker_from_phantom = trajectory.TrackerFromPhantom(t_tracker);
  TrackedFrame& frame = *out;
  frame = TrackedFrame();
  frame.timestamp = t;
  frame.frame_number = i;
  truth.true_tracker_from_phantom.push_back(tracker_from_phantom);

  const bool outlier = Contains(truth.outlier_frames, i);
  const bool dropout = Contains(truth.dropout_frames, i);
  // The primary sensor (the probe's; the stylus's for the pivot) carries outliers and
  // dropouts.
  const auto record_primary = [&](const TransformName& name, const Eigen::Matrix4d& pose) {
    Eigen::Matrix4d reported = noisy(pose);
    if (outlier) reported = AddGrossError(reported, outliers_);
    if (dropout) {
      frame.SetTransform(name, Eigen::Matrix4d::Identity(), TransformStatus::kInvalid);
    } else {
      frame.SetTransform(name, reported);
    }
  };
  if (!pivot) {
    truth.true_tracker_from_probe.push_back(tracker_from_phantom * phantom_from_plane *
                                            plane_from_probe_);
    record_primary(kTrackerFromProbe, read_tracker_from_phantom *
                                          trajectory.PhantomFromPlane(i, t_tracker) *
                                          plane_from_probe_);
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
                                 : ComputeFeatures(i, phantom_, probe_, plane_from_phantom,
                                                   tip_in_phantom));
  if (images_ && scene != nullptr) {
    scene->plane_from_phantom = plane_from_phantom;
    scene->stylus_shaft.reset();
    if (pointer) {
      // The shaft runs from the tip to the stylus frame's origin (at the handle).
      scene->stylus_shaft =
          Wire{"stylus", *tip_in_phantom, phantom_from_stylus.topRightCorner<3, 1>()};
    }
  }
}

}  // namespace uscal
