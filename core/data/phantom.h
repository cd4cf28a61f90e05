#pragma once
// The phantom a scan shows, simulated or recorded: its name, the calibration equations it
// gives, and the wire geometry it needs (docs/formats-conventions.md, "Phantom definition").
// Shared by the simulator, the session, the CLI and the studio, so the rules live once.
#include <optional>
#include <string>

#include "core/data/phantom_definition.h"

namespace uscal {

// The equation families (calibration_model.h): cross-wire -> point target; pointer and
// pivot -> pointer; three-wire and wire -> wire phantom; single-wall and cambridge -> plane.
enum class CalibrationMethod { kPointTarget, kPointer, kWirePhantom, kPlane };

enum class Phantom { kCrossWire, kThreeWire, kWire, kSingleWall, kCambridge, kPointer, kPivot };

// CLI names (cli.md): "cross-wire", "three-wire", "wire", "single-wall", "cambridge",
// "pointer", "pivot". ParsePhantom returns nullopt for any other text.
const char* PhantomName(Phantom phantom);
std::optional<Phantom> ParsePhantom(const std::string& text);
// "cross-wire|three-wire|..." for help texts and error messages.
std::string AllPhantomNames();

CalibrationMethod MethodOf(Phantom phantom);
// Plane phantoms' features are lines the detector finds; every other phantom's are points
// clicked by hand (annotated).
bool IsPlanePhantom(Phantom phantom);
// Wire phantoms need the geometry of their wires (a definition).
bool NeedsDefinition(Phantom phantom);
// The definition a phantom has without a file: the three-wire phantom's built-in one
// (Prager et al. 1998, Fig. 3b); nullopt for every other phantom.
std::optional<PhantomDefinition> DefaultDefinition(Phantom phantom);
// The wires a calibration of `phantom` uses: `given` (a file's), else the default; nullopt
// for a phantom without wires, or a wire phantom with neither.
std::optional<PhantomDefinition> DefinitionFor(Phantom phantom,
                                               const std::optional<PhantomDefinition>& given);

}  // namespace uscal
