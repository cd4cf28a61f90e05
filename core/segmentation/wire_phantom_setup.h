#pragma once
// What the wire segmentation needs from the user's files: the phantom, the segmentation
// parameters and, when known, the phantom's pose in its reference sensor. A PLUS device-set
// configuration gives all three (<PhantomDefinition>, <Segmentation>, the Phantom->Reference
// <Transform>); a phantom definition JSON gives the phantom, with PLUS's default parameters.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/data/phantom_definition.h"
#include "core/io/plus_config.h"

namespace uscal {

struct WirePhantomSetup {
  PhantomDefinition phantom;
  PlusSegmentationParameters parameters;
  std::optional<Eigen::Matrix4d> reference_from_phantom;
  bool from_plus_configuration = false;
};

// Throws InputError as the readers do, and when the phantom has no N patterns.
WirePhantomSetup LoadWirePhantomSetup(const std::string& path);

}  // namespace uscal
