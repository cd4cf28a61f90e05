#pragma once
// Detmer 1994's constrained iterative least squares for a point target (App. eq. 7-20), the
// `--solver detmer` alternative to Levenberg-Marquardt. With S' = (t, a1, a2) the nine
// numbers of probe_from_image's affine (Detmer's S_a..S_c, the row and the column axes),
// every image point estimates the target at P_i = t_i + R_i (t + u a1 + v a2) (eq. 9-10).
// Alternately, P-bar is the mean of the P_i, and S' minimises the scatter around P-bar,
// L = |P - P-bar|^2, subject to the linearised constraints C S' = D (eq. 14-18), by the
// Lagrange-multiplier system of eq. 20.
//
// Detmer's image coordinates were already in millimetres, so his eq. 11-12 force unit axes.
// Ours are pixels with sx, sy unknown: only the orthogonality of the two axes (eq. 13,
// linearised as eq. 16) is imposed, and the axes' lengths are the scales. That leaves
// exactly the 8 parameters of probe_from_image plus the target: the same minimiser as
// Levenberg-Marquardt on the point-target equations.
#include <vector>

#include "core/calibration/point_target_estimator.h"

namespace uscal {

struct DetmerResult {
  PointTargetModel model;
  int iterations = 0;
  bool converged = false;
};

// `start` gives the first linearisation point and P-bar (the closed form is a good one).
DetmerResult SolvePointTargetDetmer(const std::vector<TrackedPoint>& points,
                                    const PointTargetModel& start, int max_iterations);

}  // namespace uscal
