#include "core/calibration/cost_functions.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/test_support.h"

namespace uscal {
namespace {

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Random equations of every shape: 3 rows (point target, pointer), 2 (wire), 1 (plane).
CalibrationModel RandomModel(std::mt19937_64& rng, bool has_phantom_pose, ParameterVector* phi) {
  std::uniform_real_distribution<double> pixel(0, 640), mm(-200, 200), unit(-1, 1);
  std::vector<CalibrationEquation> equations;
  for (int i = 0; i < 12; ++i) {
    CalibrationEquation e;
    e.datum = i;
    e.pixel = Eigen::Vector2d(pixel(rng), pixel(rng));
    e.reference_rotation = RandomRotation(rng);
    e.reference_translation = Eigen::Vector3d(mm(rng), mm(rng), mm(rng));
    e.rows = 1 + i % 3;
    e.projection = RandomRotation(rng);
    e.offset = Eigen::Vector3d(mm(rng), mm(rng), mm(rng));
    equations.push_back(e);
  }
  ParameterMask all;
  all.fill(true);
  CalibrationModel model(equations, has_phantom_pose, all);
  CalibrationState base;
  base.probe_from_image = ProbeFromImage(RandomRotation(rng), Eigen::Vector3d(mm(rng), mm(rng), mm(rng)), 0.1, 0.12);
  base.phantom_from_reference.topLeftCorner<3, 3>() = RandomRotation(rng);
  base.phantom_from_reference.topRightCorner<3, 1>() = Eigen::Vector3d(mm(rng), mm(rng), mm(rng));
  *phi = model.Rebase(base);
  // Away from the base, so every term of the derivatives is exercised.
  for (int k = kProbeAlpha; k <= kProbeGamma; ++k) (*phi)[k] = 0.5 * unit(rng);
  for (int k = kPhantomX; k < kNumCalibrationParameters; ++k) (*phi)[k] = 0.5 * unit(rng);
  return model;
}

class AnalyticJacobianTest : public ::testing::TestWithParam<bool> {};

TEST_P(AnalyticJacobianTest, MatchesCeresAutodiffOnRandomInputs) {
  const bool has_phantom_pose = GetParam();
  for (uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    ParameterVector phi;
    const CalibrationModel model = RandomModel(rng, has_phantom_pose, &phi);
    Eigen::VectorXd residuals;
    JacobianMatrix jacobian;
    model.Evaluate(phi, &residuals, &jacobian);
    int row = 0;
    for (size_t k = 0; k < model.equations().size(); ++k) {
      std::unique_ptr<ceres::CostFunction> autodiff(CalibrationEquationResidual::Create(model, static_cast<int>(k)));
      const int rows = model.equations()[k].rows;
      Eigen::VectorXd r(rows);
      Eigen::Matrix<double, Eigen::Dynamic, kNumCalibrationParameters, Eigen::RowMajor> j(rows, kNumCalibrationParameters);
      const double* parameters[] = {phi.data()};
      double* jacobians[] = {j.data()};
      ASSERT_TRUE(autodiff->Evaluate(parameters, r.data(), jacobians));
      EXPECT_MATRIX_NEAR(residuals.segment(row, rows), r, 1e-9);
      EXPECT_MATRIX_NEAR(jacobian.middleRows(row, rows), j, 1e-7);
      row += rows;
    }
    if (!has_phantom_pose) {
      EXPECT_EQ(jacobian.rightCols(6).cwiseAbs().maxCoeff(), 0.0) << "no phantom pose, no columns";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutPhantomPose, AnalyticJacobianTest, ::testing::Bool());

TEST(CalibrationCostFunctionTest, SeesColumnScaledParameters) {
  std::mt19937_64 rng(7);
  ParameterVector phi;
  const CalibrationModel model = RandomModel(rng, true, &phi);
  ParameterVector h;
  for (int i = 0; i < kNumCalibrationParameters; ++i) h[i] = 0.5 + i;
  const ParameterVector psi = phi.cwiseQuotient(h);
  std::unique_ptr<ceres::CostFunction> cost(CalibrationCostFunction::Create(&model, h));
  Eigen::VectorXd r(model.num_residuals());
  JacobianMatrix j(model.num_residuals(), kNumCalibrationParameters);
  const double* parameters[] = {psi.data()};
  double* jacobians[] = {j.data()};
  ASSERT_TRUE(cost->Evaluate(parameters, r.data(), jacobians));
  Eigen::VectorXd expected_r;
  JacobianMatrix expected_j;
  model.Evaluate(phi, &expected_r, &expected_j);
  EXPECT_MATRIX_NEAR(r, expected_r, 1e-9);
  EXPECT_MATRIX_NEAR(j, expected_j * h.asDiagonal(), 1e-9);  // Prager 1998, eq. 14: J H
}

TEST(CalibrationModelTest, RebasingKeepsTheStateAndTheResiduals) {
  std::mt19937_64 rng(3);
  ParameterVector phi;
  const CalibrationModel original = RandomModel(rng, true, &phi);
  const CalibrationState state = original.StateAt(phi);
  CalibrationModel rebased_model = original;
  const ParameterVector rebased = rebased_model.Rebase(state);
  EXPECT_EQ(rebased.segment<3>(kProbeAlpha).norm(), 0.0);
  EXPECT_EQ(rebased.segment<6>(kPhantomX).norm(), 0.0);
  EXPECT_MATRIX_NEAR(rebased_model.StateAt(rebased).probe_from_image.Affine(), state.probe_from_image.Affine(), 1e-12);
  EXPECT_MATRIX_NEAR(rebased_model.StateAt(rebased).phantom_from_reference, state.phantom_from_reference, 1e-12);
  Eigen::VectorXd before, after;
  original.Evaluate(phi, &before, nullptr);
  rebased_model.Evaluate(rebased, &after, nullptr);
  EXPECT_MATRIX_NEAR(before, after, 1e-9);
}

}  // namespace
}  // namespace uscal
