#include "core/simulation/scan_trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/geometry/fixed_angles.h"
#include "core/simulation/random_streams.h"
#include "core/simulation/rigid_transform.h"

namespace uscal {
namespace {

// Cross-wire: about one frame in 25 misses the crossing by 1.5-3 mm (Prager 1998, Table 3:
// 51 of 53 B-scans used); it shows two dots and has no feature.
// The operator protocols (simulation_options.h): the poor part of the scan, and how long the
// rotations take to fade in after it, as fractions of the scan.
constexpr double kPoorFraction = 1.0 / 3;
constexpr double kFadeFraction = 0.05;
constexpr double kOffCentreProbability = 0.04;
constexpr double kOffCentreMin_mm = 1.5, kOffCentreMax_mm = 3.0;
// Planes: the line stays at least this far below the face across the whole image (the face
// cannot go through the floor or the bar).
constexpr double kFaceClearance_mm = 2.0;
// Pointer: height of the probe face above the bath origin.
constexpr double kPointerFaceHeight_mm = 40.0;

// The phantom (water bath) in the tracker: the transmitter hangs above it, upside down
// (Prager 1998, Fig. 2: "placed on a cantilevered support above the examination table").
Eigen::Matrix4d TrackerFromBath() {
  return RigidTransform(RotationFromFixedAngles({Radians(30), Radians(10), Radians(175)}),
                        Eigen::Vector3d(80, -120, 350));
}

Eigen::Matrix3d AxisRotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// The plane at rest: image x along phantom x, the beam straight down, elevation along y.
Eigen::Matrix3d RestRotation() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitY();
  return r;
}

// A stylus whose shaft points along `shaft` (from the tip toward the handle), rolled by
// `roll` about it, with its tip at `tip`.
Eigen::Matrix4d StylusPose(const Eigen::Vector3d& tip, const Eigen::Vector3d& shaft, double roll) {
  const Eigen::Vector3d shaft_in_stylus = (-kTipInStylus).normalized();
  const Eigen::Matrix3d rotation =
      AxisRotation(roll, shaft) *
      Eigen::Quaterniond::FromTwoVectors(shaft_in_stylus, shaft).toRotationMatrix();
  return RigidTransform(rotation, tip - rotation * kTipInStylus);
}

}  // namespace

namespace {

constexpr ScanTrajectory::Channel kPointChannels[] = {
    ScanTrajectory::kLateral, ScanTrajectory::kDepth, ScanTrajectory::kInPlaneTilt,
    ScanTrajectory::kOutOfPlaneTilt, ScanTrajectory::kTwist};

// The motion of the identifiability analysis that a channel moves (operators follow advice
// in those words); none for translations along the floor and the stylus's own motion.
std::optional<ProbeMotion> MotionOf(ScanTrajectory::Channel channel) {
  switch (channel) {
    case ScanTrajectory::kOutOfPlaneTilt: return ProbeMotion::kTilt;
    case ScanTrajectory::kInPlaneTilt: return ProbeMotion::kRock;
    case ScanTrajectory::kTwist: return ProbeMotion::kTwist;
    case ScanTrajectory::kDepth: return ProbeMotion::kDepth;
    case ScanTrajectory::kLateral: return ProbeMotion::kLateral;
    default: return std::nullopt;
  }
}

}  // namespace

SmoothSignal::SmoothSignal(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double power = 0;
  for (size_t i = 0; i < amplitude_.size(); ++i) {
    amplitude_[i] = 0.3 + unit(rng);
    cycles_[i] = 0.5 + 2.0 * unit(rng);
    phase_[i] = 2 * kPi * unit(rng);
    power += amplitude_[i] * amplitude_[i] / 2;
  }
  rms_ = std::sqrt(power);
}

double SmoothSignal::At(double tau) const {
  double sum = 0;
  for (size_t i = 0; i < amplitude_.size(); ++i) {
    sum += amplitude_[i] * std::sin(2 * kPi * cycles_[i] * tau + phase_[i]);
  }
  return std::tanh(sum / rms_);
}

