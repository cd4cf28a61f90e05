// A PLUS fCal user in uscal-studio (issue 17, item 6): the fCal 2.0 calibration recording
// opened with PLUS's device set is segmented on loading (off the GUI thread), every frame gets
// its nine labelled dots, marked automatic; one dot is dragged by the mouse (undoable,
// autosaved); the calibration runs PLUS's chain with the validation recording and PLUS's
// measure; the calibration is exported as IGSTK XML, as the device set with Image->Probe set
// and as a .tfm for 3D Slicer.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <cmath>
#include <filesystem>

#include "core/io/igstk_xml.h"
#include "core/io/plus_config.h"
#include "core/io/slicer_transform_file.h"
#include "core/session/session_file.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/annotation_workspace.h"
#include "ui/calibrate_panel.h"
#include "ui/data_source_widget.h"
#include "ui/elided_label.h"
#include "ui/export_panel.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;
using testing::WidgetPoint;

constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";
constexpr const char* kCalibration = "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha";
constexpr const char* kValidation = "fCal_Test_Validation_3NWires_fCal2.0.igs.mha";

bool Export(MainWindow& window, CalibrationFileFormat format, const std::string& path) {
  auto* choice = Find<QComboBox>(window, "exportFormat");
  const int index = choice->findData(static_cast<int>(format));
  if (index < 0) return false;
  choice->setCurrentIndex(index);
  return Find<ExportPanel>(window, "exportPanel")->ExportTo(QString::fromStdString(path));
}

