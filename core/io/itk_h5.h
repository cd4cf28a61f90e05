#pragma once
// ITK's HDF5 transform files (.h5), 3D Slicer's default format for transforms: datasets
// /TransformGroup/<i>/TransformType (string), TransformParameters and TransformFixedParameters
// (1-D doubles), plus /ITKVersion-style strings at the root. Same conventions as the .tfm
// (slicer_scene.h); uscal's marker is a root string dataset /uscal_slicer_scene, which ITK
// and Slicer do not look at.
#include <optional>
#include <string>

#include "core/io/slicer_scene.h"

namespace uscal {

// The bytes of a file with one AffineTransform_double_3_3 at /TransformGroup/0, built in
// memory (the caller writes them atomically). `path` names the file in messages.
std::string ItkH5Bytes(const Matrix34& resampling, std::optional<SlicerScene> scene,
                       const std::string& path);

// The one affine of the file, alone or in a composite (itk_transform_types.h). Throws
// InputError naming the file and the dataset on a file that is not HDF5, is larger than
// kMaxItkH5Bytes, or does not hold such a transform.
ItkAffineFile ReadItkH5(const std::string& path);

inline constexpr std::size_t kMaxItkH5Bytes = std::size_t{16} << 20;

}  // namespace uscal
