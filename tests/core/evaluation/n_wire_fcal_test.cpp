// The fCal 2.0 pair of PLUS's test data, end to end: uscal's own segmentation of the
// calibration recording, the method chosen by cross-validation within it, the calibration
// measured with PLUS's measure on PLUS's validation dots (from PLUS's results file, which
// plays no other part) against PLUS's own 0.5399 mm.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/evaluation/n_wire_workflow.h"
#include "core/io/igstk_xml.h"
#include "core/io/plus_calibration_results.h"
#include "core/io/plus_config.h"
#include "core/segmentation/wire_recording_segmentation.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";
constexpr const char* kCalibration = "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha";
constexpr const char* kValidation = "fCal_Test_Validation_3NWires_fCal2.0.igs.mha";
constexpr const char* kResults = "FreehandCalibration3NWires_fCal2.0.results.xml";

TEST(NWireFcalTest, OwnSegmentationCalibratesBelowPlusValidationErrorOnPlusValidationDots) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const WirePhantomSetup setup = LoadWirePhantomSetup(config);
  ASSERT_TRUE(setup.reference_from_phantom);
  const SegmentedRecording recording = SegmentWireRecording(
      testing::SharedDataPath(kCalibration), setup, WireSegmentationJobOptions{}, nullptr);
  const TrackedPoints dots = recording.report.ToTrackedPoints(setup.reference_from_phantom);
  const PlusCalibrationResults plus = ReadPlusCalibrationResults(testing::SharedDataPath(kResults));
  const TrackedPoints plus_validation =
      PlusResultsPoints(plus.validation_frames, setup.reference_from_phantom);

  NWireWorkflowOptions options;
  options.base.calibration.image_width = recording.width;
  options.base.calibration.image_height = recording.height;
  const NWireWorkflowReport report =
      RunNWireWorkflow(dots, &plus_validation, setup.phantom, options);
  ASSERT_TRUE(report.selection);
  ASSERT_TRUE(report.validation);
  EXPECT_EQ(report.validation->frames, 103);
  EXPECT_LT(report.validation->mean_mm(), plus.validation_mean_mm) << report.FullReport();
  RecordProperty("validation_mean_mm", std::to_string(report.validation->mean_mm()));
}

// uscal calibrate --plus-config: two recordings in, a calibration and a device set out; the
// device set's Image->Probe is the calibration written, its Error the validation mean.
TEST(NWireFcalTest, CalibrateCommandRunsTheWholeChain) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = testing::TempDir("NWireFcalCli");
  const testing::CliRun run =
      testing::RunUscal(dir, "calibrate --plus-config " + config + " --sequence " +
                                 testing::SharedDataPath(kCalibration) + " --validation " +
                                 testing::SharedDataPath(kValidation) + " --out " + dir +
                                 "/cal.xml --plus-config-out " + dir + "/calibrated.xml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("on the validation recording"), std::string::npos) << run.out;
  const PrecomputedTransform xml = ReadPrecomputedTransformXml(dir + "/cal.xml");
  const PlusConfiguration written = ReadPlusConfiguration(dir + "/calibrated.xml");
  const PlusTransformElement* image_to_probe = written.FindTransform("Image", "Probe");
  ASSERT_NE(image_to_probe, nullptr);
  EXPECT_LT((image_to_probe->matrix.topRows<3>() - xml.affine).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(image_to_probe->error_mm, 0);
  EXPECT_LT(image_to_probe->error_mm, 1.5);
  EXPECT_FALSE(image_to_probe->date.empty());
  // Everything else of the device set is kept.
  const PlusConfiguration original = ReadPlusConfiguration(config);
  EXPECT_EQ(written.transforms.size(), original.transforms.size() + 1);
  EXPECT_EQ(written.phantom->wires.size(), original.phantom->wires.size());
}

}  // namespace
}  // namespace uscal
