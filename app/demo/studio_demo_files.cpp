#include "app/demo/studio_demo_files.h"

#include <random>

#include "core/calibration/calibrate.h"
#include "core/evaluation/localised_features.h"
#include "core/evaluation/point_views.h"
#include "core/io/igstk_xml.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/random_streams.h"
#include "core/util/atomic_file.h"

namespace uscal {

namespace {

// Where Prager 1998's evaluation scans put the cross (prager_reproduction.cpp does the same).
const Eigen::Vector3d kCrossInTracker(0, 0, -20);

SimulationOptions CrossWireScan(uint64_t seed) {
  SimulationOptions options;
  options.phantom = Phantom::kCrossWire;
  options.seed = seed;
  options.render_images = false;  // the clicks come from the truth (localised_features.h)
  return options;
}

std::string DistancesCsvText() {
  std::string text = "label_a,label_b,distance_mm\n";
  for (const LabelPair& pair : EightPinDistances()) text += pair.a + "," + pair.b + ",100\n";
  return text;
}

}  // namespace

EvaluationDemoFiles WriteEvaluationDemoFiles(const std::string& folder, uint64_t seed,
                                             int calibrations) {
  EvaluationDemoFiles files;
  files.cross_in_tracker = kCrossInTracker;
  for (int i = 0; i < calibrations; ++i) {
    const SimulatedScan scan = Simulate(CrossWireScan(MixSeed(seed) + static_cast<uint64_t>(i)));
    std::mt19937_64 clicks =
        MakeStream(seed, RandomStream::kTrackerNoise, static_cast<uint64_t>(i));
    CalibrationOptions options;
    options.image_width = scan.truth.width;
    options.image_height = scan.truth.height;
    const CalibrationReport report =
        CalibratePointTarget(ClickedPoints(scan, LocalisationNoise{}, clicks), options);
    files.true_probe_from_image = scan.truth.probe_from_image;
    const std::string path = folder + "/calibration_" + std::to_string(i + 1) + ".xml";
    WriteCalibrationXml(report.probe_from_image, report.rms_mm,
                        "simulated cross-wire calibration " + std::to_string(i + 1), path);
    files.calibrations.push_back(path);
  }
  std::mt19937_64 views = MakeStream(seed, RandomStream::kMotion, 1000);
  PointViewOptions cross;  // Fig. 9: 49 views
  files.cross_views = folder + "/cross_views.csv";
  WritePointsCsv(SimulatePointViews({{"cross", kCrossInTracker}}, files.true_probe_from_image,
                                    cross, views),
                 files.cross_views);
  PointViewOptions pins;  // Fig. 11: 8 views of each pin
  pins.views_per_point = 8;
  pins.max_inclination_deg = 31;
  pins.max_twist_deg = 83;
  files.pin_views = folder + "/pin_views.csv";
  WritePointsCsv(SimulatePointViews(EightPinPhantom(kCrossInTracker), files.true_probe_from_image,
                                    pins, views),
                 files.pin_views);
  files.distances = folder + "/pin_distances.csv";
  WriteFileAtomically(files.distances, DistancesCsvText());
  return files;
}

SimulationTruth WritePivotDemoSequence(const std::string& path, uint64_t seed) {
  SimulationOptions options;
  options.phantom = Phantom::kPivot;
  options.seed = seed;
  const SimulatedScan scan = Simulate(options);
  WriteSequenceMetafile(scan.sequence, path);
  return scan.truth;
}

}  // namespace uscal
