// The calibration session's shared step: the calibration's options and input, the
// background run, and the calibration files it exports and imports (docs/formats.md 1.2-1.4).
#include "core/session/calibration_step.h"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "core/calibration/calibration_data.h"
#include "core/io/calibration_file.h"
#include "core/io/igstk_xml.h"
#include "core/io/plus_config.h"
#include "core/io/plus_transform.h"
#include "core/io/slicer_transform_file.h"
#include "core/segmentation/wire_recording_segmentation.h"
#include "core/session/annotated_points.h"
#include "core/session/n_wire_session.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal {

using I = SessionInput;

CalibrationStep::CalibrationStep(SessionContext* context)
    : context_(context), calibration_job_("CalibrationJob", context->runner) {
  calibration_job_.SetProgressObserver([this](const JobProgress& progress) {
    if (context_->events.progress) context_->events.progress(progress);
  });
}

// --- Calibration ---------------------------------------------------------------------------

CalibrationOptions CalibrationStep::EffectiveCalibrationOptions() const {
  const SessionDocument& document = context_->document;
  CalibrationOptions options = document.calibration;
  options.method = MethodOf(document.phantom);
  options.phantom_name = PhantomName(document.phantom);
  options.source = document.source.Description();
  if (context_->sequence) {
    options.image_width = context_->sequence->width;
    options.image_height = context_->sequence->height;
  }
  return options;
}

CalibrationScene CalibrationStep::Scene() const {
  const SessionDocument& document = context_->document;
  const std::optional<CalibrationReport>& report = context_->report;
  if (!context_->sequence || !document.result) return {};
  std::optional<Eigen::Matrix4d> phantom_from_tracker;
  if (report && report->has_phantom_pose && !report->reference_is_phantom_sensor) {
    phantom_from_tracker = report->phantom_from_reference;
  }
  return BuildPlaneScene(
      *context_->sequence, document.EffectiveLines(),
      ProbeFromImage::FromAffine(document.result->probe_from_image.topRows<3>()),
      phantom_from_tracker);
}

bool CalibrationStep::RequestSetCalibrationOptions(const CalibrationOptions& options) {
  const bool done = context_->Request(I::kRequestSetCalibrationOptions, [&] {
    CalibrationOptions effective = options;
    effective.method = MethodOf(context_->document.phantom);
    std::string why;
    return effective.IsValid(&why) || context_->Fail("calibration settings: " + why);
  });
  if (!done) return false;
  context_->document.calibration = options;
  context_->CalibrationInputsChanged();
  return true;
}

bool CalibrationStep::RequestCalibrate() {
  CalibrationData data;
  const CalibrationOptions options = EffectiveCalibrationOptions();
  const bool done = context_->Request(I::kRequestCalibrate, [&] {
    std::string why;
    return CalibrationInput(&data, &why) || context_->Fail(why);
  });
  if (!done) return false;
  const std::optional<WirePhantomSetup> n_wire = SessionWireSetup(context_->document);
  if (n_wire && n_wire->reference_from_phantom) {
    StartNWireCalibration(data, options);
    context_->Changed();
    return true;
  }
  auto report = std::make_shared<CalibrationReport>();
  calibration_job_.RequestStart(
      [data = std::move(data), options, report](JobControl* control) {
        *report = Calibrate(data, options, control);
        return report->cancelled ? JobOutcome::Cancelled() : JobOutcome::Succeeded();
      },
      [this, report](const JobOutcome& outcome) { FinishCalibration(outcome, report.get()); });
  context_->Changed();
  return true;
}

void CalibrationStep::StartNWireCalibration(const CalibrationData& data,
                                            const CalibrationOptions& options) {
  const WirePhantomSetup setup = *SessionWireSetup(context_->document);
  const std::string validation_path = context_->document.validation_path;
  NWireWorkflowOptions workflow;
  workflow.base.calibration = options;
  auto n_wire = std::make_shared<NWireWorkflowReport>();
  auto report = std::make_shared<CalibrationReport>();
  calibration_job_.RequestStart(
      [points = data.points, setup, validation_path, workflow, n_wire,
       report](JobControl* control) {
        std::optional<TrackedPoints> validation;
        if (!validation_path.empty()) {
          // Its progress under its own name (the calibration recording may be segmented
          // at the same time); the calibration's cancel reaches it at the next frame.
          JobControl validation_control([&validation_control, control](const JobProgress& p) {
            if (Cancelled(control)) validation_control.RequestCancel();
            ReportProgress(control, "segmenting the validation recording", p.done, p.total);
          });
          const SegmentedRecording recording = SegmentWireRecording(
              validation_path, setup, WireSegmentationJobOptions{}, &validation_control);
          if (recording.report.cancelled) return JobOutcome::Cancelled();
          validation = recording.report.ToTrackedPoints(setup.reference_from_phantom);
        }
        *n_wire = RunNWireWorkflow(points, validation ? &*validation : nullptr, setup.phantom,
                                   workflow, control);
        if (Cancelled(control)) return JobOutcome::Cancelled();
        *report = n_wire->calibration.report;
        return JobOutcome::Succeeded();
      },
      [this, n_wire, report](const JobOutcome& outcome) {
        FinishCalibration(outcome, report.get());
        if (outcome.kind == JobOutcome::Kind::kSucceeded) {
          context_->n_wire_report = std::move(*n_wire);
          context_->Changed();
        }
      });
}

PlusTransformElement CalibrationStep::ImageToProbeElement() const {
  PlusTransformElement element;  // From="Image" To="Probe"
  element.matrix = context_->document.result->probe_from_image;
  element.error_mm = ExportedErrorMm();
  element.date = PlusDateNow();
  return element;
}

