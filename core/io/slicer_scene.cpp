#include "core/io/slicer_scene.h"

#include <Eigen/LU>
#include <cmath>

#include "core/io/value_checks.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

// C [A | t] C with C = diag(-1, -1, 1): LPS <-> RAS, its own inverse.
Matrix34 FlipLpsRas(const Matrix34& affine) {
  const Eigen::Vector3d c(-1, -1, 1);
  Matrix34 flipped;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      flipped(row, col) = c[row] * affine(row, col) * (col < 3 ? c[col] : 1);
    }
  }
  return flipped;
}

}  // namespace

bool ParseSlicerScene(const std::string& name, SlicerScene* scene) {
  if (name == "plus")
    *scene = SlicerScene::kPlus;
  else if (name == "ras")
    *scene = SlicerScene::kRas;
  else
    return false;
  return true;
}

const char* SlicerSceneName(SlicerScene scene) {
  return scene == SlicerScene::kPlus ? "plus" : "ras";
}

Matrix34 InvertAffine(const Matrix34& affine, const std::string& path) {
  const Eigen::Matrix3d a = affine.leftCols<3>();
  const double scale = a.cwiseAbs().maxCoeff();
  if (!affine.allFinite() || scale == 0 ||
      std::abs(a.determinant()) <= 1e-12 * std::pow(scale, 3)) {
    ThrowInputError(path, 0, "the transform is not invertible");
  }
  const Eigen::Matrix3d a_inverse = a.inverse();
  Matrix34 inverse;
  inverse << a_inverse, -a_inverse * affine.col(3);
  return inverse;
}

Matrix34 ItkResamplingFromProbeFromImage(const Matrix34& probe_from_image, SlicerScene scene,
                                         const std::string& path) {
  const Matrix34 inverse = InvertAffine(probe_from_image, path);
  return scene == SlicerScene::kPlus ? FlipLpsRas(inverse) : inverse;
}

Matrix34 ProbeFromImageFromItkResampling(const Matrix34& resampling, SlicerScene scene,
                                         const std::string& path) {
  const Matrix34 inverse = InvertAffine(resampling, path);
  const Matrix34 probe_from_image = scene == SlicerScene::kPlus ? FlipLpsRas(inverse) : inverse;
  // A finite, invertible transform may still put the image kilometres from the probe.
  for (int i = 0; i < 3; ++i) {
    ThrowIfProblem(PositionProblem(probe_from_image(i, 3)), path, 0,
                   "Parameters: probe_from_image translation");
  }
  return probe_from_image;
}

Matrix34 SlicerNodeToParent(const Matrix34& resampling, const std::string& path) {
  return FlipLpsRas(InvertAffine(resampling, path));
}

}  // namespace uscal