MotionRanges MotionRangesFor(Phantom phantom, const ProbeModel& probe) {
  MotionRanges r;
  const auto set_angles = [&r](double inclination, double in_plane, double out_of_plane,
                               double twist) {
    r.max_inclination = Radians(inclination);
    r.max_in_plane = Radians(in_plane);
    r.max_out_of_plane = Radians(out_of_plane);
    r.max_twist = Radians(twist);
  };
  switch (phantom) {
    case Phantom::kCrossWire:
      // Twist within +-50 degrees (Table 2: +-87): beyond 60 one of the two wires, 60
      // degrees apart, would lie in the plane and no cross would form.
      set_angles(65, 65, 65, 50);
      break;
    case Phantom::kThreeWire:
    case Phantom::kWire:
      // Twist and out-of-plane tilt relative to the wire are kept within 40 degrees so the
      // wire crosses the plane as a dot; across the wires the twist covers +-90 degrees.
      set_angles(50, 50, 40, 40);
      break;
    case Phantom::kSingleWall:
      set_angles(19, 19, 19, 90);
      // Shallow enough that the reverberation at twice the depth is often in the image.
      r.depth_low = 0.2, r.depth_high = 0.55;
      r.x_mm = 67, r.y_mm = 67;
      break;
    case Phantom::kCambridge:
      set_angles(69, 69, 69, 90);
      r.depth_low = 0.25, r.depth_high = 0.85;
      r.x_mm = 108, r.y_mm = 71;
      break;
    case Phantom::kPointer:
      set_angles(40, 40, 40, 90);
      r.x_mm = 30, r.y_mm = 30;
      break;
    case Phantom::kPivot:
      set_angles(60, 60, 60, 180);  // the stylus's cone about the vertical and its roll
      break;
  }
  if (phantom == Phantom::kSingleWall || phantom == Phantom::kCambridge) {
    // A line tilted by a in the image drops xc tan(a) across the half-width: keep it below
    // the face at the shallowest depth the protocol allows.
    const double half_width = probe.FaceCentre().x();
    r.max_in_plane = std::min(
        r.max_in_plane,
        std::atan((r.depth_high * probe.depth_mm() - kFaceClearance_mm) / half_width));
  }
  return r;
}

MotionRanges WithRequestedRanges(MotionRanges ranges, const SimulationOptions& options) {
  // The motion signals span [-1, 1]: half the peak-to-peak range is the amplitude.
  if (options.tilt_range_deg >= 0) ranges.max_out_of_plane = Radians(options.tilt_range_deg / 2);
  if (options.rock_range_deg >= 0) ranges.max_in_plane = Radians(options.rock_range_deg / 2);
  if (options.twist_range_deg >= 0) ranges.max_twist = Radians(options.twist_range_deg / 2);
  if (options.max_inclination_deg >= 0) {
    ranges.max_inclination = Radians(options.max_inclination_deg);
  }
  if (options.depth_range_fraction >= 0) {
    const double middle = 0.5 * (ranges.depth_low + ranges.depth_high);
    const double half = std::min(options.depth_range_fraction / 2, std::min(middle, 1 - middle));
    ranges.depth_low = middle - half;
    ranges.depth_high = middle + half;
  }
  return ranges;
}

