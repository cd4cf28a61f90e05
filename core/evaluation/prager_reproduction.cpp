#include "core/evaluation/prager_reproduction.h"

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "core/calibration/calibrate.h"
#include "core/evaluation/calibration_difference.h"
#include "core/evaluation/calibration_precision.h"
#include "core/evaluation/calibration_residual_map.h"
#include "core/evaluation/html_text.h"
#include "core/evaluation/point_views.h"
#include "core/evaluation/reconstruction_accuracy.h"
#include "core/evaluation/reconstruction_precision.h"
#include "core/segmentation/line_detector.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// Seed 000, Tables 3-6.
const PaperFigures kCrossWirePaper{20, 51, 53, 0.56, 190, 1.47, 3.37, 23520, 1.65, 4.78,
                                   12800, 0.04, 1.12, -3.98, 4.31};
const PaperFigures kThreeWirePaper{10, 106, 193, 1.04, 45, 5.37, 12.09, 11760, 2.67, 10.31,
                                   6400, -0.15, 2.18, -8.10, 7.83};
const PaperFigures kSingleWallPaper{20, 480, 578, 0.48, 190, 3.27, 10.07, 23520, 3.43, 11.67,
                                    12800, 0.14, 1.63, -6.53, 5.72};
const PaperFigures kCambridgePaper{20, 530, 530, 0.34, 190, 0.92, 2.32, 23520, 2.17, 7.13,
                                   12800, 0.23, 1.33, -5.62, 4.46};

