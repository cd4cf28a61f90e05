// SimpleITK (PyPI, in build/.venv) is the independent judge of the ITK transform files uscal
// writes for 3D Slicer: it loads the .tfm and the .h5 of both Slicer scene conventions, the
// matrices it finds are exactly the ones the conventions call for, and Slicer's formula
// (to parent = C F^-1 C, C = diag(-1, -1, 1)) applied to them gives the node matrix each
// scene promises. Skips with a message when SimpleITK cannot be imported.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/io/slicer_transform_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

std::string SimpleItkPython(std::string* why) {
  const std::string python = std::string(USCAL_BINARY_DIR) + "/.venv/bin/python3";
  if (!std::filesystem::exists(python) ||
      std::system((python + " -c 'import SimpleITK' > /dev/null 2>&1").c_str()) != 0) {
    *why = "SimpleITK is not installed in " + std::string(USCAL_BINARY_DIR) +
           "/.venv: scripts/test.sh installs it (build/.venv/bin/pip install SimpleITK)";
    return "";
  }
  return python;
}

std::string Script() {
  return std::string(USCAL_SOURCE_DIR) + "/tests/core/io/simpleitk_transform.py";
}

// The 12 numbers SimpleITK reads from `path` as [A | offset].
Matrix34 ReadWithSimpleItk(const std::string& python, const std::string& path) {
  const std::string command = python + " " + Script() + " read '" + path + "'";
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(::popen(command.c_str(), "r"), &::pclose);
  Matrix34 m = Matrix34::Constant(std::nan(""));
  double values[12];
  for (double& value : values) {
    if (pipe == nullptr || std::fscanf(pipe.get(), "%lf", &value) != 1) {
      ADD_FAILURE() << "SimpleITK could not read " << path;
      return m;
    }
  }
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = values[i];
  for (int i = 0; i < 3; ++i) m(i, 3) = values[9 + i];
  return m;
}

Eigen::Matrix4d Full(const Matrix34& m) {
  Eigen::Matrix4d full = Eigen::Matrix4d::Identity();
  full.topRows<3>() = m;
  return full;
}

// Independent of uscal's conversion code: 4x4 algebra with Eigen's general inverse.
const Eigen::Matrix4d kLpsRas = Eigen::Vector4d(-1, -1, 1, 1).asDiagonal();
Matrix34 ExpectedResampling(const Matrix34& p, SlicerScene scene) {
  const Eigen::Matrix4d inverse = Full(p).inverse();
  return (scene == SlicerScene::kRas ? inverse : Eigen::Matrix4d(kLpsRas * inverse * kLpsRas))
      .topRows<3>();
}
Matrix34 SlicerToParent(const Matrix34& resampling) {
  return (kLpsRas * Full(resampling).inverse() * kLpsRas).topRows<3>();
}

// Every number a power of two or a small integer: all the inverses are exact.
Matrix34 ExactCalibration() {
  Matrix34 p;
  p << 0, -0.25, 0, 12, 0.125, 0, 0, -40, 0, 0, 1, 8;
  return p;
}

// PLUS's fCal calibration (docs/formats.md 1.3), straightened.
Matrix34 PlusCalibration() {
  Matrix34 raw;
  raw << -0.000538836, 0.0744513, 0.00095356, 11.225, -0.0803396, -8.23381e-005, 0.00160118,
      48.4359, 0.00166894, -0.000915702, 0.0773854, -0.302106;
  return ProbeFromImage::FromAffine(raw).Affine();
}

TEST(SlicerSimpleItkTest, LoadsOurTfmAndH5WithTheExpectedMatricesInBothScenes) {
  std::string why;
  const std::string python = SimpleItkPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const std::string dir = testing::TempDir("SlicerSimpleItk");
  for (const SlicerScene scene : {SlicerScene::kPlus, SlicerScene::kRas}) {
    for (const char* extension : {".tfm", ".h5"}) {
      SCOPED_TRACE(std::string(SlicerSceneName(scene)) + extension);
      // Exact example: SimpleITK's matrix is bit for bit the expected one, and Slicer's node.
      const std::string exact = dir + "/exact_" + SlicerSceneName(scene) + extension;
      WriteSlicerTransformFile(ExactCalibration(), scene, exact);
      const Matrix34 read = ReadWithSimpleItk(python, exact);
      EXPECT_EQ(testing::MaxAbsDiff(read, ExpectedResampling(ExactCalibration(), scene)), 0.0);
      const Matrix34 node = SlicerToParent(read);
      const Matrix34 promised =
          scene == SlicerScene::kPlus
              ? ExactCalibration()
              : Matrix34((kLpsRas * Full(ExactCalibration()) * kLpsRas).topRows<3>());
      EXPECT_EQ(testing::MaxAbsDiff(node, promised), 0.0) << node;
      // PLUS's matrix: equal to rounding (different inverse code).
      const std::string plus = dir + "/plus_" + SlicerSceneName(scene) + extension;
      WriteSlicerTransformFile(PlusCalibration(), scene, plus);
      const Matrix34 read_plus = ReadWithSimpleItk(python, plus);
      EXPECT_MATRIX_NEAR(read_plus, ExpectedResampling(PlusCalibration(), scene), 1e-9);
      if (scene == SlicerScene::kPlus) {
        EXPECT_MATRIX_NEAR(SlicerToParent(read_plus), PlusCalibration(), 1e-9);
      }
    }
  }
}

TEST(SlicerSimpleItkTest, ReadsTheCompositeTransformsSimpleItkWrites) {
  std::string why;
  const std::string python = SimpleItkPython(&why);
  if (python.empty()) GTEST_SKIP() << why;
  const std::string dir = testing::TempDir("SlicerSimpleItkComposite");
  const Matrix34 f = ExpectedResampling(ExactCalibration(), SlicerScene::kPlus);
  std::string numbers;
  for (int i = 0; i < 9; ++i) numbers += " " + std::to_string(f(i / 3, i % 3));
  for (int i = 0; i < 3; ++i) numbers += " " + std::to_string(f(i, 3));
  for (const char* name : {"/composite.h5", "/composite.tfm"}) {
    const std::string path = dir + name;
    ASSERT_EQ(
        std::system((python + " " + Script() + " composite '" + path + "'" + numbers).c_str()), 0);
    const SlicerTransformFile read = ReadSlicerTransformFile(path);
    EXPECT_FALSE(read.scene_marked) << path;
    EXPECT_EQ(read.scene, SlicerScene::kPlus);
    EXPECT_EQ(testing::MaxAbsDiff(read.probe_from_image, ExactCalibration()), 0.0) << path;
  }
}

}  // namespace
}  // namespace uscal