ScanTrajectory::ScanTrajectory(const SimulationOptions& options, const ProbeModel& probe,
                               const PhantomModel& phantom, const AdviceFollowingOperator* person)
    : phantom_(options.phantom),
      protocol_(options.protocol),
      frame_count_(options.FrameCount()),
      frame_rate_hz_(options.frame_rate_hz),
      moving_phantom_(options.moving_phantom),
      probe_(probe),
      phantom_model_(phantom),
      ranges_(WithRequestedRanges(MotionRangesFor(options.phantom, probe), options)),
      rotation_vector_(options.tilt_range_deg >= 0 || options.rock_range_deg >= 0 ||
                       options.twist_range_deg >= 0),
      groups_(phantom.wires_are_features ? static_cast<int>(phantom.wires.size()) : 1),
      person_(person) {
  if (person_ == nullptr) {
    own_person_ = OperatorFor(options.protocol, options.seed, options.operator_advice);
  }
  switch (phantom_) {
    case Phantom::kCrossWire:
      minimal_sequence_.assign(std::begin(kPointChannels), std::end(kPointChannels));
      break;
    case Phantom::kPointer:
      minimal_sequence_ = {kX, kY};
      minimal_sequence_.insert(minimal_sequence_.end(), std::begin(kPointChannels),
                               std::end(kPointChannels));
      break;
    case Phantom::kThreeWire:
    case Phantom::kWire:
      minimal_sequence_ = {kAlong};
      minimal_sequence_.insert(minimal_sequence_.end(), std::begin(kPointChannels),
                               std::end(kPointChannels));
      break;
    case Phantom::kSingleWall:
    case Phantom::kCambridge:
      // Prager 1998, Fig. 4 and 6: all six degrees of freedom, one after the other.
      minimal_sequence_ = {kX, kY, kDepth, kInPlaneTilt, kOutOfPlaneTilt, kTwist};
      break;
    case Phantom::kPivot:
      minimal_sequence_ = {kOutOfPlaneTilt, kInPlaneTilt, kTwist};
      break;
  }
  std::mt19937_64 rng = MakeStream(options.seed, RandomStream::kMotion);
  signals_.resize(groups_);
  for (auto& group : signals_) {
    for (SmoothSignal& signal : group) signal = SmoothSignal(rng);
  }
  for (SmoothSignal& signal : phantom_drift_) signal = SmoothSignal(rng);
  elevation_offset_mm_.assign(frame_count_, 0.0);
  if (phantom.point_target) {
    std::bernoulli_distribution off_centre(kOffCentreProbability);
    std::uniform_real_distribution<double> miss(kOffCentreMin_mm, kOffCentreMax_mm);
    for (double& offset : elevation_offset_mm_) {
      if (off_centre(rng)) offset = miss(rng) * (off_centre(rng) ? -1 : 1);
    }
  }
}

int ScanTrajectory::GroupOf(int frame) const {
  return std::clamp(static_cast<int>(static_cast<int64_t>(frame) * groups_ / frame_count_), 0,
                    groups_ - 1);
}

double ScanTrajectory::LocalTime(int group, double t) const {
  const double group_duration = frame_count_ / frame_rate_hz_ / groups_;
  return (t - group * group_duration) / group_duration;
}

double ScanTrajectory::Value(int group, Channel channel, double t) const {
  const double tau = LocalTime(group, t);
  const double signal = signals_[group][channel].At(tau);
  const bool stylus = channel == kStylusLean || channel == kStylusTowardProbe ||
                      channel == kStylusRoll;
  const bool tilt = channel == kInPlaneTilt || channel == kOutOfPlaneTilt;
  switch (protocol_) {
    case ScanProtocol::kPaper:
      return signal;
    case ScanProtocol::kTranslationOnly:
      return tilt || channel == kTwist ? 0 : signal;
    case ScanProtocol::kNoTilt:
      return tilt ? 0 : signal;
    case ScanProtocol::kOperatorTranslationFirst:
    case ScanProtocol::kOperatorNoTiltFirst: {
      const bool held = tilt || (channel == kTwist &&
                                 protocol_ == ScanProtocol::kOperatorTranslationFirst);
      if (!held) return signal;
      const double scan_fraction = t * frame_rate_hz_ / frame_count_;
      return signal * std::clamp((scan_fraction - kPoorFraction) / kFadeFraction, 0.0, 1.0);
    }
    case ScanProtocol::kOperatorFollowsAdvice:
    case ScanProtocol::kOperatorNoTiltFollowsAdvice: {
      const std::optional<ProbeMotion> motion = MotionOf(channel);
      const AdviceFollowingOperator& person = person_ != nullptr ? *person_ : *own_person_;
      return motion ? signal * person.Gain(*motion, t) : signal;
    }
    case ScanProtocol::kMinimal: {
      if (stylus) return signal;
      const auto it = std::find(minimal_sequence_.begin(), minimal_sequence_.end(), channel);
      if (it == minimal_sequence_.end()) return 0;
      const int n = static_cast<int>(minimal_sequence_.size());
      const int segment = std::clamp(static_cast<int>(std::floor(tau * n)), 0, n - 1);
      if (segment != it - minimal_sequence_.begin()) return 0;
      return std::sin(2 * kPi * (tau * n - segment));  // out and back, starting from rest
    }
  }
  return signal;
}

