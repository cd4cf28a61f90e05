// The calibration session's calibration: its options and input, the background run, and
// the calibration files it exports and imports (formats.md 1.2-1.4).
#include <ctime>
#include <memory>
#include <string>
#include <utility>

#include "core/calibration/calibrate.h"
#include "core/io/calibration_file.h"
#include "core/io/igstk_xml.h"
#include "core/io/plus_transform.h"
#include "core/io/slicer_transform_file.h"
#include "core/session/calibration_session_component.h"
#include "core/session/calibration_session_internal.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

// --- Calibration ---------------------------------------------------------------------------

CalibrationOptions CalibrationSessionComponent::EffectiveCalibrationOptions() const {
  CalibrationOptions options = document_.calibration;
  options.method = MethodFor(document_.phantom);
  options.phantom_name = PhantomName(document_.phantom);
  options.source = document_.source.Description();
  if (sequence_) {
    options.image_width = sequence_->width;
    options.image_height = sequence_->height;
  }
  return options;
}

CalibrationScene CalibrationSessionComponent::Scene() const {
  if (!sequence_ || !document_.result) return {};
  std::optional<Eigen::Matrix4d> phantom_from_tracker;
  if (report_ && report_->has_phantom_pose && !report_->reference_is_phantom_sensor) {
    phantom_from_tracker = report_->phantom_from_reference;
  }
  return BuildPlaneScene(
      *sequence_, document_.EffectiveLines(),
      ProbeFromImage::FromAffine(document_.result->probe_from_image.topRows<3>()),
      phantom_from_tracker);
}

void CalibrationSessionComponent::ClearResult() {
  report_.reset();
  document_.result.reset();
}

bool CalibrationSessionComponent::RequestSetCalibrationOptions(const CalibrationOptions& options) {
  if (machine_.Accepts(I::kRequestSetCalibrationOptions)) {
    CalibrationOptions effective = options;
    effective.method = MethodFor(document_.phantom);
    std::string why;
    if (!effective.IsValid(&why)) return Fail("calibration settings: " + why);
  }
  if (!machine_.Process(I::kRequestSetCalibrationOptions)) return false;
  document_.calibration = options;
  AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestCalibrate() {
  CalibrationData data;
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (machine_.Accepts(I::kRequestCalibrate)) {
    std::string why;
    if (!CalibrationInput(&data, &why)) return Fail(why);
  }
  if (!machine_.Process(I::kRequestCalibrate)) return false;
  auto report = std::make_shared<CalibrationReport>();
  calibration_job_.RequestStart(
      [data = std::move(data), options, report](JobControl* control) {
        *report = Calibrate(data, options, control);
        return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
      },
      [this, report](const JobOutcome& outcome) { FinishCalibration(outcome, report.get()); });
  Changed();
  return true;
}

void CalibrationSessionComponent::FinishCalibration(const JobOutcome& outcome,
                                                    CalibrationReport* report) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      report_ = std::move(*report);
      document_.result =
          SessionCalibration{report_->probe_from_image.Matrix4(), report_->rms_mm, "", ""};
      machine_.Process(I::kCalibrationSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: machine_.Process(I::kCalibrationCancelled); break;
    case JobOutcome::Kind::kFailed:
      machine_.Process(I::kCalibrationFailed);
      Fail("calibration failed: " + outcome.message);
      break;
  }
  Changed();
}

bool CalibrationSessionComponent::CalibrationInput(CalibrationData* data, std::string* why) const {
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (!options.IsValid(why)) {
    *why = "calibration settings: " + *why;
    return false;
  }
  try {
    if (options.method == CalibrationMethod::kPlane) {
      data->planes = PlaneObservationsFromLines(*sequence_, document_.EffectiveLines(),
                                                "the detected lines");
      return true;
    }
    if (options.method == CalibrationMethod::kPointer && !document_.tip_in_stylus) {
      *why = "the pointer method needs the stylus tip (in the Stylus frame): run the pivot "
             "calibration first";
      return false;
    }
    if (options.method == CalibrationMethod::kWirePhantom) {
      const auto phantom = WirePhantomOf(document_);
      if (!phantom) {
        *why = "a wire phantom read from a sequence needs its definition (formats.md 2.3): "
               "give it in step 1 (\"Phantom definition...\") or use the three-wire phantom";
        return false;
      }
      data->phantom = *phantom;
    }
    data->points = AnnotatedPoints().points;
  } catch (const InputError& e) {
    *why = e.what();
    return false;
  }
  if (data->points.empty()) {
    *why = "no annotated points yet: click the target on some frames (Enter accepts a suggestion)";
    return false;
  }
  return true;
}

// --- Export and import -----------------------------------------------------------------

namespace {

// probe_from_image and its error from any calibration file (core/io/calibration_file.h),
// measured against the session's image size when frames are loaded.
SessionCalibration ImportCalibration(const std::string& path, const TrackedSequence* sequence) {
  CalibrationReadOptions options;
  if (sequence != nullptr && sequence->has_images()) {
    options.image_width = sequence->width;
    options.image_height = sequence->height;
  }
  const CalibrationRecord record = ReadCalibrationFile(path, options);
  SessionCalibration calibration;
  calibration.imported_from = path;
  calibration.probe_from_image.topRows<3>() = record.probe_from_image;
  calibration.rms_mm = record.error_mm;
  calibration.straightening_warning = record.StraighteningWarning(path);
  return calibration;
}

}  // namespace

bool CalibrationSessionComponent::RequestExport(const std::string& path,
                                                CalibrationFileFormat format, SlicerScene scene) {
  if (!machine_.Process(I::kRequestExport)) return false;
  const SessionCalibration& result = *document_.result;
  const ProbeFromImage probe_from_image =
      ProbeFromImage::FromAffine(result.probe_from_image.topRows<3>());
  try {
    switch (format) {
      case CalibrationFileFormat::kIgstkXml:
        WriteCalibrationXml(probe_from_image, result.rms_mm,
                            "uscal " + std::string(PhantomName(document_.phantom)) +
                                " calibration, probe_from_image (pixel -> mm) of " +
                                document_.source.Description(),
                            path);
        break;
      case CalibrationFileFormat::kPlusTransform: {
        PlusTransformElement element;
        element.matrix = result.probe_from_image;
        element.error_mm = result.rms_mm;
        const std::time_t now = std::time(nullptr);
        element.date = PlusDate(*std::localtime(&now));
        WritePlusTransformXml(element, path);
        break;
      }
      case CalibrationFileFormat::kItkTfm:
      case CalibrationFileFormat::kItkH5:
        WriteSlicerTransformFile(probe_from_image.Affine(), scene, path);
        break;
    }
  } catch (const InputError& e) {
    machine_.Process(I::kExportFailed);
    return Fail(std::string("export failed: ") + e.what() + " (choose another folder or name)");
  }
  document_.exported_path = path;
  machine_.Process(I::kExportSucceeded);
  Changed();
  return true;
}

bool CalibrationSessionComponent::RequestImportCalibration(const std::string& path) {
  if (!machine_.Process(I::kRequestImportCalibration)) return false;
  SessionCalibration imported;
  try {
    imported = ImportCalibration(path, sequence_.get());
  } catch (const InputError& e) {
    machine_.Process(I::kImportFailed);
    Changed();
    return Fail(std::string("import failed: ") + e.what());
  }
  document_.result = imported;
  machine_.Process(I::kImportSucceeded);
  Changed();
  return true;
}

}  // namespace uscal
