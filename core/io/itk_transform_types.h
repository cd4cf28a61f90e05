#pragma once
// What the text (.tfm, .txt) and HDF5 (.h5) forms of an ITK transform file share: the list of
// transforms in file order, and the one affine uscal reads from it.
#include <string>
#include <vector>

#include "core/geometry/probe_from_image.h"

namespace uscal {

struct ItkTransformRecord {
  std::string type;  // "AffineTransform_double_3_3", "CompositeTransform_double_3"
  int line = 0;      // text files: the Transform line; 0 in an .h5
  std::vector<double> parameters, fixed;
  std::string where;  // .h5: "/TransformGroup/1", for messages
};

// CompositeTransform_{double,float}_3 (ITK's HDF5 name) or ..._3_3 (its text name).
bool IsItkCompositeType(const std::string& type);

// The affine [A | offset] of the only affine in `records` (x' = A (x - c) + c + t, so
// offset = t + c - A c), optionally inside a composite that comes first (ITK writes the
// composite, with no parameters, before its components). Types: AffineTransform and
// MatrixOffsetTransformBase, double or float, 3_3. Throws InputError naming path and the line
// or group on no transform, several, another type, or parameters of the wrong count.
Matrix34 SingleItkAffine(const std::vector<ItkTransformRecord>& records, const std::string& path);

}  // namespace uscal