double CalibrationStep::ExportedErrorMm() const {
  const SessionDocument& document = context_->document;
  if (context_->n_wire_report && document.result->imported_from.empty()) {
    return context_->n_wire_report->error_mm();
  }
  return document.result->rms_mm;
}

bool CalibrationStep::RequestSetValidationRecording(const std::string& path) {
  const bool done = context_->Request(I::kRequestSetCalibrationOptions, [&] {
    if (!SessionWireSetup(context_->document)) {
      return context_->Fail("a validation recording is for N-wire recordings (a wire phantom "
                            "whose definition has N patterns)");
    }
    return path.empty() || std::filesystem::exists(path) ||
           context_->Fail(path + ": cannot open file: no such file");
  });
  if (!done) return false;
  context_->document.validation_path = path;
  context_->CalibrationInputsChanged();
  return true;
}

void CalibrationStep::FinishCalibration(const JobOutcome& outcome, CalibrationReport* report) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kSucceeded:
      context_->report = std::move(*report);
      context_->document.result = SessionCalibration{context_->report->probe_from_image.Matrix4(),
                                                     context_->report->rms_mm, "", ""};
      context_->Process(I::kCalibrationSucceeded);
      break;
    case JobOutcome::Kind::kCancelled: context_->Process(I::kCalibrationCancelled); break;
    case JobOutcome::Kind::kFailed:
      context_->Process(I::kCalibrationFailed);
      context_->Fail("calibration failed: " + outcome.message);
      break;
  }
  context_->Changed();
}

bool CalibrationStep::CalibrationInput(CalibrationData* data, std::string* why) const {
  const SessionDocument& document = context_->document;
  const CalibrationOptions options = EffectiveCalibrationOptions();
  if (!options.IsValid(why)) {
    *why = "calibration settings: " + *why;
    return false;
  }
  if (options.method == CalibrationMethod::kPointer && !document.tip_in_stylus) {
    *why = "the pointer method needs the stylus tip (in the Stylus frame): run the pivot "
           "calibration first";
    return false;
  }
  const std::optional<PhantomDefinition> wires = SessionWirePhantom(document, document.phantom);
  if (NeedsDefinition(document.phantom) && !wires) {
    *why = "a wire phantom read from a sequence needs its definition (docs/formats.md 2.3): "
           "give it in step 1 (\"Phantom definition...\") or use the three-wire phantom";
    return false;
  }
  CalibrationFeatures features;
  features.phantom = document.phantom;
  features.definition = wires;
  const LineRecords lines = document.EffectiveLines();
  TrackedPoints points;
  try {
    if (IsPlanePhantom(document.phantom)) {
      features.sequence = context_->sequence.get();
      features.lines = &lines;
      features.source = "the detected lines";
    } else {
      points = TrackedPointsFromAnnotations(*context_->sequence, document.annotations,
                                            options.method == CalibrationMethod::kPointer
                                                ? document.tip_in_stylus
                                                : std::nullopt,
                                            SessionReferenceFromPhantom(document))
                   .points;
      features.points = &points;
      features.source = "the annotated points";
    }
    *data = AssembleCalibrationData(features);
  } catch (const InputError& e) {
    *why = e.what();
    return false;
  }
  if (!IsPlanePhantom(document.phantom) && data->points.empty()) {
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

bool CalibrationStep::RequestExport(const std::string& path, CalibrationFileFormat format,
                                    SlicerScene scene) {
  if (!context_->Request(I::kRequestExport)) return false;
  SessionDocument& document = context_->document;
  const SessionCalibration& result = *document.result;
  const ProbeFromImage probe_from_image =
      ProbeFromImage::FromAffine(result.probe_from_image.topRows<3>());
  try {
    switch (format) {
      case CalibrationFileFormat::kIgstkXml:
        WriteCalibrationXml(probe_from_image, result.rms_mm,
                            "uscal " + std::string(PhantomName(document.phantom)) +
                                " calibration, probe_from_image (pixel -> mm) of " +
                                document.source.Description(),
                            path);
        break;
      case CalibrationFileFormat::kPlusTransform:
        WritePlusTransformXml(ImageToProbeElement(), path);
        break;
      case CalibrationFileFormat::kPlusConfiguration:
        if (document.plus_configuration.empty()) {
          throw InputError("the phantom's definition did not come from a PLUS device set: "
                           "choose the PLUS <Transform> element instead");
        }
        WriteFileAtomically(path, PlusConfigurationWithTransform(document.plus_configuration,
                                                                 document.phantom_definition_path,
                                                                 ImageToProbeElement()));
        break;
      case CalibrationFileFormat::kItkTfm:
      case CalibrationFileFormat::kItkH5:
        WriteSlicerTransformFile(probe_from_image.Affine(), scene, path);
        break;
    }
  } catch (const InputError& e) {
    context_->Process(I::kExportFailed);
    return context_->Fail(std::string("export failed: ") + e.what() +
                          " (choose another folder or name)");
  }
  document.exported_path = path;
  context_->Process(I::kExportSucceeded);
  context_->Changed();
  return true;
}

bool CalibrationStep::RequestImportCalibration(const std::string& path) {
  if (!context_->Request(I::kRequestImportCalibration)) return false;
  SessionDocument& document = context_->document;
  SessionCalibration imported;
  try {
    imported = ImportCalibration(path, context_->sequence.get());
  } catch (const InputError& e) {
    context_->Process(I::kImportFailed);
    context_->Changed();
    return context_->Fail(std::string("import failed: ") + e.what());
  }
  document.result = imported;
  context_->Process(I::kImportSucceeded);
  context_->Changed();
  return true;
}

}  // namespace uscal
