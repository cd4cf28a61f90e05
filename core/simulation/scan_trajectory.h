#pragma once
// The true motion of a simulated freehand scan: the B-scan plane's pose in the phantom (and
// the stylus's, for the pointer and pivot) as smooth functions of time, so that a tracker
// reading taken `latency` earlier than the image is a reading of the same motion.
//
// Protocols (Prager 1998, Table 2, Fig. 4, 6, 8): `paper` moves every degree of freedom at once
// within the ranges of Table 2 for the phantom (inclination of the beam to the vertical,
// twist about the beam's centre line, translations); `minimal` exercises one degree of
// freedom at a time, back and forth, as in Fig. 4 and 6; `translation-only` keeps the
// orientation fixed and `no-tilt` keeps the beam vertical (both degenerate on purpose); the
// operator protocols start so and add the paper's rotations, scripted or as advised.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <random>
#include <vector>

#include "core/simulation/advice_following_operator.h"
#include "core/simulation/phantom_model.h"
#include "core/simulation/probe_model.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

// The calibrated stylus: its tip in the Stylus frame (a 150 mm pointer, tip slightly off its
// axis as a real one is).
inline const Eigen::Vector3d kTipInStylus(2.0, -3.0, -150.0);

// One smooth motion signal in [-1, 1]: tanh of a sum of three sinusoids of random
// amplitude, phase and 0.5-2.5 cycles per scan, normalised by its RMS.
class SmoothSignal {
 public:
  SmoothSignal() = default;
  explicit SmoothSignal(std::mt19937_64& rng);
  double At(double tau) const;  // tau: time as a fraction of the (part of the) scan

 private:
  std::array<double, 3> amplitude_{}, cycles_{}, phase_{};
  double rms_ = 1;
};

// Ranges of motion per phantom (Prager 1998, Table 2; angles in radians).
struct MotionRanges {
  double max_inclination = 0;   // beam to the vertical (the cone of insonation directions)
  double max_in_plane = 0;      // rotation about the elevational axis
  double max_out_of_plane = 0;  // rotation about the image's lateral axis
  double max_twist = 0;         // rotation about the vertical (the B-scan's centre line)
  double lateral = 0.7;         // target's lateral position, fraction of the half-width
  double depth_low = 0.15, depth_high = 0.85;  // target's depth, fractions of the depth
  double x_mm = 0, y_mm = 0;    // translations of the probe face (planes, pointer)
  double along_low = 0.08, along_high = 0.92;  // wire phantoms: position along the wire
};

MotionRanges MotionRangesFor(Phantom phantom, const ProbeModel& probe);
// `ranges` with the rotation and depth ranges the options ask for
// (SimulationOptions::tilt_range_deg, ..., depth_range_fraction).
MotionRanges WithRequestedRanges(MotionRanges ranges, const SimulationOptions& options);

class ScanTrajectory {
 public:
  // `person`: the operator of a protocol that follows advice, when the advice arrives while
  // the scan is made (a live source; it must outlive the trajectory, and only the motion
  // after its newest advice may still be asked for). Null: the operator who heard the
  // options' operator_advice.
  ScanTrajectory(const SimulationOptions& options, const ProbeModel& probe,
                 const PhantomModel& phantom, const AdviceFollowingOperator* person = nullptr);

  int frame_count() const { return frame_count_; }
  double FrameTime(int frame) const { return frame / frame_rate_hz_; }

  // phantom_from_plane (plane millimetres, see ProbeModel) at time t, for the part of the
  // scan that `frame` belongs to (wire phantoms scan one wire after another).
  Eigen::Matrix4d PhantomFromPlane(int frame, double t) const;
  // Pointer: the stylus with its tip in the B-scan plane; pivot: rotating about the origin.
  Eigen::Matrix4d PhantomFromStylus(int frame, double t) const;
  // The phantom's pose in the tracker: fixed, or drifting when it carries a sensor.
  Eigen::Matrix4d TrackerFromPhantom(double t) const;

  // Motion channels; each protocol drives some of them.
  enum Channel {
    kLateral, kDepth, kInPlaneTilt, kOutOfPlaneTilt, kTwist, kX, kY, kAlong,
    kStylusLean, kStylusTowardProbe, kStylusRoll, kChannelCount
  };

 private:
  double Value(int group, Channel channel, double t) const;
  int GroupOf(int frame) const;
  double LocalTime(int group, double t) const;
  Eigen::Matrix3d PlaneRotation(int group, double t) const;
  double DepthFraction(int group, double t) const;
  Eigen::Vector2d TargetInImage(int group, double t) const;

  Phantom phantom_;
  ScanProtocol protocol_;
  int frame_count_;
  double frame_rate_hz_;
  bool moving_phantom_;
  const ProbeModel& probe_;
  const PhantomModel& phantom_model_;
  MotionRanges ranges_;
  bool rotation_vector_;  // rotation ranges asked for: see PlaneRotation
  int groups_;
  std::vector<Channel> minimal_sequence_;
  std::vector<std::array<SmoothSignal, kChannelCount>> signals_;  // per group
  std::array<SmoothSignal, 5> phantom_drift_;
  std::vector<double> elevation_offset_mm_;  // per frame: cross-wire frames off the crossing
  const AdviceFollowingOperator* person_;     // a live source's operator, or null
  std::optional<AdviceFollowingOperator> own_person_;  // the options' operator otherwise
};

}  // namespace uscal
