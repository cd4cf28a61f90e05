// uscal bench motion-range: the sweep behind the calibration's motion advice (the ranges
// "needed" in core/calibration/identifiability.cpp; the table and the thresholds chosen from
// it are in docs/calibration.md). Simulated scans of each phantom under the paper protocol
// (Prager 1998, Table 2), with one rotation narrowed to a given peak-to-peak range
// (SimulationOptions::tilt_range_deg, ...), or two, or all three, localised as clicked points
// or detected lines and calibrated without the identifiability check, over several seeds.
// For each phantom, motion
// and range it prints, one figure a line (`<phantom>_<motion>_<range>_<figure>: value`):
//   measured_deg  the range the calibration measured about the narrowed image axes (the
//                 largest of them; mean over the seeds), which is what the advice compares
//                 with its threshold;
//   kappa         the median scaled condition number (Prager 1998, eq. 15);
//   over_100_pct, over_1000_pct  the calibrations above the warning and refusal thresholds;
//   corner_mm     the median distance of the image's far corner from the truth.
// Range "protocol" is the phantom's own range, the reference the others are compared with.
#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/calibration/calibrate.h"
#include "core/evaluation/localised_features.h"
#include "core/simulation/simulator.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

// One rotation about an image axis: the option that narrows it, and what the calibration
// measured about that axis.
struct AxisRotation {
  double SimulationOptions::*range;
  double MotionCoverage::*measured;
};

const AxisRotation kTilt{&SimulationOptions::tilt_range_deg,
                         &MotionCoverage::rotation_about_lateral_deg};
const AxisRotation kRock{&SimulationOptions::rock_range_deg,
                         &MotionCoverage::rotation_about_elevation_deg};
const AxisRotation kTwist{&SimulationOptions::twist_range_deg,
                          &MotionCoverage::rotation_about_beam_deg};

// What one sweep narrows: one rotation (the others keep the protocol's range), two (the probe
// turns about one axis only, and by the range about the other two), or all three.
struct SweptMotion {
  const char* name;
  std::vector<AxisRotation> narrowed;
};

const SweptMotion kMotions[] = {
    {"tilt", {kTilt}},
    {"rock", {kRock}},
    {"twist", {kTwist}},
    {"tilt_rock", {kTilt, kRock}},
    {"tilt_twist", {kTilt, kTwist}},
    {"rock_twist", {kRock, kTwist}},
    {"all", {kTilt, kRock, kTwist}},
};

struct RangeOutcome {
  std::vector<double> measured_deg, kappa, corner_mm;
  int failed = 0;  // calibrations that threw (too few features, no convergence)
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  return values[middle];
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

double PercentAbove(const std::vector<double>& values, double threshold) {
  const auto above = std::count_if(values.begin(), values.end(),
                                   [threshold](double v) { return v > threshold; });
  return values.empty() ? 0 : 100.0 * above / values.size();
}

// One calibration of one simulated scan; the identifiability check is off, so a degenerate
// motion gives its (large) condition number and its error instead of a refusal.
void CalibrateOne(const SimulationOptions& simulation, const SweptMotion& motion,
                  RangeOutcome* outcome) {
  const SimulatedScan scan = Simulate(simulation);
  std::mt19937_64 rng(simulation.seed + 1000);
  CalibrationData data;
  CalibrationOptions options;
  options.method = MethodOf(simulation.phantom);
  options.phantom_name = PhantomName(simulation.phantom);
  options.image_width = simulation.width;
  options.image_height = simulation.height;
  options.max_scaled_condition = options.warn_scaled_condition = 1e300;
  if (options.method == CalibrationMethod::kPlane) {
    data.planes = DetectedLines(scan, LocalisationNoise(), rng);
  } else {
    data.points = ClickedPoints(scan, LocalisationNoise(), rng);
    data.phantom = simulation.phantom_definition;
  }
  try {
    const CalibrationReport report = Calibrate(data, options);
    const Eigen::Vector2d corner(simulation.width - 1, simulation.height - 1);
    double measured = 0;
    for (const AxisRotation& axis : motion.narrowed) {
      measured = std::max(measured, report.coverage.*axis.measured);
    }
    outcome->measured_deg.push_back(measured);
    outcome->kappa.push_back(report.condition_numbers.scaled);
    outcome->corner_mm.push_back(
        (report.probe_from_image.PointInProbe(corner.x(), corner.y()) -
         scan.truth.probe_from_image.PointInProbe(corner.x(), corner.y()))
            .norm());
  } catch (const InputError&) {
    ++outcome->failed;
  }
}

int RunBenchMotionRange(int seeds, const std::vector<double>& ranges) {
  // Not the three-wire phantom: its wires lie along three axes, so its scan turns the probe
  // by about 90 degrees between wires whatever the range within each wire's part.
  const Phantom phantoms[] = {Phantom::kCrossWire, Phantom::kSingleWall, Phantom::kCambridge};
  for (Phantom phantom : phantoms) {
    std::string key_phantom = PhantomName(phantom);
    std::replace(key_phantom.begin(), key_phantom.end(), '-', '_');
    for (const SweptMotion& motion : kMotions) {
      std::vector<double> swept = ranges;
      swept.push_back(-1);  // the protocol's own range
      for (double range : swept) {
        RangeOutcome outcome;
        for (int seed = 1; seed <= seeds; ++seed) {
          SimulationOptions simulation;
          simulation.phantom = phantom;
          simulation.seed = static_cast<uint64_t>(seed);
          simulation.render_images = false;
          for (const AxisRotation& axis : motion.narrowed) simulation.*axis.range = range;
          CalibrateOne(simulation, motion, &outcome);
        }
        const std::string key = key_phantom + "_" + motion.name + "_" +
                                (range < 0 ? std::string("protocol")
                                           : std::to_string(static_cast<int>(range)));
        PrintFigure(key + "_measured_deg", Mean(outcome.measured_deg), "deg");
        PrintFigure(key + "_kappa", Median(outcome.kappa), "");
        PrintFigure(key + "_over_100_pct", PercentAbove(outcome.kappa, 100), "%");
        PrintFigure(key + "_over_1000_pct", PercentAbove(outcome.kappa, 1000), "%");
        PrintFigure(key + "_corner_mm", Median(outcome.corner_mm), "mm");
        if (outcome.failed > 0) PrintFigure(key + "_failed", outcome.failed, "");
      }
    }
  }
  return kExitOk;
}

}  // namespace

void AddBenchMotionRange(CLI::App& bench, int* exit_code) {
  auto seeds = std::make_shared<int>(10);
  auto ranges = std::make_shared<std::vector<double>>(
      std::vector<double>{0, 2, 5, 10, 15, 20, 30, 40, 60});
  CLI::App* cmd = bench.add_subcommand(
      "motion-range",
      "calibration error and condition against the range of each rotation (the motion advice)");
  cmd->add_option("--seeds", *seeds, "simulated scans per phantom, motion and range")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--ranges", *ranges, "peak-to-peak ranges to sweep, degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->callback([seeds, ranges, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunBenchMotionRange(*seeds, *ranges); });
  });
}

}  // namespace uscal::cli
