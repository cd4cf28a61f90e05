#pragma once
// The two linear solves behind every closed form (Yaniv 2011, Appendices A.1, B.1.1, B.3.1),
// each with its columns scaled to unit norm first: the unknowns mix pixels, millimetres and
// direction cosines, and unscaled columns would make the solve lose digits for no reason.
#include <Eigen/Core>
#include <optional>

#include "core/geometry/probe_from_image.h"

namespace uscal {

// x minimising |A x - b|; false when A (scaled) is rank deficient at relative tolerance 1e-10
// or has fewer rows than columns.
bool SolveLinearLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::VectorXd* x);

// x minimising |A D y| with |y| = 1 and x = D y, D the column scaling: the right singular
// vector of the smallest singular value (here the eigenvector of the smallest eigenvalue of
// (A D)^T (A D)). False when the two smallest singular values are both ~0 (the null space
// has more than one dimension) or A has too few rows.
bool SolveHomogeneousLeastSquares(const Eigen::MatrixXd& a, Eigen::VectorXd* x);

// The same from A's Gram matrix A^T A and A's number of rows, for callers that accumulate
// A^T A row by row instead of storing the tall A.
bool SolveHomogeneousLeastSquaresFromGram(const Eigen::MatrixXd& gram, Eigen::Index rows, Eigen::VectorXd* x);

// The closed forms' common first nine unknowns, x = (sx r1, sy r2, t), as a calibration:
// Yaniv 2011's projection of (r1, r2) to the nearest rotation (ProbeFromImage::FromAffine).
// Empty when a scaled column is zero (no direction to project).
std::optional<ProbeFromImage> ProbeFromImageUnknowns(const Eigen::VectorXd& x);

}  // namespace uscal
