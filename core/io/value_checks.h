#pragma once
// Plausibility of the numbers a reader takes in, by what they mean. A number can be finite and
// still absurd: a tip 2e298 mm away, a "rotation" of all zeros, a homogeneous matrix whose last
// row is 5 5 5 5. Each check returns what is wrong (empty when nothing is), so that the reader
// can name its own file, line and column (ThrowIfProblem).
#include <Eigen/Core>
#include <string>

namespace uscal {

// Images are at most 65,536 pixels wide (the metafile reader's bound); a point or a line end
// beyond 100,000 pixels is a unit or parsing error, not a measurement.
constexpr double kMaxPixelCoordinate = 1e5;
// No tracker of a clinical room measures positions 10 m away.
constexpr double kMaxTranslationMm = 1e4;
// Largest |R^T R - I| entry of a rotation block: real tracker poses, written with 6 digits,
// are within 5e-4; a scaled, sheared or zero block is far beyond.
constexpr double kRotationTolerance = 1e-2;

// A pixel coordinate ("u", "v", a line end): finite and within kMaxPixelCoordinate.
std::string PixelCoordinateProblem(double value);
// A position in mm (a translation, a wire end, a tip): finite and within kMaxTranslationMm.
std::string PositionProblem(double value_mm);
// Any homogeneous matrix: finite, bottom row 0 0 0 1, translation within 10 m.
std::string HomogeneousProblem(const Eigen::Matrix4d& matrix);
// A rigid pose (tracker_from_probe, ...): finite, bottom row 0 0 0 1, translation within 10 m,
// rotation block orthonormal within kRotationTolerance and not a reflection.
std::string RigidPoseProblem(const Eigen::Matrix4d& pose);
// A homogeneous affine matrix (a calibration with pixel scales, probe_from_image): finite,
// bottom row 0 0 0 1, translation within 10 m, the 3x3 block not singular.
std::string AffineProblem(const Eigen::Matrix4d& matrix);

// Throws InputError "path:line: what: problem" when problem is not empty.
void ThrowIfProblem(const std::string& problem, const std::string& path, int line,
                    const std::string& what);

}  // namespace uscal
