#pragma once
// What the simulated phantom is made of, in the Phantom frame (mm), and what each frame
// shows of it (the ground-truth image features, docs/formats.md 2.4).
//
// Phantom frames (Prager 1998, Fig. 3): cross-wire: origin at the crossing point; wire
// phantoms: the definition's own frame (three-wire: axes along the wires); single-wall: the
// floor is z = 0, z up (into the water); Cambridge: the virtual plane traced by the top of
// the bar is z = 0, z up; pointer and pivot: a bath-fixed frame, z up, origin at the pivot.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/geometry/fixed_angles.h"
#include "core/simulation/probe_model.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

// The true image position of what one frame shows: the cross centre; one dot per visible
// wire, labelled with the wire's name; the line's two ends where it leaves the image; the
// pointer tip. Pixels, origin at the top-left pixel centre. Empty when nothing is visible.
struct FeatureTruth {
  int frame = 0;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::string> labels;
};

struct PhantomModel {
  // Wires that echo (cross-wire: the two crossing wires; wire phantoms: the definition).
  std::vector<Wire> wires;
  // Wire phantoms: each wire crossing the image is a labelled feature (a dot).
  bool wires_are_features = false;
  // Cross-wire: the crossing point is the feature (when the plane passes through it).
  std::optional<Eigen::Vector3d> point_target;
  // Single-wall and Cambridge: the plane z = 0 is the feature (a line).
  bool plane_target = false;
  // Single-wall: the floor is a physical wall (specular, beam-thickness smear, reverberation);
  // Cambridge: the virtual plane exists only in the beam's centre slice (sharp at any angle).
  bool physical_wall = false;
};

PhantomModel MakePhantomModel(const SimulationOptions& options);

// A wire counts as a dot only when it crosses the plane at more than this angle; nearer to
// parallel it is a streak whose centre nobody can click.
constexpr double kMinWireCrossingAngle = 10 * kPi / 180;
// A point target is on the plane when it is nearer than this (the simulated operator
// centres the cross in the beam; off-centre frames miss by 1.5 mm or more).
constexpr double kOnPlaneTolerance_mm = 1e-6;

// The features of one frame. plane_from_phantom maps phantom points to plane millimetres
// (sx u, sy v, elevation) at the moment the image was taken; tip_in_phantom is the pointer
// tip (pointer phantom only).
FeatureTruth ComputeFeatures(int frame, const PhantomModel& phantom, const ProbeModel& probe,
                             const Eigen::Matrix4d& plane_from_phantom,
                             const std::optional<Eigen::Vector3d>& tip_in_phantom);

// Where the line A u + B v + C = 0 leaves the image rectangle [0, W-1] x [0, H-1]; empty
// when it misses the image.
std::vector<Eigen::Vector2d> ClipLineToImage(double a, double b, double c, int width, int height);

}  // namespace uscal
