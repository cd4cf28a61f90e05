#include "core/session/session_document.h"

#include <algorithm>

namespace uscal {

std::string DataSource::Description() const {
  if (kind == DataSourceKind::kSequenceFile) return sequence_path;
  return std::string("simulated ") + PhantomName(simulation.phantom) + " scan, seed " +
         std::to_string(simulation.seed) + ", " + std::to_string(simulation.FrameCount()) +
         " frames";
}

bool SessionDocument::FrameAccepted(const LineRecord& record) const {
  const auto it = accepted_by_hand.find(record.frame);
  return it != accepted_by_hand.end() ? it->second : record.accepted;
}

int SessionDocument::AcceptedFrameCount() const {
  return static_cast<int>(std::count_if(lines.begin(), lines.end(), [this](const LineRecord& r) {
    return FrameAccepted(r);
  }));
}

LineRecords SessionDocument::EffectiveLines() const {
  LineRecords effective = lines;
  for (LineRecord& record : effective) record.accepted = FrameAccepted(record);
  return effective;
}

std::optional<PhantomDefinition> SessionWirePhantom(const SessionDocument& document,
                                                    Phantom phantom) {
  if (!NeedsDefinition(phantom)) return std::nullopt;
  if (document.source.kind == DataSourceKind::kSimulated) {
    return document.source.simulation.phantom_definition;
  }
  return DefinitionFor(phantom, document.phantom_definition);
}

WireSource WireSourceOf(const SessionDocument& document, Phantom phantom, bool simulated_data) {
  if (!NeedsDefinition(phantom)) return WireSource::kNoWires;
  if (simulated_data) return WireSource::kSimulation;
  if (document.phantom_definition) return WireSource::kFile;
  if (DefaultDefinition(phantom)) return WireSource::kDefault;
  return WireSource::kMissing;
}

}  // namespace uscal
