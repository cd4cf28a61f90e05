#include "core/io/calibration_file.h"

#include "core/io/igstk_xml.h"
#include "core/io/plus_transform.h"
#include "core/io/slicer_transform_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

std::tm Now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return local;
}

// The file's matrix and what it says about it, before straightening.
CalibrationRecord ReadAsFileHasIt(const std::string& path, const CalibrationReadOptions& options) {
  CalibrationRecord calibration;
  if (IsItkTransformPath(path)) {
    const SlicerTransformFile file = ReadSlicerTransformFile(path, options.unmarked_slicer_scene);
    calibration.file_matrix = file.probe_from_image;
    calibration.slicer_scene = file.scene;
    calibration.slicer_scene_marked = file.scene_marked;
    calibration.format = path.size() > 3 && path.substr(path.size() - 3) == ".h5"
                             ? CalibrationFormat::kH5
                             : CalibrationFormat::kTfm;
    calibration.format_name =
        "ITK transform for 3D Slicer (LPS, resampling direction; shown "
        "as probe_from_image)";
    return calibration;
  }
  const std::string text = ReadTextFile(path);
  if (text.find("precomputed_transform") != std::string::npos ||
      text.find("PRECOMPUTED_TRANSFORM") != std::string::npos) {
    const PrecomputedTransform transform = ParsePrecomputedTransformXml(text, path);
    if (transform.kind != PrecomputedTransform::kAffine) {
      ThrowInputError(path, 0,
                      "a rigid transform has no pixel scales: an ultrasound calibration "
                      "is affine (12 numbers)");
    }
    calibration.file_matrix = transform.affine;
    calibration.error_mm = transform.estimation_error;
    calibration.description = transform.description;
    calibration.date = ParseIgstkDate(transform.computation_date);
    calibration.format = CalibrationFormat::kIgstk;
    calibration.format_name = "IGSTK precomputed_transform XML (affine)";
    return calibration;
  }
  const PlusTransformElement transform = ParsePlusTransformXml(text, path);
  calibration.file_matrix = transform.matrix.topRows<3>();
  calibration.error_mm = transform.error_mm;
  calibration.date = ParsePlusDate(transform.date);
  calibration.format = CalibrationFormat::kPlus;
  calibration.format_name = text.find("<ProbeCalibrationResult") != std::string::npos
                                ? "PLUS fCal results (<CalibrationResults> Image -> Probe)"
                                : "PLUS <Transform From=\"Image\" To=\"Probe\"> calibration";
  return calibration;
}

}  // namespace

bool ParseCalibrationFormat(const std::string& name, CalibrationFormat* format) {
  if (name == "igstk")
    *format = CalibrationFormat::kIgstk;
  else if (name == "plus")
    *format = CalibrationFormat::kPlus;
  else if (name == "tfm")
    *format = CalibrationFormat::kTfm;
  else if (name == "h5")
    *format = CalibrationFormat::kH5;
  else
    return false;
  return true;
}

std::string CalibrationRecord::StraighteningWarning(const std::string& path) const {
  return straightening ? straightening->WarningLine(path) : std::string();
}

CalibrationRecord ReadCalibrationFile(const std::string& path,
                                      const CalibrationReadOptions& options) {
  CalibrationRecord calibration = ReadAsFileHasIt(path, options);
  const StraightenedCalibration straight = StraightenCalibration(
      calibration.file_matrix, options.image_width, options.image_height, path);
  // A matrix straight to the file's rounding is kept as it is, so conversions lose nothing.
  calibration.probe_from_image = calibration.file_matrix;
  if (straight.straightening.changed()) {
    calibration.straightening = straight.straightening;
    calibration.probe_from_image = straight.probe_from_image.Affine();
  }
  return calibration;
}

void WriteCalibrationFile(const CalibrationRecord& calibration, CalibrationFormat format,
                          const std::string& path, SlicerScene scene) {
  const std::tm date = calibration.date.value_or(Now());
  switch (format) {
    case CalibrationFormat::kIgstk: {
      PrecomputedTransform transform;
      transform.description = calibration.description.empty() ? "uscal calibration" : calibration.description;
      transform.computation_date = IgstkDate(date);
      transform.estimation_error = calibration.error_mm;
      transform.affine = calibration.probe_from_image;
      WritePrecomputedTransformXml(transform, path);
      return;
    }
    case CalibrationFormat::kPlus: {
      PlusTransformElement transform;
      transform.matrix.topRows<3>() = calibration.probe_from_image;
      transform.error_mm = calibration.error_mm;
      transform.date = PlusDate(date);
      WritePlusTransformXml(transform, path);
      return;
    }
    case CalibrationFormat::kTfm:
    case CalibrationFormat::kH5:
      if (path != "-" && (format == CalibrationFormat::kH5) !=
                             (path.size() > 3 && path.substr(path.size() - 3) == ".h5")) {
        ThrowInputError(path, 0,
                        format == CalibrationFormat::kH5
                            ? "an .h5 transform file must end in .h5"
                            : "a text ITK transform file must end in .tfm or .txt");
      }
      if (path == "-" && format == CalibrationFormat::kH5) {
        ThrowInputError(path, 0, "an .h5 transform is binary and cannot go to standard output");
      }
      WriteSlicerTransformFile(calibration.probe_from_image, scene, path);
      return;
  }
}

}  // namespace uscal
