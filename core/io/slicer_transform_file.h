#pragma once
// probe_from_image in an ITK transform file for 3D Slicer (.tfm, .txt or .h5, told apart by
// the file name), in one of the two Slicer scene conventions (slicer_scene.h).
#include <string>

#include "core/io/slicer_scene.h"

namespace uscal {

// .tfm, .txt, .h5.
bool IsItkTransformPath(const std::string& path);

// Atomic; the file carries uscal's marker of `scene`. Throws InputError for another extension
// or a matrix that is not invertible.
void WriteSlicerTransformFile(const Matrix34& probe_from_image, SlicerScene scene,
                              const std::string& path);
// The file's content, for writers that write several files as one.
std::string SlicerTransformFileBytes(const Matrix34& probe_from_image, SlicerScene scene,
                                     const std::string& path);

struct SlicerTransformFile {
  Matrix34 probe_from_image = Matrix34::Identity();
  Matrix34 resampling = Matrix34::Identity();  // what the file holds (LPS, resampling)
  SlicerScene scene = SlicerScene::kPlus;
  bool scene_marked = false;  // true: uscal's marker said; false: `unmarked_scene` assumed
};

// The scene of uscal's marker when the file has one, else `unmarked_scene` (kPlus: what Slicer
// writes when a SlicerIGT user saves an ImageToProbe node).
SlicerTransformFile ReadSlicerTransformFile(const std::string& path,
                                            SlicerScene unmarked_scene = SlicerScene::kPlus);

}  // namespace uscal