TEST(PlusNWireTest, SegmentsOnLoadingThenACorrectedDotCalibratesValidatesAndExports) {
  USCAL_REQUIRE_SHARED_DATA(config, kConfig);
  const std::string dir = ::uscal::testing::TempDir("gui_plus_n_wire");
  const std::string session_path = dir + "/session.json";
  MainWindow window;
  window.resize(1600, 1000);
  CalibrationSessionComponent& session = window.controller()->session();
  session.SetAutosavePath(session_path);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  ASSERT_TRUE(Find<DataSourceWidget>(window, "dataSource")
                  ->SetPhantomDefinition(QString::fromStdString(config)))
      << session.last_error();
  EXPECT_FALSE(session.document().plus_configuration.empty());
  window.OpenSequence(QString::fromStdString(::uscal::testing::SharedDataPath(kCalibration)));
  ASSERT_TRUE(QTest::qWaitFor([&] { return session.document().wires_segmented; }, 120000))
      << session.last_error();
  ASSERT_EQ(session.state(), SessionState::kFeaturesReady);
  // At least PLUS's 184 of 190 frames, nine dots each, all automatic.
  const AnnotationProgress progress = session.points().Progress();
  EXPECT_GE(progress.annotated, 184) << progress.Text();
  EXPECT_EQ(progress.annotated + progress.skipped, 190) << progress.Text();
  EXPECT_EQ(progress.points, 9 * progress.annotated);
  const FrameAnnotation& automatic = session.document().annotations.at(0);
  ASSERT_EQ(automatic.points.size(), 9u);
  for (const AnnotatedPoint& dot : automatic.points) EXPECT_TRUE(dot.from_suggestion);
  EXPECT_EQ(session.points().SegmentationOf(0).rfind("ok", 0), 0u)
      << session.points().SegmentationOf(0);

  // Drag the first dot of frame 0 by 8 image pixels to the right.
  window.ShowTab(MainWindow::Tab::kFrames);
  auto* workspace = Find<AnnotationWorkspace>(window, "annotationWorkspace");
  workspace->SetCurrentFrame(0);
  EXPECT_TRUE(Find<QLabel>(window, "segmentationSummary")
                  ->text()
                  .startsWith("Automatic segmentation: 190 frames: "))
      << Find<QLabel>(window, "segmentationSummary")->text().toStdString();
  auto* frame_line = Find<ElidedLabel>(window, "annotationFrameLine");
  EXPECT_TRUE(frame_line->full_text().contains("9 automatic, 0 edited"))
      << frame_line->full_text().toStdString();
  auto* view = Find<AnnotationView>(window, "annotationView");
  const AnnotatedPoint before = automatic.points[0];
  const QPoint from = WidgetPoint(view, before.u, before.v);
  const QPoint to = WidgetPoint(view, before.u + 8, before.v);
  ASSERT_GT((to - from).manhattanLength(), 2) << "the view shows the image too small to drag";
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(view, (from + to) / 2);
  QTest::mouseMove(view, to);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, to);
  const AnnotatedPoint* moved = session.document().annotations.at(0).Find(before.label);
  ASSERT_NE(moved, nullptr);
  EXPECT_FALSE(moved->from_suggestion) << "edited: no longer automatic";
  const Eigen::Vector2d expected = view->WidgetToImage(to);
  EXPECT_NEAR(moved->u, expected.x(), 1e-9);
  EXPECT_NEAR(moved->v, expected.y(), 1e-9);
  EXPECT_NEAR(moved->u - before.u, 8, 1.5);  // widget pixels are whole
  EXPECT_EQ(session.document().annotations.at(0).points.size(), 9u) << "moved, not added";
  EXPECT_TRUE(frame_line->full_text().contains("8 automatic, 1 edited"))
      << frame_line->full_text().toStdString();
  // Undo puts the automatic dot back, redo the correction; the autosave has it.
  ASSERT_TRUE(session.points().RequestUndo());
  EXPECT_TRUE(session.document().annotations.at(0).Find(before.label)->from_suggestion);
  ASSERT_TRUE(session.points().RequestRedo());
  ASSERT_TRUE(QTest::qWaitFor([&] {
    try {
      const SessionDocument saved = ReadSessionFile(session_path);
      const AnnotatedPoint* dot = saved.annotations.at(0).Find(before.label);
      return saved.wires_segmented && dot != nullptr && !dot->from_suggestion &&
             dot->u == moved->u;
    } catch (const std::exception&) {
      return false;
    }
  }, 10000)) << "the correction is autosaved";

  // Calibrate with the validation recording: PLUS's chain and PLUS's measure.
  ASSERT_TRUE(Find<CalibratePanel>(window, "calibratePanel")
                  ->SetValidationRecording(QString::fromStdString(
                      ::uscal::testing::SharedDataPath(kValidation))))
      << session.last_error();
  auto* calibrate = Find<QPushButton>(window, "calibrateButton");
  ASSERT_TRUE(calibrate->isEnabled());
  QTest::mouseClick(calibrate, Qt::LeftButton);
  ASSERT_TRUE(WaitForState(window, SessionState::kCalibrated, 180000)) << session.last_error();
  const auto& n_wire = session.calibration().n_wire_report();
  ASSERT_TRUE(n_wire);
  ASSERT_TRUE(n_wire->validation);
  EXPECT_EQ(n_wire->validation->frames, 103);
  // PLUS's own calibration measures 0.54 mm on this recording.
  EXPECT_LT(n_wire->validation->mean_mm(), 0.6) << n_wire->FullReport();
  RecordProperty("validation_mean_mm", std::to_string(n_wire->validation->mean_mm()));

  // Export: IGSTK XML, the device set with Image->Probe set, a .tfm for 3D Slicer.
  const Eigen::Matrix4d probe_from_image = session.document().result->probe_from_image;
  ASSERT_TRUE(Export(window, CalibrationFileFormat::kIgstkXml, dir + "/cal.xml"));
  EXPECT_LT(::uscal::testing::MaxAbsDiff(ReadPrecomputedTransformXml(dir + "/cal.xml").affine,
                                         probe_from_image.topRows<3>()),
            1e-6);
  ASSERT_TRUE(Export(window, CalibrationFileFormat::kPlusConfiguration, dir + "/device_set.xml"))
      << session.last_error();
  const PlusConfiguration written = ReadPlusConfiguration(dir + "/device_set.xml");
  const PlusTransformElement* image_to_probe = written.FindTransform("Image", "Probe");
  ASSERT_NE(image_to_probe, nullptr);
  EXPECT_LT(::uscal::testing::MaxAbsDiff(image_to_probe->matrix, probe_from_image), 1e-6);
  EXPECT_NEAR(image_to_probe->error_mm, n_wire->validation->mean_mm(), 1e-6);
  EXPECT_EQ(written.phantom->wires.size(), 9u);
  ASSERT_TRUE(Export(window, CalibrationFileFormat::kItkTfm, dir + "/cal.tfm"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/cal.tfm"));
  EXPECT_EQ(session.state(), SessionState::kExported);
}

}  // namespace
}  // namespace uscal::ui
