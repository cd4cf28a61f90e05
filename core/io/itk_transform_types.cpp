#include "core/io/itk_transform_types.h"

#include "core/util/errors.h"

namespace uscal {

namespace {

bool IsAffineType(const std::string& type) {
  for (const char* name : {"AffineTransform", "MatrixOffsetTransformBase"}) {
    for (const char* scalar : {"_double_3_3", "_float_3_3"}) {
      if (type == std::string(name) + scalar) return true;
    }
  }
  return false;
}

[[noreturn]] void Fail(const ItkTransformRecord& record, const std::string& path,
                       const std::string& what) {
  ThrowInputError(path, record.line, (record.where.empty() ? "" : record.where + ": ") + what);
}

}  // namespace

bool IsItkCompositeType(const std::string& type) {
  return type == "CompositeTransform_double_3" || type == "CompositeTransform_float_3" ||
         type == "CompositeTransform_double_3_3" || type == "CompositeTransform_float_3_3";
}

Matrix34 SingleItkAffine(const std::vector<ItkTransformRecord>& records, const std::string& path) {
  if (records.empty()) ThrowInputError(path, 0, "no transform in the file (missing key Transform)");
  size_t first = 0;
  if (IsItkCompositeType(records[0].type)) {
    if (records.size() == 1) Fail(records[0], path, "an empty composite transform");
    first = 1;
  }
  const ItkTransformRecord& record = records[first];
  if (records.size() > first + 1) {
    Fail(records[first + 1], path, "more than one transform (uscal reads one affine)");
  }
  if (IsItkCompositeType(record.type)) Fail(record, path, "a composite inside a composite");
  if (!IsAffineType(record.type)) {
    Fail(record, path,
         "transform type " + record.type +
             " is not supported (AffineTransform_double_3_3, one affine)");
  }
  if (record.parameters.size() != 12) {
    Fail(record, path,
         record.parameters.empty() ? "missing key Parameters"
                                   : "Parameters: expected 12 numbers, found " +
                                         std::to_string(record.parameters.size()));
  }
  std::vector<double> fixed = record.fixed;
  if (fixed.empty()) fixed = {0, 0, 0};
  if (fixed.size() != 3) {
    Fail(record, path,
         "FixedParameters: expected 3 numbers, found " + std::to_string(fixed.size()));
  }
  Matrix34 affine;
  for (int i = 0; i < 9; ++i) affine(i / 3, i % 3) = record.parameters[i];
  const Eigen::Vector3d centre(fixed[0], fixed[1], fixed[2]);
  const Eigen::Vector3d t(record.parameters[9], record.parameters[10], record.parameters[11]);
  affine.col(3) = t + centre - affine.leftCols<3>() * centre;
  if (!affine.allFinite()) Fail(record, path, "the transform has numbers that are not finite");
  return affine;
}

}  // namespace uscal
