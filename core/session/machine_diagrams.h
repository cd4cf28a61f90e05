#pragma once
// The diagrams of the state machines in core, exported from the running tables by name
// (architecture.md, "State machines"): `uscal diagrams --out docs/state-machines` writes
// them, and a test compares them with the committed files so the pictures never drift.
#include <string>
#include <vector>

namespace uscal {

struct MachineDiagram {
  std::string name;   // file stem: "CalibrationSession", "PlaneWorkflow", ...
  std::string dot;    // Graphviz DOT
  std::string scxml;  // W3C SCXML
};

// The calibration session's machines (its shell's and one per workflow) and the batch job
// machine (every job of the session has that machine), and the live calibration's.
std::vector<MachineDiagram> SessionMachineDiagrams();

}  // namespace uscal
