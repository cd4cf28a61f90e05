// uscal bench calibrate: time per calibration solve (closed form + Levenberg-Marquardt, the
// default pipeline) against the number of frames, for each method, on simulated scans
// (core/simulation, no images). One figure a line: `<method>_<frames>_us: T us`, plus the
// two targets of issue 4: crosswire_54_us (Prager et al. 1998's ~53 B-scans) and plane_1000_ms.
#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/calibration/calibrate.h"
#include "core/evaluation/localised_features.h"
#include "core/simulation/simulator.h"

namespace uscal::cli {
namespace {

struct BenchMethod {
  std::string key;  // key prefix
  Phantom phantom;
  CalibrationMethod method;
};

CalibrationData DataFor(const BenchMethod& m, int frames) {
  SimulationOptions simulation;
  simulation.phantom = m.phantom;
  simulation.frames = frames;
  simulation.seed = 1;
  simulation.render_images = false;
  const SimulatedScan scan = Simulate(simulation);
  std::mt19937_64 rng(2);
  CalibrationData data;
  data.phantom = simulation.phantom_definition;
  if (m.method == CalibrationMethod::kPlane) {
    data.planes = DetectedLines(scan, LocalisationNoise(), rng);
    return data;
  }
  data.points = ClickedPoints(scan, LocalisationNoise(), rng);
  if (m.method == CalibrationMethod::kPointer) {
    for (TrackedPoint& p : data.points) {
      const std::optional<Eigen::Matrix4d> stylus = scan.sequence.frames[p.frame].Pose(kTrackerFromStylus);
      p.tip_in_tracker = stylus ? std::optional<Eigen::Vector3d>(stylus->topLeftCorner<3, 3>() * scan.truth.tip_in_stylus +
                                                                 stylus->topRightCorner<3, 1>())
                                : std::nullopt;
    }
    data.points.erase(std::remove_if(data.points.begin(), data.points.end(),
                                     [](const TrackedPoint& p) { return !p.tip_in_tracker; }),
                      data.points.end());
  }
  return data;
}

// Median wall time of one Calibrate() call, in microseconds; enough repetitions for ~0.2 s.
double MicrosecondsPerSolve(const CalibrationData& data, const CalibrationOptions& options) {
  std::vector<double> times;
  double total = 0;
  while (times.size() < 3 || (total < 2e5 && times.size() < 1000)) {
    const auto start = std::chrono::steady_clock::now();
    const CalibrationReport report = Calibrate(data, options);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    times.push_back(us);
    total += us;
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

int RunBenchCalibrate(int max_frames) {
  const std::vector<BenchMethod> methods = {
      {"crosswire", Phantom::kCrossWire, CalibrationMethod::kPointTarget},
      {"pointer", Phantom::kPointer, CalibrationMethod::kPointer},
      {"threewire", Phantom::kThreeWire, CalibrationMethod::kWirePhantom},
      {"plane", Phantom::kCambridge, CalibrationMethod::kPlane}};
  for (const BenchMethod& m : methods) {
    CalibrationOptions options;
    options.method = m.method;
    std::vector<int> counts = {50, 100, 200, 500, 1000, 2000, 5000, 10000};
    if (m.method == CalibrationMethod::kPointTarget) counts.insert(counts.begin(), 54);
    for (int frames : counts) {
      if (frames > max_frames) break;
      const double us = MicrosecondsPerSolve(DataFor(m, frames), options);
      PrintFigure(m.key + "_" + std::to_string(frames) + "_us", us, "us");
      if (m.method == CalibrationMethod::kPlane && frames == 1000) PrintFigure("plane_1000_ms", us / 1000, "ms");
    }
  }
  return kExitOk;
}

}  // namespace

void AddBenchCalibrate(CLI::App& bench, int* exit_code) {
  auto max_frames = std::make_shared<int>(10000);
  CLI::App* cmd = bench.add_subcommand("calibrate", "time per calibration solve against the number of frames");
  cmd->add_option("--max-frames", *max_frames, "largest frame count to time")->capture_default_str();
  cmd->callback([max_frames, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunBenchCalibrate(*max_frames); });
  });
}

}  // namespace uscal::cli
