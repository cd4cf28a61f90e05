#include "core/io/slicer_transform_file.h"

#include "core/io/itk_h5.h"
#include "core/io/itk_tfm.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsH5(const std::string& path) { return EndsWith(path, ".h5"); }

// "-" is standard output (core/util/atomic_file.h): the text format, as for a .tfm.
bool IsStandardOutput(const std::string& path) { return path == "-"; }

}  // namespace

bool IsItkTransformPath(const std::string& path) {
  return EndsWith(path, ".tfm") || EndsWith(path, ".txt") || IsH5(path);
}

std::string SlicerTransformFileBytes(const Matrix34& probe_from_image, SlicerScene scene,
                                     const std::string& path) {
  if (!IsItkTransformPath(path) && !IsStandardOutput(path)) {
    ThrowInputError(path, 0, "an ITK transform file must end in .tfm, .txt or .h5");
  }
  const Matrix34 resampling = ItkResamplingFromProbeFromImage(probe_from_image, scene, path);
  return IsH5(path) ? ItkH5Bytes(resampling, scene, path) : ItkTfmText(resampling, scene, path);
}

void WriteSlicerTransformFile(const Matrix34& probe_from_image, SlicerScene scene,
                              const std::string& path) {
  WriteFileAtomically(path, SlicerTransformFileBytes(probe_from_image, scene, path));
}

SlicerTransformFile ReadSlicerTransformFile(const std::string& path, SlicerScene unmarked_scene) {
  const ItkAffineFile file =
      IsH5(path) ? ReadItkH5(path) : ParseItkTfm(ReadTextFile(path, InputKind::kText), path);
  SlicerTransformFile result;
  result.resampling = file.resampling;
  result.scene_marked = file.scene.has_value();
  result.scene = file.scene.value_or(unmarked_scene);
  result.probe_from_image = ProbeFromImageFromItkResampling(file.resampling, result.scene, path);
  return result;
}

}  // namespace uscal
