#include "core/io/itk_tfm.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

// Hand-computed (docs/formats-conventions.md): R = 90 degrees about z, sx = 0.1, sy = 0.2,
// t = (10, 20, 30). A = R diag(0.1, 0.2, 1) = [0 -0.2 0; 0.1 0 0; 0 0 1].
// inverse: A^-1 = [0 10 0; -5 0 0; 0 0 1], -A^-1 t = -(200, -50, 30) = (-200, 50, -30).
Matrix34 Example() {
  Matrix34 probe_from_image;
  probe_from_image << 0, -0.2, 0, 10,
                      0.1, 0, 0, 20,
                      0, 0, 1, 30;
  return probe_from_image;
}

TEST(ItkTfmTest, WritesTheResamplingTransformOfTheHandComputedExample) {
  const std::string text = ItkTfmText(Example(), "mem.tfm");
  const std::string parameters_key = "Parameters: ";
  const size_t start = text.find(parameters_key);
  ASSERT_NE(start, std::string::npos);
  const size_t end = text.find('\n', start);
  EXPECT_EQ(text.substr(0, start),
            "#Insight Transform File V1.0\n#Transform 0\nTransform: AffineTransform_double_3_3\n");
  EXPECT_EQ(text.substr(end), "\nFixedParameters: 0 0 0\n");
  std::istringstream numbers(text.substr(start + parameters_key.size(), end - start - parameters_key.size()));
  const double expected[12] = {0, 10, 0, -5, 0, 0, 0, 0, 1, -200, 50, -30};
  for (const double value : expected) {
    double read = 0;
    ASSERT_TRUE(numbers >> read);
    EXPECT_NEAR(read, value, 1e-12);
  }
  EXPECT_FALSE(numbers >> std::ws && !numbers.eof()) << "more than 12 parameters";
  // The file's transform takes the probe point of pixel (100, 50) back to that pixel.
  const Eigen::Vector3d in_probe = Example() * Eigen::Vector4d(100, 50, 0, 1);
  EXPECT_MATRIX_NEAR(in_probe, Eigen::Vector3d(0, 30, 30), 1e-12);
}

TEST(ItkTfmTest, RoundTripsAndHonoursTheCentre) {
  const std::string path = testing::TempDir("ItkTfmRoundTrip") + "/cal.tfm";
  WriteItkTfm(Example(), path);
  EXPECT_MATRIX_NEAR(ReadItkTfm(path), Example(), 1e-12);
  // The same resampling transform expressed about the centre c = (1, 2, 3):
  // t' = offset - c + A c with offset = (-200, 50, -30), A c = (20, -5, 3): t' = (-181, 43, -30).
  const Matrix34 centred = ParseItkTfm(
      "#Insight Transform File V1.0\n#Transform 0\nTransform: AffineTransform_double_3_3\n"
      "Parameters: 0 10 0 -5 0 0 0 0 1 -181 43 -30\nFixedParameters: 1 2 3\n",
      "centred.tfm");
  EXPECT_MATRIX_NEAR(centred, Example(), 1e-12);
}

TEST(ItkTfmTest, BadInput) {
  const std::string path = testing::TempDir("ItkTfmBad") + "/bad.tfm";
  auto rejected = [&](const std::string& text, const std::string& words) {
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadItkTfm(path); }, path, words);
  };
  const std::string head = "#Insight Transform File V1.0\n#Transform 0\n";
  rejected(head + "Transform: AffineTransform_double_3_3\nParameters: 1 0 0 0 1 0 0 0 1 0 0\n",
           ":4: Parameters: expected 12 numbers, found 11");
  rejected(head + "Transform: AffineTransform_double_3_3\nParameters: 1 0 0 0 1 0 0 0 1 0 0 z\n", "'z' is not a number");
  rejected(head + "Transform: BSplineTransform_double_3_3\n", "BSplineTransform_double_3_3 is not supported");
  rejected(head + "Transform: AffineTransform_double_3_3\nParameters: 0 0 0 0 0 0 0 0 0 1 2 3\n", "not invertible");
  rejected(head + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 0\n", "missing key Transform");
  rejected("Transform: AffineTransform_double_3_3\n", "not an ITK transform file");
  rejected("", "empty file");
  Matrix34 flat = Example();
  flat.col(0).setZero();
  ExpectInputError([&] { WriteItkTfm(flat, path + ".out"); }, path + ".out", "not invertible");
}

}  // namespace
}  // namespace uscal
