#include "core/session/n_wire_session.h"

#include "core/io/phantom_json.h"
#include "core/io/plus_config.h"
#include "core/util/atomic_file.h"

namespace uscal {

SessionPhantomDefinition ReadSessionPhantomDefinition(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  SessionPhantomDefinition read;
  if (LooksLikePlusConfiguration(text)) {
    read.definition = ReadPlusPhantomDefinition(text, path);
    read.plus_configuration = text;
  } else {
    read.definition = ParsePhantomDefinition(text, path);
  }
  return read;
}

std::optional<WirePhantomSetup> SessionWireSetup(const SessionDocument& document) {
  if (document.source.kind != DataSourceKind::kSequenceFile) return std::nullopt;
  const std::optional<PhantomDefinition> phantom = SessionWirePhantom(document, document.phantom);
  if (document.phantom != Phantom::kWire || !phantom || phantom->patterns.empty()) {
    return std::nullopt;
  }
  WirePhantomSetup setup;
  setup.phantom = *phantom;
  if (!document.plus_configuration.empty()) {
    const PlusConfiguration config = ParsePlusConfiguration(
        document.plus_configuration, document.phantom_definition_path);
    if (config.segmentation) setup.parameters = *config.segmentation;
    setup.reference_from_phantom = config.ReferenceFromPhantom();
    setup.from_plus_configuration = true;
  }
  return setup;
}

std::optional<Eigen::Matrix4d> SessionReferenceFromPhantom(const SessionDocument& document) {
  if (document.plus_configuration.empty()) return std::nullopt;
  return ParsePlusConfiguration(document.plus_configuration, document.phantom_definition_path)
      .ReferenceFromPhantom();
}

}  // namespace uscal
