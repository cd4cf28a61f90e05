#pragma once
// The two ways a calibration can land in a 3D Slicer scene (docs/formats-conventions.md,
// "Transforms for 3D Slicer"). ITK transform files (.tfm, .txt, .h5) hold the RESAMPLING
// transform F (fixed -> moving, the inverse of the one that moves an object) in LPS; Slicer
// reads F as the node's transform from parent and converts it to RAS with C = diag(-1, -1, 1):
//   node to-parent = C F^-1 C.
// - kPlus (the default): the node's to-parent matrix is probe_from_image P itself, as in a
//   SlicerIGT scene, where PLUS's matrices go onto the nodes unchanged (sequence metafile
//   reader, OpenIGTLink from PLUS Server). The file holds F = C P^-1 C.
// - kRas: the image frame and the Probe frame are LPS spaces, as for an image loaded through
//   Slicer's volume reader (pixel (u, v) at LPS (u, v, 0), RAS (-u, -v, 0)). The file holds
//   F = P^-1 and the node's to-parent matrix is C P C.
#include <optional>
#include <string>

#include "core/geometry/probe_from_image.h"

namespace uscal {

enum class SlicerScene { kPlus, kRas };

// "plus", "ras"; false for anything else.
bool ParseSlicerScene(const std::string& name, SlicerScene* scene);
const char* SlicerSceneName(SlicerScene scene);

// [A | t]^-1; throws InputError naming `path` when A is singular or not finite.
Matrix34 InvertAffine(const Matrix34& affine, const std::string& path);

// The resampling transform F an ITK file must hold for `scene` (see above).
Matrix34 ItkResamplingFromProbeFromImage(const Matrix34& probe_from_image, SlicerScene scene,
                                         const std::string& path);
// probe_from_image from a file's F read in `scene`. Throws InputError when F is not
// invertible or puts the image more than 10 m from the probe (value_checks.h).
Matrix34 ProbeFromImageFromItkResampling(const Matrix34& resampling, SlicerScene scene,
                                         const std::string& path);
// Slicer's own formula: the node's transform to parent (RAS) after loading F, C F^-1 C.
Matrix34 SlicerNodeToParent(const Matrix34& resampling, const std::string& path);

// What an ITK transform file holds after its centre is folded in (x' = A x + offset, i.e.
// [A | offset]), and the convention uscal marked it with when uscal wrote it.
struct ItkAffineFile {
  Matrix34 resampling = Matrix34::Identity();
  std::optional<SlicerScene> scene;  // from the uscal marker; none in other tools' files
};

}  // namespace uscal
