#include "core/io/itk_tfm.h"

#include <gtest/gtest.h>

#include "core/io/slicer_transform_file.h"
#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

// Hand-computed (docs/formats-conventions.md): R = 90 degrees about z, sx = 0.1, sy = 0.2,
// t = (10, 20, 30). P = [R diag(0.1, 0.2, 1) | t] = [0 -0.2 0 10; 0.1 0 0 20; 0 0 1 30].
// P^-1 = [0 10 0 -200; -5 0 0 50; 0 0 1 -30]; C P^-1 C (C = diag(-1, -1, 1)) flips the signs
// of the entries that mix the z row or column with x or y:
// [0 10 0 200; -5 0 0 -50; 0 0 1 -30].
Matrix34 Example() {
  Matrix34 probe_from_image;
  probe_from_image << 0, -0.2, 0, 10, 0.1, 0, 0, 20, 0, 0, 1, 30;
  return probe_from_image;
}

Matrix34 Rows(std::initializer_list<double> numbers) {
  Matrix34 m;
  int i = 0;
  for (const double value : numbers) m(i / 4, i % 4) = value, ++i;
  return m;
}

TEST(ItkTfmTest, EachSceneWritesItsHandComputedResamplingTransform) {
  const Matrix34 ras = ItkResamplingFromProbeFromImage(Example(), SlicerScene::kRas, "mem");
  EXPECT_MATRIX_NEAR(ras, Rows({0, 10, 0, -200, -5, 0, 0, 50, 0, 0, 1, -30}), 1e-12);
  const Matrix34 plus = ItkResamplingFromProbeFromImage(Example(), SlicerScene::kPlus, "mem");
  EXPECT_MATRIX_NEAR(plus, Rows({0, 10, 0, 200, -5, 0, 0, -50, 0, 0, 1, -30}), 1e-12);
  // Slicer's formula (to parent = C F^-1 C) gives P itself in the plus scene...
  EXPECT_MATRIX_NEAR(SlicerNodeToParent(plus, "mem"), Example(), 1e-12);
  // ... and C P C in the ras scene: pixel (100, 50), loaded at RAS (-100, -50, 0), lands at
  // RAS (0, -30, 30), the Probe point (0, 30, 30) read as LPS.
  const Eigen::Vector3d in_ras = SlicerNodeToParent(ras, "mem") * Eigen::Vector4d(-100, -50, 0, 1);
  EXPECT_MATRIX_NEAR(in_ras, Eigen::Vector3d(0, -30, 30), 1e-12);

  EXPECT_EQ(ItkTfmText(plus, SlicerScene::kPlus, "mem"),
            "#Insight Transform File V1.0\n#uscal slicer-scene: plus\n#Transform 0\n"
            "Transform: AffineTransform_double_3_3\n"
            "Parameters: 0 10 0 -5 0 0 0 0 1 200 -50 -30\nFixedParameters: 0 0 0\n");
}

TEST(ItkTfmTest, RoundTripsInBothScenesAndHonoursTheMarker) {
  const std::string dir = testing::TempDir("ItkTfmRoundTrip");
  for (const SlicerScene scene : {SlicerScene::kPlus, SlicerScene::kRas}) {
    for (const char* name : {"/cal.tfm", "/cal.txt", "/cal.h5"}) {
      const std::string path = dir + name;
      WriteSlicerTransformFile(Example(), scene, path);
      // The marker wins over the convention assumed for unmarked files.
      const SlicerTransformFile read = ReadSlicerTransformFile(
          path, scene == SlicerScene::kPlus ? SlicerScene::kRas : SlicerScene::kPlus);
      EXPECT_TRUE(read.scene_marked) << path;
      EXPECT_EQ(read.scene, scene) << path;
      EXPECT_MATRIX_NEAR(read.probe_from_image, Example(), 1e-12);
    }
  }
}