double ScanTrajectory::DepthFraction(int group, double t) const {
  return 0.5 * (ranges_.depth_low + ranges_.depth_high) +
         0.5 * (ranges_.depth_high - ranges_.depth_low) * Value(group, kDepth, t);
}

Eigen::Vector2d ScanTrajectory::TargetInImage(int group, double t) const {
  return probe_.PlanePointAt(Value(group, kLateral, t), DepthFraction(group, t), ranges_.lateral);
}

Eigen::Matrix3d ScanTrajectory::PlaneRotation(int group, double t) const {
  const MotionRanges& ranges = ranges_;
  double in_plane = ranges.max_in_plane * Value(group, kInPlaneTilt, t);
  double out_of_plane = ranges.max_out_of_plane * Value(group, kOutOfPlaneTilt, t);
  // The beam's inclination to the vertical is acos(cos a cos b): shrink both tilts together
  // until it is within the protocol's cone.
  const double min_cos = std::cos(ranges.max_inclination);
  if (std::cos(in_plane) * std::cos(out_of_plane) < min_cos) {
    double low = 0, high = 1;
    for (int i = 0; i < 50; ++i) {
      const double k = (low + high) / 2;
      (std::cos(k * in_plane) * std::cos(k * out_of_plane) < min_cos ? high : low) = k;
    }
    in_plane *= low;
    out_of_plane *= low;
  }
  const double twist = ranges.max_twist * Value(group, kTwist, t);
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();
  if (phantom_model_.wires_are_features) {
    // Scan wire `group` across: the plane's normal (elevation, y at rest) along the wire.
    const Wire& wire = phantom_model_.wires[group];
    reference = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(),
                                                   (wire.to - wire.from).normalized())
                    .toRotationMatrix();
  }
  if (rotation_vector_) {
    // One rotation vector in the image's axes (lateral, beam, elevation): turns about the
    // three stay apart, so the range a calibration measures about an axis is close to the
    // one asked for. Composed angles would mix them (a twist about the vertical of a rocked
    // probe is partly a tilt); to first order both are the same motion.
    const Eigen::Vector3d turn(out_of_plane, -twist, in_plane);
    const double angle = turn.norm();
    const Eigen::Matrix3d body =
        angle > 0 ? AxisRotation(angle, turn / angle) : Eigen::Matrix3d::Identity();
    return reference * RestRotation() * body;
  }
  return reference * AxisRotation(twist, Eigen::Vector3d::UnitZ()) *
         AxisRotation(out_of_plane, Eigen::Vector3d::UnitX()) *
         AxisRotation(in_plane, Eigen::Vector3d::UnitY()) * RestRotation();
}

