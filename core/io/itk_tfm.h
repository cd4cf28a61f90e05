#pragma once
// ITK transform text files (.tfm, .txt; docs/formats.md 1.4) of one affine, as 3D Slicer reads
// and writes them. Conventions (LPS, resampling direction, the two Slicer scenes):
// slicer_scene.h and docs/formats-conventions.md.
#include <optional>
#include <string>
#include <string_view>

#include "core/io/slicer_scene.h"

namespace uscal {

// AffineTransform_double_3_3 with Parameters = the 9 numbers of A row-major then t of
// resampling = [A | t], FixedParameters (the centre) 0 0 0, and, when `scene` is given, a
// comment line "#uscal slicer-scene: plus" (ITK and Slicer skip comment lines).
std::string ItkTfmText(const Matrix34& resampling, std::optional<SlicerScene> scene,
                       const std::string& path);

// One AffineTransform or MatrixOffsetTransformBase (double or float, 3_3, any centre), or a
// CompositeTransform holding exactly one of them (what ITK writes for a composite). Throws
// InputError naming path, line and key on anything else.
ItkAffineFile ParseItkTfm(std::string_view text, const std::string& path);

}  // namespace uscal
