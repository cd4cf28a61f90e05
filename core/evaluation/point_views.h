#pragma once
// Tracked views of fixed points, for the reproduction's evaluation scans: the cross of the
// reconstruction-precision experiment (Prager 1998, Fig. 9: 49 views) and the pins of the
// accuracy phantom (Fig. 10-11: 8 views of each of 8 pins). Each view puts one point at a
// random pixel of the B-scan (anywhere in the full depth range, as the paper says of both
// figures), with the beam inclined to the vertical by up to max_inclination_deg and twisted
// about its centre line by up to +-max_twist_deg (Table 2's caption explains the motion
// parameters); the true calibration turns the image pose into the probe sensor's pose, which
// the tracker reports with the simulator's noise model, and the point is clicked with
// localisation noise (and lies off the beam's centre plane by the elevation error).
#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/data/tracked_point.h"
#include "core/evaluation/localised_features.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct LabelledPoint {
  std::string label;
  Eigen::Vector3d point_in_tracker = Eigen::Vector3d::Zero();
};

struct PointViewOptions {
  int views_per_point = 49;
  double max_inclination_deg = 67;  // Fig. 9; Fig. 11: 31
  double max_twist_deg = 87;        // Fig. 9; Fig. 11: 83
  int width = 640, height = 480;    // the B-scan, pixels
  double edge_margin = 0.05;        // keep points this fraction of the image from its edges
  double noise_position_mm = 0.8;   // tracker noise, as SimulationOptions
  double noise_rotation_deg = 0.15;
  LocalisationNoise localisation;

  bool IsValid(std::string* why) const;
};

// Prager 1998 Fig. 10 as we read it: eight pins in a plane, two rows of four 100 mm apart, at
// height z = 0 around (x0, y0); its ten inter-pin distances are the six neighbours along the
// rows and the four across (all 100 mm). Labels "pin1" .. "pin8".
std::vector<LabelledPoint> EightPinPhantom(const Eigen::Vector3d& centre);
struct LabelPair {
  std::string a, b;
};
std::vector<LabelPair> EightPinDistances();

// views_per_point views of every point, in order. The beam points down (-z) before tilting.
TrackedPoints SimulatePointViews(const std::vector<LabelledPoint>& points,
                                 const ProbeFromImage& true_probe_from_image,
                                 const PointViewOptions& options, std::mt19937_64& rng);

}  // namespace uscal
