#include "core/io/calibration_file.h"

#include "core/io/igstk_xml.h"
#include "core/io/itk_tfm.h"
#include "core/io/plus_transform.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::tm Now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return local;
}

}  // namespace

bool ParseCalibrationFormat(const std::string& name, CalibrationFormat* format) {
  if (name == "igstk") *format = CalibrationFormat::kIgstk;
  else if (name == "plus") *format = CalibrationFormat::kPlus;
  else if (name == "tfm") *format = CalibrationFormat::kTfm;
  else return false;
  return true;
}

CalibrationRecord ReadCalibrationFile(const std::string& path) {
  CalibrationRecord calibration;
  if (EndsWith(path, ".tfm")) {
    calibration.probe_from_image = ReadItkTfm(path);
    return calibration;
  }
  const std::string text = ReadTextFile(path);
  if (text.find("precomputed_transform") != std::string::npos ||
      text.find("PRECOMPUTED_TRANSFORM") != std::string::npos) {
    const PrecomputedTransform transform = ParsePrecomputedTransformXml(text, path);
    calibration.probe_from_image = transform.affine;
    calibration.error_mm = transform.estimation_error;
    calibration.description = transform.description;
    calibration.date = ParseIgstkDate(transform.computation_date);
    return calibration;
  }
  const PlusTransformElement transform = ParsePlusTransformXml(text, path);
  calibration.probe_from_image = transform.matrix.topRows<3>();
  calibration.error_mm = transform.error_mm;
  calibration.date = ParsePlusDate(transform.date);
  return calibration;
}

void WriteCalibrationFile(const CalibrationRecord& calibration, CalibrationFormat format,
                          const std::string& path) {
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
      WriteItkTfm(calibration.probe_from_image, path);
      return;
  }
}

}  // namespace uscal