Eigen::Matrix4d ScanTrajectory::PhantomFromPlane(int frame, double t) const {
  const int group = GroupOf(frame);
  const MotionRanges& ranges = ranges_;
  const Eigen::Matrix3d rotation = PlaneRotation(group, t);
  const Eigen::Vector2d target_in_image = TargetInImage(group, t);
  const Eigen::Vector3d face(probe_.FaceCentre().x(), 0, 0);
  const Eigen::Vector3d horizontal(ranges.x_mm * Value(group, kX, t),
                                   ranges.y_mm * Value(group, kY, t), 0);
  switch (phantom_) {
    case Phantom::kCrossWire: {
      // The crossing at the target's image position (off the plane in off-centre frames).
      const Eigen::Vector3d in_plane(target_in_image.x(), target_in_image.y(),
                                     elevation_offset_mm_[frame]);
      return RigidTransform(rotation, *phantom_model_.point_target - rotation * in_plane);
    }
    case Phantom::kThreeWire:
    case Phantom::kWire: {
      const Wire& wire = phantom_model_.wires[group];
      const double along = 0.5 * (ranges.along_low + ranges.along_high) +
                           0.5 * (ranges.along_high - ranges.along_low) * Value(group, kAlong, t);
      const Eigen::Vector3d on_wire = wire.from + along * (wire.to - wire.from);
      return RigidTransform(rotation,
                   on_wire - rotation * Eigen::Vector3d(target_in_image.x(), target_in_image.y(), 0));
    }
    case Phantom::kSingleWall:
    case Phantom::kCambridge: {
      // The centre beam meets z = 0 at target depth; deeper when the line is tilted so it
      // stays below the face at both sides of the image.
      const double tilt = std::abs(std::atan2(rotation.col(0).z(), -rotation.col(1).z()));
      const double depth = std::max(DepthFraction(group, t) * probe_.depth_mm(),
                                    face.x() * std::tan(tilt) + kFaceClearance_mm);
      const Eigen::Vector3d beam = rotation.col(1);
      const Eigen::Vector3d face_point = horizontal - depth * beam;
      return RigidTransform(rotation, face_point - rotation * face);
    }
    case Phantom::kPointer:
    case Phantom::kPivot:
      break;
  }
  const Eigen::Vector3d face_point = horizontal + Eigen::Vector3d(0, 0, kPointerFaceHeight_mm);
  return RigidTransform(rotation, face_point - rotation * face);
}

Eigen::Matrix4d ScanTrajectory::PhantomFromStylus(int frame, double t) const {
  const int group = GroupOf(frame);
  const MotionRanges& ranges = ranges_;
  if (phantom_ == Phantom::kPivot) {
    // Detmer 1994, Fig. 5: the sensor rotated about a fixed point (the origin), the shaft in a
    // cone about the vertical, rolled about itself.
    Eigen::Vector2d lean(Value(group, kOutOfPlaneTilt, t), Value(group, kInPlaneTilt, t));
    if (lean.norm() > 1) lean.normalize();
    Eigen::Vector3d shaft = Eigen::Vector3d::UnitZ();
    if (lean.norm() > 0) {
      shaft = AxisRotation(ranges.max_inclination * lean.norm(),
                           Eigen::Vector3d(-lean.y(), lean.x(), 0).normalized()) *
              shaft;
    }
    return StylusPose(Eigen::Vector3d::Zero(), shaft, ranges.max_twist * Value(group, kTwist, t));
  }
  // Pointer: the tip held in the beam at the target's image position; the shaft leaves the
  // plane toward the probe side at 40 degrees or more, so only its tip is in the beam.
  const Eigen::Matrix4d phantom_from_plane = PhantomFromPlane(frame, t);
  const Eigen::Vector2d tip_in_image = TargetInImage(group, t);
  const Eigen::Vector3d tip =
      TransformPoint(phantom_from_plane, Eigen::Vector3d(tip_in_image.x(), tip_in_image.y(), 0));
  const Eigen::Vector3d shaft_in_plane(0.5 * Value(group, kStylusLean, t),
                                       -(0.65 + 0.35 * Value(group, kStylusTowardProbe, t)), 1);
  const Eigen::Vector3d shaft = phantom_from_plane.topLeftCorner<3, 3>() * shaft_in_plane.normalized();
  return StylusPose(tip, shaft, kPi * Value(group, kStylusRoll, t));
}

Eigen::Matrix4d ScanTrajectory::TrackerFromPhantom(double t) const {
  if (!moving_phantom_) return TrackerFromBath();
  // The phantom, carrying its own sensor, is pushed about on the table during the scan.
  const double tau = t * frame_rate_hz_ / frame_count_;
  const Eigen::Vector3d shift(15 * phantom_drift_[0].At(tau), 15 * phantom_drift_[1].At(tau),
                              3 * phantom_drift_[2].At(tau));
  const Eigen::Matrix3d turn =
      AxisRotation(Radians(8) * phantom_drift_[3].At(tau), Eigen::Vector3d::UnitZ()) *
      AxisRotation(Radians(2) * phantom_drift_[4].At(tau), Eigen::Vector3d::UnitX());
  return TrackerFromBath() * RigidTransform(turn, shift);
}

}  // namespace uscal
