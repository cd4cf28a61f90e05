#pragma once
// What an operator clicking the B-scans, or the line detector, would report for a simulated
// scan: the simulator's true image features plus localisation errors, paired with the poses
// the tracker recorded (noise, gross errors and dropouts as simulated). Used by the simulated
// reproduction of Prager 1998 (prager_reproduction.h).
//
// Error model (docs/reproduction-prager1998.md):
//  - a clicked point (cross centre, wire dot, pin head) is off by a Gaussian of
//    point_sigma_px per image axis;
//  - a point target is centred in the beam's elevational thickness only so well: the cross
//    the operator clicks lies a Gaussian elevation_sigma_mm off the beam's centre plane
//    (Detmer, Detmer 1994: the strings "still visible ... for two to three millimeters");
//  - a detected line has each of its two ends off by a Gaussian of line_sigma_px along v (the
//    detector finds the edge on vertical scan lines, Prager 1998 Appendix, so its error is in
//    depth);
//  - a physical wall seen obliquely echoes first from the edge of the beam nearest to it
//    (Prager 1998, Fig. 5): the line comes out nearer the probe by wall_beam_half_width_mm
//    times |tan| of the wall's tilt out of the scan plane. The Cambridge phantom's virtual
//    plane exists only in the beam's centre slice and has no such bias.
#include <cstdint>
#include <random>
#include <string>

#include "core/calibration/observations.h"
#include "core/data/tracked_point.h"
#include "core/simulation/simulator.h"

namespace uscal {

struct LocalisationNoise {
  double point_sigma_px = 2.0;       // 0.17 mm at the simulator's 0.083 mm/pixel
  double elevation_sigma_mm = 0.5;   // against the simulator's 1.6 mm beam thickness (FWHM)
  double line_sigma_px = 0.5;        // a least-squares line through 20-40 edge points
  double wall_beam_half_width_mm = 0.8;  // half the simulator's beam thickness (FWHM)

  bool IsValid(std::string* why) const;
};

// One row per feature point of every frame whose ProbeToTracker is OK (labels kept; the
// PhantomToTracker of a moving phantom attached). The elevation error applies to point
// targets (the cross-wire phantom) only.
TrackedPoints ClickedPoints(const SimulatedScan& scan, const LocalisationNoise& noise,
                            std::mt19937_64& rng);

// One observation per frame showing a line (two ends) whose ProbeToTracker is OK; the
// beam-thickness bias applies to the single-wall phantom only.
PlaneObservations DetectedLines(const SimulatedScan& scan, const LocalisationNoise& noise,
                                std::mt19937_64& rng);

// Moves probe_from_image's image plane by `elevation_mm` along its normal in the recorded
// pose: the data then say the point seen at (u, v) sits that far off the beam's centre.
Eigen::Matrix4d ShiftAlongPlaneNormal(const Eigen::Matrix4d& tracker_from_probe,
                                      const ProbeFromImage& probe_from_image, double elevation_mm);

}  // namespace uscal
