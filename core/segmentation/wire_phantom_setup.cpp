#include "core/segmentation/wire_phantom_setup.h"

#include "core/io/phantom_json.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

WirePhantomSetup LoadWirePhantomSetup(const std::string& path) {
  const std::string text = ReadTextFile(path);  // a JSON definition or a PLUS device set
  WirePhantomSetup setup;
  if (LooksLikePlusConfiguration(text)) {
    const PlusConfiguration config = ParsePlusConfiguration(text, path);
    if (!config.phantom)
      ThrowInputError(path, 0, "<PlusConfiguration>: has no <PhantomDefinition>");
    setup.phantom = *config.phantom;
    if (config.segmentation) setup.parameters = *config.segmentation;
    setup.reference_from_phantom = config.ReferenceFromPhantom();
    setup.from_plus_configuration = true;
  } else {
    setup.phantom = ParsePhantomDefinition(text, path);
  }
  if (setup.phantom.patterns.empty()) {
    ThrowInputError(path, 0,
                    "phantom '" + setup.phantom.name +
                        "' has no N patterns (\"patterns\": [[3 wire names], ...]): automatic wire "
                        "segmentation needs N-wire patterns");
  }
  return setup;
}

}  // namespace uscal
