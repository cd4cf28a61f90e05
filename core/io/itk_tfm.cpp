#include "core/io/itk_tfm.h"

#include <Eigen/LU>
#include <cmath>

#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

// [A | t]^-1 = [A^-1 | -A^-1 t], for an A far from singular.
bool Invert(const Matrix34& affine, Matrix34* inverse) {
  const Eigen::Matrix3d a = affine.leftCols<3>();
  const double scale = a.cwiseAbs().maxCoeff();
  if (!affine.allFinite() || scale == 0 || std::abs(a.determinant()) <= 1e-12 * std::pow(scale, 3)) {
    return false;
  }
  const Eigen::Matrix3d a_inverse = a.inverse();
  *inverse << a_inverse, -a_inverse * affine.col(3);
  return true;
}

std::vector<double> Numbers(std::string_view value, size_t count, const std::string& key,
                            int line, const std::string& path) {
  const std::vector<std::string_view> tokens = SplitBlanks(value);
  if (tokens.size() != count) {
    ThrowInputError(path, line, key + ": expected " + std::to_string(count) + " numbers, found " +
                                    std::to_string(tokens.size()));
  }
  std::vector<double> numbers;
  for (const std::string_view token : tokens) {
    const std::optional<double> number = ParseFiniteDouble(token);
    if (!number) ThrowInputError(path, line, key + ": '" + std::string(token) + "' is not a number");
    numbers.push_back(*number);
  }
  return numbers;
}

}  // namespace

std::string ItkTfmText(const Matrix34& probe_from_image, const std::string& path) {
  Matrix34 resampling;
  if (!Invert(probe_from_image, &resampling)) {
    ThrowInputError(path, 0, "probe_from_image is not invertible: no .tfm can hold it");
  }
  std::string parameters;
  for (int i = 0; i < 9; ++i) parameters += " " + FormatShortest(resampling(i / 3, i % 3));
  for (int i = 0; i < 3; ++i) parameters += " " + FormatShortest(resampling(i, 3));
  return "#Insight Transform File V1.0\n#Transform 0\nTransform: AffineTransform_double_3_3\n"
         "Parameters:" + parameters + "\nFixedParameters: 0 0 0\n";
}

void WriteItkTfm(const Matrix34& probe_from_image, const std::string& path) {
  WriteFileAtomically(path, ItkTfmText(probe_from_image, path));
}

Matrix34 ParseItkTfm(std::string_view text, const std::string& path) {
  std::string type;
  std::vector<double> parameters, fixed;
  int transforms = 0;
  int parameters_line = 0;
  int line_number = 0;
  bool first = true;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = Trim(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (first && line.rfind("#Insight Transform File", 0) != 0) {
      ThrowInputError(path, line_number, "not an ITK transform file (no '#Insight Transform File' line)");
    }
    first = false;
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) ThrowInputError(path, line_number, "expected 'Key: value'");
    const std::string key(Trim(line.substr(0, colon)));
    const std::string_view value = Trim(line.substr(colon + 1));
    if (key == "Transform") {
      if (++transforms > 1) ThrowInputError(path, line_number, "more than one transform (uscal reads one affine)");
      type = std::string(value);
      if (type != "AffineTransform_double_3_3" && type != "AffineTransform_float_3_3") {
        ThrowInputError(path, line_number, "transform type " + type + " is not supported (AffineTransform_double_3_3)");
      }
    } else if (key == "Parameters") {
      parameters = Numbers(value, 12, key, line_number, path);
      parameters_line = line_number;
    } else if (key == "FixedParameters") {
      fixed = Numbers(value, 3, key, line_number, path);
    } else {
      ThrowInputError(path, line_number, "unknown key " + key);
    }
  }
  if (first) ThrowInputError(path, 0, "empty file");
  if (type.empty()) ThrowInputError(path, 0, "missing key Transform");
  if (parameters.empty()) ThrowInputError(path, 0, "missing key Parameters");
  if (fixed.empty()) fixed = {0, 0, 0};
  // ITK: x' = A (x - c) + c + t, i.e. the offset is t + c - A c.
  Matrix34 resampling;
  for (int i = 0; i < 9; ++i) resampling(i / 3, i % 3) = parameters[i];
  const Eigen::Vector3d centre(fixed[0], fixed[1], fixed[2]);
  const Eigen::Vector3d t(parameters[9], parameters[10], parameters[11]);
  resampling.col(3) = t + centre - resampling.leftCols<3>() * centre;
  Matrix34 probe_from_image;
  if (!Invert(resampling, &probe_from_image)) ThrowInputError(path, parameters_line, "the transform is not invertible");
  for (int i = 0; i < 3; ++i) {
    ThrowIfProblem(PositionProblem(probe_from_image(i, 3)), path, parameters_line, "Parameters: probe_from_image translation");
  }
  return probe_from_image;
}

Matrix34 ReadItkTfm(const std::string& path) { return ParseItkTfm(ReadTextFile(path, InputKind::kText), path); }

}  // namespace uscal
