// `uscal diagrams --out DIR`: writes the DOT and SCXML of every component state machine
// (docs/state-machines/ in the repository; docs/gui.md and docs/devices.md link them): the
// calibration session's (core) and the acquisition component's (devices).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/standard_output.h"
#include "core/session/machine_diagrams.h"
#include "core/util/atomic_file.h"
#include "devices/acquisition_component.h"

namespace uscal::cli {

void AddDiagramsCommand(CLI::App& app, int* exit_code) {
  auto* command = app.add_subcommand(
      "diagrams", "Write the DOT and SCXML diagrams of the component state machines");
  auto out = std::make_shared<std::string>();
  command->add_option("--out", *out, "Folder for NAME.dot and NAME.scxml")->required();
  command->callback([out, exit_code] {
    *exit_code = RunReportingErrors([&] {
      RefuseStandardOutput("--out", *out, "a folder of diagrams", "a folder");
      std::vector<MachineDiagram> diagrams = SessionMachineDiagrams();
      diagrams.push_back({"acquisition", AcquisitionComponent::DiagramDot(),
                          AcquisitionComponent::DiagramScxml()});
      for (const MachineDiagram& diagram : diagrams) {
        WriteFileAtomically(*out + "/" + diagram.name + ".dot", diagram.dot);
        WriteFileAtomically(*out + "/" + diagram.name + ".scxml", diagram.scxml);
        std::cout << diagram.name << ": " << *out << "/" << diagram.name << ".dot, .scxml\n";
      }
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