TEST(ItkTfmTest, ReadsCentresCompositesAndSlicerFilesWithoutAMarker) {
  // The plus-scene transform about the centre c = (1, 2, 3): t' = offset - c + A c with
  // offset = (200, -50, -30), A c = (20, -5, 3): t' = (219, -57, -30).
  const ItkAffineFile centred = ParseItkTfm(
      "#Insight Transform File V1.0\n#Transform 0\nTransform: "
      "MatrixOffsetTransformBase_double_3_3\n"
      "Parameters: 0 10 0 -5 0 0 0 0 1 219 -57 -30\nFixedParameters: 1 2 3\n",
      "centred.tfm");
  EXPECT_FALSE(centred.scene.has_value());
  EXPECT_MATRIX_NEAR(ProbeFromImageFromItkResampling(centred.resampling, SlicerScene::kPlus, "c"),
                     Example(), 1e-12);
  // What ITK writes for a composite of one affine (text names it ..._3_3).
  const ItkAffineFile composite = ParseItkTfm(
      "#Insight Transform File V1.0\n#Transform 0\nTransform: CompositeTransform_double_3_3\n"
      "#Transform 1\nTransform: AffineTransform_double_3_3\n"
      "Parameters: 0 10 0 -5 0 0 0 0 1 200 -50 -30\nFixedParameters: 0 0 0\n",
      "composite.tfm");
  EXPECT_MATRIX_NEAR(ProbeFromImageFromItkResampling(composite.resampling, SlicerScene::kPlus, "c"),
                     Example(), 1e-12);
}

TEST(ItkTfmTest, BadInput) {
  const std::string path = testing::TempDir("ItkTfmBad") + "/bad.tfm";
  auto rejected = [&](const std::string& text, const std::string& words) {
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadSlicerTransformFile(path); }, path, words);
  };
  const std::string head = "#Insight Transform File V1.0\n#Transform 0\n";
  const std::string affine = "Transform: AffineTransform_double_3_3\n";
  rejected(head + affine + "Parameters: 1 0 0 0 1 0 0 0 1 0 0\n",
           ":4: Parameters: expected 12 numbers, found 11");
  rejected(head + affine + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 z\n", "'z' is not a number");
  rejected(head + affine + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 1e999\n", "is not a number");
  rejected(head + "Transform: BSplineTransform_double_3_3\n",
           "BSplineTransform_double_3_3 is not supported");
  rejected(head + affine + "Parameters: 0 0 0 0 0 0 0 0 0 1 2 3\n", "not invertible");
  rejected(head + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 0\n", "Parameters before any Transform line");
  rejected(head + affine, "missing key Parameters");
  rejected(head + affine + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 0\n" + affine +
               "Parameters: 1 0 0 0 1 0 0 0 1 0 0 0\n",
           "more than one transform");
  rejected(head + "Transform: CompositeTransform_double_3_3\n", "an empty composite transform");
  rejected("#Insight Transform File V1.0\n#uscal slicer-scene: lps\n" + affine,
           "expected plus or ras");
  rejected("Transform: AffineTransform_double_3_3\n", "not an ITK transform file");
  rejected("", "empty file");
  Matrix34 flat = Example();
  flat.col(0).setZero();
  ExpectInputError([&] { WriteSlicerTransformFile(flat, SlicerScene::kPlus, path + ".tfm"); },
                   path + ".tfm", "not invertible");
  ExpectInputError([&] { WriteSlicerTransformFile(Example(), SlicerScene::kPlus, path + ".xml"); },
                   path + ".xml", "must end in .tfm, .txt or .h5");
}

TEST(ItkH5Test, BadInput) {
  const std::string dir = testing::TempDir("ItkH5Bad");
  const std::string good = dir + "/good.h5";
  WriteSlicerTransformFile(Example(), SlicerScene::kPlus, good);
  const std::string bytes = ReadWholeFile(good);
  const std::string path = dir + "/bad.h5";
  auto rejected = [&](const std::string& content, const std::string& words) {
    testing::WriteBytes(path, content);
    ExpectInputError([&] { ReadSlicerTransformFile(path); }, path, words);
  };
  rejected("", "empty file");
  rejected("#Insight Transform File V1.0\n", "not an HDF5 file");
  rejected(bytes.substr(0, bytes.size() / 2), "not a readable HDF5 file");
  rejected(bytes.substr(0, 200), "not a readable HDF5 file");
}

}  // namespace
}  // namespace uscal
