#pragma once
// A calibration as an ITK transform text file (.tfm) for 3D Slicer (docs/formats.md 1.4).
// Convention (docs/formats-conventions.md): ITK files hold the RESAMPLING transform in LPS.
// uscal treats the pixel frame (u, v, 0) and the Probe frame as LPS spaces, as ITK treats the
// grid of an .mha read with spacing 1, so the file holds inverse(probe_from_image): Slicer
// loads it as the transform "to parent" probe_from_image, converted to RAS.
#include <string>
#include <string_view>

#include "core/geometry/probe_from_image.h"

namespace uscal {

// AffineTransform_double_3_3 with Parameters = the 9 numbers of A row-major then t, of
// inverse(probe_from_image) = [A | t]; FixedParameters (the centre) 0 0 0. Atomic.
void WriteItkTfm(const Matrix34& probe_from_image, const std::string& path);
std::string ItkTfmText(const Matrix34& probe_from_image, const std::string& path);

// probe_from_image from a .tfm with one AffineTransform_{double,float}_3_3 (any centre):
// the inverse of the file's resampling transform. Throws InputError on anything else.
Matrix34 ReadItkTfm(const std::string& path);
Matrix34 ParseItkTfm(std::string_view text, const std::string& path);

}  // namespace uscal
