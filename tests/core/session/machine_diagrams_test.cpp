#include "core/session/machine_diagrams.h"

#include <gtest/gtest.h>

#include "core/util/atomic_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// The committed pictures are the running tables: regenerate them with
//   uscal diagrams --out docs/state-machines
// (and render them with `dot -Tsvg`) when a machine changes.
TEST(MachineDiagramsTest, CommittedDiagramsMatchTheRunningTables) {
  const std::string folder = std::string(USCAL_SOURCE_DIR) + "/docs/state-machines/";
  for (const MachineDiagram& diagram : SessionMachineDiagrams()) {
    EXPECT_EQ(ReadWholeFile(folder + diagram.name + ".dot"), diagram.dot)
        << diagram.name << ".dot is stale: run `uscal diagrams --out docs/state-machines`";
    EXPECT_EQ(ReadWholeFile(folder + diagram.name + ".scxml"), diagram.scxml)
        << diagram.name << ".scxml is stale: run `uscal diagrams --out docs/state-machines`";
  }
}

TEST(MachineDiagramsTest, EveryMachineIsExportedByName) {
  std::vector<std::string> names;
  for (const MachineDiagram& diagram : SessionMachineDiagrams()) {
    names.push_back(diagram.name);
    EXPECT_NE(diagram.dot.find("digraph \"" + diagram.name + "\""), std::string::npos);
    EXPECT_NE(diagram.scxml.find("name=\"" + diagram.name + "\""), std::string::npos);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"CalibrationSession", "PlaneWorkflow",
                                             "PointTargetWorkflow", "BatchJob", "LiveCalibration"}));
}

}  // namespace
}  // namespace uscal
