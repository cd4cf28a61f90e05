#pragma once
// A rigid pose between two tracker samples: position interpolated linearly, rotation by
// spherical linear interpolation (slerp, Shoemake 1985), as PLUS does when it pairs a video
// frame with the tracker at the frame's timestamp. Slerp moves at constant angular speed about
// one fixed axis, so a probe turning steadily between two samples is reproduced exactly.
#include <Eigen/Core>

namespace uscal {

// The pose a fraction `w` of the way from `a` (w = 0) to `b` (w = 1). w outside [0, 1]
// extrapolates (the rotation continues about the same axis, the position along the same
// line); callers pairing tracker samples keep w in [0, 1].
// Rotation parts are first projected onto the nearest rotation, so a tracker matrix that is
// slightly non-orthonormal interpolates to a proper rotation. The shorter of the two
// rotation paths is taken (q and -q are the same rotation).
Eigen::Matrix4d InterpolatePose(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double w);

// The pose at time t between samples (t0, a) and (t1, b), t0 < t1 or both equal.
Eigen::Matrix4d InterpolatePoseAtTime(double t0, const Eigen::Matrix4d& a, double t1,
                                      const Eigen::Matrix4d& b, double t);

}  // namespace uscal
