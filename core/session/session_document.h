#pragma once
// Everything a calibration session holds that the user chose or that took time to compute:
// what the session file stores (session_file.h) and what reopening restores. The frames
// themselves are not stored: the data source says how to get them again (a sequence file,
// or the simulator with its seed, which reproduces the same frames).
#include <map>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/calibration/calibration_options.h"
#include "core/data/line_record.h"
#include "core/data/phantom_definition.h"
#include "core/session/annotation_history.h"
#include "core/session/frame_annotation.h"
#include "core/segmentation/line_detector_options.h"
#include "core/segmentation/point_target_detector.h"
#include "core/session/roi_shape.h"
#include "core/simulation/simulation_options.h"

namespace uscal {

enum class DataSourceKind { kSimulated, kSequenceFile };

struct DataSource {
  DataSourceKind kind = DataSourceKind::kSimulated;
  SimulationOptions simulation;  // kSimulated
  std::string sequence_path;     // kSequenceFile
  // "simulated cambridge scan, seed 1, 530 frames" or the file's path.
  std::string Description() const;
};

// The calibration the session holds: computed from its features, or imported from a file.
struct SessionCalibration {
  Eigen::Matrix4d probe_from_image = Eigen::Matrix4d::Identity();  // pixel -> mm, scales in
  double rms_mm = 0;
  std::string imported_from;  // empty when the session computed it
  // What the import straightened (calibration_straightening.h); not saved in the session.
  std::string straightening_warning;
};

struct SessionDocument {
  DataSource source;
  // The phantom the frames show; chooses the calibration equations.
  Phantom phantom = Phantom::kCambridge;
  std::optional<RoiShape> roi;  // unset until frames are loaded
  // n, sigma, T, d, p; its roi is made from `roi` whenever the detector runs.
  LineDetectorOptions line_detector;
  // The frame the detector preview shows ("another random frame").
  int sample_frame = 0;
  // The point-target detector behind the suggestions; its shape is set from the phantom.
  PointTargetDetectorOptions point_detector;
  // One record per frame once lines were detected (docs/formats.md 2.2), empty before.
  LineRecords lines;
  // Frames the user accepted or rejected by hand, overriding the detector's verdict.
  std::map<int, bool> accepted_by_hand;
  // Point-target phantoms (cross-wire, wire phantoms, pointer): what was clicked on each
  // frame, and the wire of each frame range (wire phantoms).
  FrameAnnotations annotations;
  WireRanges wire_ranges;
  // Undo and redo of the annotations, saved with them.
  AnnotationHistory annotation_history;
  // The pointer method's tip in the Stylus frame (mm), from a pivot calibration: with each
  // frame's StylusToTracker it gives TipInTracker. Carried over to new data.
  std::optional<Eigen::Vector3d> tip_in_stylus;
  // A wire phantom's definition read from a file (docs/formats.md 2.3) and that file: the
  // phantom's geometry for recorded sequences (a simulated scan has its own, and the
  // three-wire phantom a built-in one). Carried over to new sequences.
  std::optional<PhantomDefinition> phantom_definition;
  std::string phantom_definition_path;
  // When the definition came from a PLUS device set (core/io/plus_config.h): the file's
  // text, for its <Segmentation> parameters, its Phantom->Reference and the copy exported
  // with Image->Probe set. Empty for a definition JSON.
  std::string plus_configuration;
  // N-wire recordings: the automatic segmentation has put its dots into the annotations
  // (once, when the recording was first loaded; later edits are the user's).
  bool wires_segmented = false;
  // N-wire recordings: the second recording the calibration is validated on (empty: none).
  std::string validation_path;
  // Solver, RANSAC and its seed; method, phantom name and image size are set from the
  // session when a calibration starts.
  CalibrationOptions calibration;
  std::optional<SessionCalibration> result;
  // Where the calibration was exported last (empty when it was not).
  std::string exported_path;
  // Name of the session machine's state when saved, for restoring the furthest step.
  std::string state;

  // The detector's verdict unless the user overrode it.
  bool FrameAccepted(const LineRecord& record) const;
  int AcceptedFrameCount() const;
  // The lines with the user's verdicts applied: what the calibration uses.
  LineRecords EffectiveLines() const;
};

// The wires of `phantom` for this document: a simulated scan's own; for a recorded
// sequence the definition given, else the phantom's default (DefinitionFor); nullopt for a
// phantom without wires or a recorded wire phantom without a definition.
std::optional<PhantomDefinition> SessionWirePhantom(const SessionDocument& document,
                                                    Phantom phantom);

// Where those wires come from (the studio's step 1 says it), with `simulated_data`: the
// loaded data is a simulated scan.
enum class WireSource { kNoWires, kSimulation, kFile, kDefault, kMissing };
WireSource WireSourceOf(const SessionDocument& document, Phantom phantom, bool simulated_data);

}  // namespace uscal
