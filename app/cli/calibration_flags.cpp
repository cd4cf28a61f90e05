#include "app/cli/calibration_flags.h"

#include <cstdio>

#include "core/util/errors.h"

namespace uscal::cli {

void AddSlicerSceneOption(CLI::App* command, std::string* scene) {
  command
      ->add_option("--slicer-scene", *scene,
                   "convention of .tfm/.h5 files for 3D Slicer: plus (the node's to-parent "
                   "matrix is the PLUS matrix, as in SlicerIGT scenes) or ras (LPS/RAS "
                   "conversion, for images loaded with Slicer's volume reader)")
      ->check(CLI::IsMember({"plus", "ras"}))
      ->capture_default_str();
}

SlicerScene SlicerSceneFromFlag(const std::string& scene) {
  SlicerScene parsed = SlicerScene::kPlus;
  if (!ParseSlicerScene(scene, &parsed)) {
    throw InputError("--slicer-scene " + scene + ": expected plus or ras");
  }
  return parsed;
}

void PrintStraighteningWarning(const std::string& line) {
  if (!line.empty()) std::fprintf(stderr, "warning: %s\n", line.c_str());
}

}  // namespace uscal::cli
