#pragma once
// A calibration in any of the files that carry one (docs/formats.md 1.2-1.4), for
// `uscal convert`, `uscal info`, `uscal evaluate` and the studio: IGSTK precomputed_transform
// XML, PLUS <Transform From="Image" To="Probe"> (a device set or fCal's results file), ITK
// transform files for 3D Slicer (.tfm, .txt, .h5). A matrix that is not exactly
// [R diag(sx, sy, 1) | t] (PLUS's) is straightened, and the record says by how much.
#include <ctime>
#include <optional>
#include <string>

#include "core/geometry/calibration_straightening.h"
#include "core/io/slicer_scene.h"

namespace uscal {

enum class CalibrationFormat { kIgstk, kPlus, kTfm, kH5 };

// "igstk", "plus", "tfm", "h5"; false for anything else.
bool ParseCalibrationFormat(const std::string& name, CalibrationFormat* format);

struct CalibrationReadOptions {
  // The image the straightening's pixel displacement is measured over (the files do not
  // say); 640 x 480 unless the caller knows better.
  int image_width = 640, image_height = 480;
  // The convention of an ITK file without uscal's marker (slicer_scene.h).
  SlicerScene unmarked_slicer_scene = SlicerScene::kPlus;
};

struct CalibrationRecord {
  // pixel -> mm, scales included: the file's matrix, or its straightened form when it had to be.
  Matrix34 probe_from_image = Matrix34::Identity();
  double error_mm = 0;          // RMS residual; 0 when the file has none (.tfm)
  std::string description;      // IGSTK only
  std::optional<std::tm> date;  // when it was computed, when the file says so
  CalibrationFormat format = CalibrationFormat::kIgstk;  // the file's
  std::string format_name;  // "IGSTK precomputed_transform XML (affine)", ...
  // Set when the file's matrix had to be straightened (straightening.changed()).
  std::optional<CalibrationStraightening> straightening;
  Matrix34 file_matrix = Matrix34::Identity();  // as the file had it (after ITK's inversion)
  std::optional<SlicerScene> slicer_scene;      // ITK files: the convention used
  bool slicer_scene_marked = false;             // ITK files: uscal's marker said so

  // The warning line of the straightening ("" when none), naming `path`.
  std::string StraighteningWarning(const std::string& path) const;
};

// By name and content: .tfm/.txt/.h5 are ITK; an .xml with <precomputed_transform> is IGSTK,
// else PLUS. Throws InputError on anything that is not a calibration (straightening limits in
// calibration_straightening.h).
CalibrationRecord ReadCalibrationFile(const std::string& path,
                                      const CalibrationReadOptions& options = {});

// Atomic. A missing date becomes now; a missing IGSTK description becomes "uscal calibration".
// `scene` matters for the ITK formats only.
void WriteCalibrationFile(const CalibrationRecord& calibration, CalibrationFormat format,
                          const std::string& path, SlicerScene scene = SlicerScene::kPlus);

}  // namespace uscal
