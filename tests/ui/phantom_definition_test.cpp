// Step 1's "Phantom definition...": the wires of a recorded wire phantom given from a file
// (formats.md 2.3), shown and handed to the annotation's wire picker; not offered for plane
// phantoms or for a simulated scan, which has its own.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>

#include "core/io/phantom_json.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/demo_scans.h"
#include "core/simulation/simulator.h"
#include "tests/test_support.h"
#include "tests/ui/gui_test_support.h"
#include "ui/data_source_widget.h"
#include "ui/elided_label.h"
#include "ui/data_source_widget.h"

namespace uscal::ui {
namespace {

using testing::Find;
using testing::WaitForState;

TEST(PhantomDefinitionTest, ARecordedWirePhantomTakesItsDefinitionInStepOne) {
  const std::string dir = ::uscal::testing::TempDir("gui_phantom_definition");
  const SimulationOptions options = DemoOptions(Phantom::kWire);
  const std::string sequence = dir + "/wire.igs.mha", definition = dir + "/wire.json";
  WriteSequenceMetafile(Simulate(options).sequence, sequence);
  WritePhantomDefinition(options.phantom_definition, definition);

  MainWindow window;
  window.controller()->session().SetAutosavePath(dir + "/session.json");
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* button = Find<QPushButton>(window, "phantomDefinitionButton");
  auto* label = Find<ElidedLabel>(window, "phantomDefinitionLabel");
  auto* phantom = Find<QComboBox>(window, "phantomChoice");
  EXPECT_FALSE(button->isEnabled()) << "a plane phantom (the default) has no wires";
  EXPECT_EQ(label->full_text(), "only for wire phantoms");

  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  EXPECT_TRUE(button->isEnabled()) << "before the data, as the stylus tip";
  EXPECT_TRUE(label->full_text().startsWith("none yet")) << label->full_text().toStdString();
  window.OpenSequence(QString::fromStdString(sequence));
  ASSERT_TRUE(WaitForState(window, SessionState::kFramesLoaded))
      << window.controller()->session().last_error();
  EXPECT_TRUE(Find<QComboBox>(window, "annotationWire")->isHidden()) << "no wires known yet";

  ASSERT_TRUE(Find<DataSourceWidget>(window, "dataSource")->SetPhantomDefinition(QString::fromStdString(definition)));
  EXPECT_EQ(label->full_text(),
            QString("wire.json (%1 wires)").arg(options.phantom_definition.wires.size()));
  window.ShowTab(MainWindow::Tab::kFrames);
  auto* wires = Find<QComboBox>(window, "annotationWire");
  ASSERT_EQ(wires->count(), static_cast<int>(options.phantom_definition.wires.size()));
  EXPECT_EQ(wires->itemText(0).toStdString(), options.phantom_definition.wires[0].name);

  // A simulated scan brings its own phantom.
  window.LoadSimulatedScan();
  const CalibrationSessionComponent& session = window.controller()->session();
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return session.state() == SessionState::kFramesLoaded &&
           session.document().source.kind == DataSourceKind::kSimulated;
  }, 60000)) << session.last_error();
  EXPECT_FALSE(button->isEnabled());
  EXPECT_EQ(label->full_text(), "the simulated scan's own");
}

}  // namespace
}  // namespace uscal::ui
