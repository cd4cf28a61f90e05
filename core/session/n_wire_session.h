#pragma once
// What the calibration session does for an N-wire ("Multi-N") phantom recorded by a PLUS
// user (docs/plus-workflow.md, "In uscal-studio"): the definition may come from the PLUS
// device set as well as from our JSON, the recording is segmented automatically with the
// device set's parameters, and the phantom's pose on every frame is the tracked reference's
// with the device set's Phantom->Reference, as `uscal calibrate --plus-config` does.
#include <optional>
#include <string>

#include "core/segmentation/wire_phantom_setup.h"
#include "core/session/session_document.h"

namespace uscal {

// A phantom definition file: our JSON (formats.md 2.3) or a PLUS device set, whose text is
// kept (SessionDocument::plus_configuration; empty for a JSON).
struct SessionPhantomDefinition {
  PhantomDefinition definition;
  std::string plus_configuration;
};
// Throws InputError as the readers do.
SessionPhantomDefinition ReadSessionPhantomDefinition(const std::string& path);

// The automatic segmentation's setup for the document: its wire phantom's definition with N
// patterns, the device set's <Segmentation> (PLUS's defaults for a JSON) and Phantom->Reference.
// nullopt for other phantoms, a definition without N patterns, or simulated data (whose dots
// are clicked, as before).
std::optional<WirePhantomSetup> SessionWireSetup(const SessionDocument& document);

// The device set's Phantom->Reference (nullopt without a device set or without the transform).
std::optional<Eigen::Matrix4d> SessionReferenceFromPhantom(const SessionDocument& document);

}  // namespace uscal