// Independent streams for every (phantom, trial, purpose): SplitMix64 of the mixed ids.
uint64_t DeriveSeed(uint64_t seed, uint64_t a, uint64_t b, uint64_t c) {
  uint64_t z = seed ^ (a * 0x9E3779B97F4A7C15ULL) ^ (b * 0xC2B2AE3D27D4EB4FULL) ^
               (c * 0x165667B19E3779F9ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

enum Purpose : uint64_t {
  kCalibrationScan = 1,
  kLocalisation = 2,
  kPrecisionScan = 3,
  kAccuracyScan = 4,
  kConstruction = 5
};

// The three-wire phantom as built (PragerReproductionOptions::wire_construction_sigma_mm).
PhantomDefinition AsBuilt(const PhantomDefinition& drawing, double sigma_mm, std::mt19937_64& rng) {
  std::normal_distribution<double> error(0, sigma_mm);
  PhantomDefinition built = drawing;
  for (Wire& w : built.wires) {
    w.from += Eigen::Vector3d(error(rng), error(rng), error(rng));
    w.to += Eigen::Vector3d(error(rng), error(rng), error(rng));
  }
  return built;
}

// Prager's line detector on every rendered frame (the whole image as ROI: the simulated
// linear probe fills it), as `uscal detect-lines` would run it.
PlaneObservations LinesFromImages(const SimulatedScan& scan, const std::string& source) {
  LineDetectorOptions detector_options;
  detector_options.roi =
      RegionOfInterest::Rectangle(0, 0, scan.sequence.width, scan.sequence.height);
  const LineDetector detector(detector_options, scan.sequence.width, scan.sequence.height);
  LineRecords lines;
  for (size_t i = 0; i < scan.sequence.frames.size(); ++i) {
    lines.push_back(detector.Detect(scan.sequence.frames[i].image).ToLineRecord(static_cast<int>(i)));
  }
  return PlaneObservationsFromLines(scan.sequence, lines, source);
}

struct PhantomSetup {
  Phantom phantom;
  const char* name;
  CalibrationMethod method;
  const PaperFigures* paper;
};

const PhantomSetup kPhantoms[] = {
    {Phantom::kCrossWire, "Cross-wire", CalibrationMethod::kPointTarget, &kCrossWirePaper},
    {Phantom::kThreeWire, "Three-wire", CalibrationMethod::kWirePhantom, &kThreeWirePaper},
    {Phantom::kSingleWall, "Single-wall", CalibrationMethod::kPlane, &kSingleWallPaper},
    {Phantom::kCambridge, "Cambridge", CalibrationMethod::kPlane, &kCambridgePaper},
};

// Where the evaluation targets sit (the cross; the pin plate's centre), mm. Any place serves:
// the simulated tracker's error does not depend on where the sensor is.
const Eigen::Vector3d kCrossInTracker(0, 0, -20);

// The evaluation scans of one trial index, shared by the four phantoms' calibrations of that
// index (the paper scanned after each calibration; sharing the views removes scan-to-scan
// luck from the comparison between phantoms).
struct EvaluationScans {
  TrackedPoints precision_views;  // Fig. 9
  TrackedPoints accuracy_views;   // Fig. 10-11
};

EvaluationScans MakeEvaluationScans(const PragerReproductionOptions& options, int trial,
                                    const ProbeFromImage& truth, const SimulationOptions& image) {
  EvaluationScans scans;
  PointViewOptions fig9;
  fig9.views_per_point = options.precision_views;
  fig9.max_inclination_deg = 67;
  fig9.max_twist_deg = 87;
  fig9.width = image.width;
  fig9.height = image.height;
  fig9.noise_position_mm = image.noise_position_mm;
  fig9.noise_rotation_deg = image.noise_rotation_deg;
  fig9.localisation = options.localisation;
  std::mt19937_64 precision_rng(DeriveSeed(options.seed, 0, static_cast<uint64_t>(trial), kPrecisionScan));
  scans.precision_views =
      SimulatePointViews({{"cross", kCrossInTracker}}, truth, fig9, precision_rng);
  PointViewOptions fig11 = fig9;
  fig11.views_per_point = options.accuracy_views_per_pin;
  fig11.max_inclination_deg = 31;
  fig11.max_twist_deg = 83;
  std::mt19937_64 accuracy_rng(DeriveSeed(options.seed, 0, static_cast<uint64_t>(trial), kAccuracyScan));
  scans.accuracy_views =
      SimulatePointViews(EightPinPhantom(kCrossInTracker), truth, fig11, accuracy_rng);
  return scans;
}

std::vector<KnownDistance> PinDistances() {
  std::vector<KnownDistance> distances;
  for (const LabelPair& pair : EightPinDistances()) distances.push_back({pair.a, pair.b, 100.0, ""});
  return distances;
}

}  // namespace

bool PragerReproductionOptions::IsValid(std::string* why) const {
  if (trials < 2 || trials > 1000) return *why = "trials must be 2 to 1000", false;
  if (precision_views < 2 || precision_views > 10000) {
    return *why = "precision_views must be 2 to 10000", false;
  }
  if (accuracy_views_per_pin < 1 || accuracy_views_per_pin > 1000) {
    return *why = "accuracy_views_per_pin must be 1 to 1000", false;
  }
  return localisation.IsValid(why);
}

PragerReproductionReport ReproducePrager1998(const PragerReproductionOptions& options,
                                             const JobControl* control) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("reproduction options: " + why);
  const auto start = std::chrono::steady_clock::now();
  PragerReproductionReport report;
  report.options = options;
  std::map<int, EvaluationScans> scans;  // by trial index, made on first use
  const std::vector<KnownDistance> pin_distances = PinDistances();
  std::mt19937_64 construction_rng(DeriveSeed(options.seed, 0, 0, kConstruction));
  const PhantomDefinition three_wire_drawing = BuiltInThreeWirePhantom();
  const PhantomDefinition three_wire_built =
      AsBuilt(three_wire_drawing, options.wire_construction_sigma_mm, construction_rng);
  int64_t done = 0;
  const int64_t total = 3LL * options.trials + std::max(2, options.trials / 2);
  for (uint64_t p = 0; p < std::size(kPhantoms); ++p) {
    const PhantomSetup& setup = kPhantoms[p];
    PhantomReproduction result;
    result.phantom = setup.phantom;
    result.name = setup.name;
    result.paper = *setup.paper;
    result.trials = setup.phantom == Phantom::kThreeWire ? std::max(2, options.trials / 2)
                                                                  : options.trials;
    std::vector<ProbeFromImage> calibrations;
    std::vector<double> precision, accuracy;
    double rms_sum = 0, used_sum = 0, total_sum = 0, condition_sum = 0, corner_sum = 0,
           uncertainty_sum = 0;
    for (int trial = 0; trial < result.trials && !Cancelled(control); ++trial) {
      ReportProgress(control, std::string("calibrating ") + setup.name, done++, total);
      SimulationOptions simulation;
      simulation.phantom = setup.phantom;
      simulation.seed = DeriveSeed(options.seed, p + 1, static_cast<uint64_t>(trial), kCalibrationScan);
      simulation.protocol = ScanProtocol::kPaper;
      const bool plane = setup.method == CalibrationMethod::kPlane;
      simulation.render_images = plane && options.detect_lines;
      simulation.phantom_definition = three_wire_built;
      const SimulatedScan scan = Simulate(simulation, control);
      std::mt19937_64 rng(DeriveSeed(options.seed, p + 1, static_cast<uint64_t>(trial), kLocalisation));
      CalibrationData data;
      CalibrationOptions calibration;
      calibration.method = setup.method;
      calibration.phantom_name = PhantomName(setup.phantom);
      calibration.source = std::string(setup.name) + " trial " + std::to_string(trial + 1);
      calibration.image_width = simulation.width;
      calibration.image_height = simulation.height;
      if (plane) {
        data.planes = options.detect_lines ? LinesFromImages(scan, calibration.source)
                                           : DetectedLines(scan, options.localisation, rng);
      } else {
        data.points = ClickedPoints(scan, options.localisation, rng);
        data.phantom = three_wire_drawing;  // the calibration knows only the drawing
      }
      CalibrationReport calibrated;
      try {
        calibrated = Calibrate(data, calibration);
      } catch (const std::exception& e) {  // InputError or UnidentifiableError: a failed trial
        result.failures.push_back(calibration.source + ": " + e.what());
        continue;
      }
      ++result.calibrated;
      calibrations.push_back(calibrated.probe_from_image);
      rms_sum += calibrated.rms_mm;
      used_sum += calibrated.frames_used;
      total_sum += simulation.FrameCount();
      condition_sum += calibrated.condition_numbers.scaled;
      result.scaled_condition_max =
          std::max(result.scaled_condition_max, calibrated.condition_numbers.scaled);
      const Eigen::Vector2d corner(simulation.width - 1, simulation.height - 1);
      corner_sum += (calibrated.probe_from_image.PointInProbe(corner.x(), corner.y()) -
                     scan.truth.probe_from_image.PointInProbe(corner.x(), corner.y()))
                        .norm();
      auto it = scans.find(trial);
      if (it == scans.end()) {
        it = scans.emplace(trial, MakeEvaluationScans(options, trial, scan.truth.probe_from_image,
                                                      simulation))
                 .first;
      }
      const ReconstructionPrecisionReport cloud =
          EvaluateReconstructionPrecision(it->second.precision_views, calibrated.probe_from_image);
      for (const ReconstructionPrecisionReport::Target& target : cloud.targets) {
        const std::vector<double> distances = PairDistances(target.reconstructed);
        precision.insert(precision.end(), distances.begin(), distances.end());
      }
      uncertainty_sum += cloud.targets.front().cloud.rms_location_uncertainty;
      const ReconstructionAccuracyReport lengths = EvaluateReconstructionAccuracy(
          it->second.accuracy_views, pin_distances, calibrated.probe_from_image);
      accuracy.insert(accuracy.end(), lengths.errors_mm.begin(), lengths.errors_mm.end());
      if (setup.phantom == Phantom::kCambridge && !report.sample_report) {
        report.sample_report = calibrated;
        EvaluationTables& tables = report.sample_tables;
        tables.sources = {calibration.source + ": simulated Cambridge scan, " +
                              std::to_string(simulation.FrameCount()) + " frames",
                          "Fig. 9 scan: " + std::to_string(options.precision_views) +
                              " views of a cross", "Fig. 10-11 scan: 8 pins, " +
                              std::to_string(options.accuracy_views_per_pin) + " views each"};
        tables.calibration_residuals = ResidualsInImage(calibrated, data);
        tables.reconstruction_precision = cloud;
        tables.reconstruction_accuracy = lengths;
        ValidationTarget cross;
        cross.point_in_phantom = kCrossInTracker;
        tables.validation = ValidateCalibration(it->second.precision_views,
                                                calibrated.probe_from_image, cross, {});
      }
    }
    if (result.calibrated > 0) {
      const double n = result.calibrated;
      result.rms_mm = rms_sum / n;
      result.scans_used = used_sum / n;
      result.scans_total = total_sum / n;
      result.scaled_condition_mean = condition_sum / n;
      result.corner_error_mean_mm = corner_sum / n;
      result.rms_location_uncertainty_mm = uncertainty_sum / n;
    }
    if (calibrations.size() >= 2) {
      CalibrationPrecisionOptions corner;
      corner.corner = {SimulationOptions{}.width - 1, SimulationOptions{}.height - 1};
      const CalibrationPrecisionReport table4 = EvaluateCalibrationPrecision(calibrations, corner);
      result.calibration_precision = table4.summary;
      if (setup.phantom == Phantom::kCambridge && report.sample_report) {
        report.sample_tables.calibration_precision = table4;
        report.sample_tables.calibration_difference =
            EvaluateCalibrationDifference(calibrations, CalibrationDifferenceOptions{});
      }
    }
    result.reconstruction_precision = Summarize(precision);
    result.reconstruction_accuracy = Summarize(accuracy);
    report.phantoms.push_back(std::move(result));
  }
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace uscal
