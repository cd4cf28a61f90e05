#include "core/data/phantom.h"

#include <array>
#include <utility>

namespace uscal {
namespace {

constexpr std::array<std::pair<Phantom, const char*>, 7> kPhantomNames = {{
    {Phantom::kCrossWire, "cross-wire"},
    {Phantom::kThreeWire, "three-wire"},
    {Phantom::kWire, "wire"},
    {Phantom::kSingleWall, "single-wall"},
    {Phantom::kCambridge, "cambridge"},
    {Phantom::kPointer, "pointer"},
    {Phantom::kPivot, "pivot"},
}};

}  // namespace

const char* PhantomName(Phantom phantom) {
  for (const auto& [key, name] : kPhantomNames) {
    if (key == phantom) return name;
  }
  return "?";
}

std::optional<Phantom> ParsePhantom(const std::string& text) {
  for (const auto& [key, name] : kPhantomNames) {
    if (text == name) return key;
  }
  return std::nullopt;
}

std::string AllPhantomNames() {
  std::string joined;
  for (const auto& entry : kPhantomNames) {
    if (!joined.empty()) joined += "|";
    joined += entry.second;
  }
  return joined;
}

CalibrationMethod MethodOf(Phantom phantom) {
  switch (phantom) {
    case Phantom::kCrossWire: return CalibrationMethod::kPointTarget;
    case Phantom::kPointer:
    case Phantom::kPivot: return CalibrationMethod::kPointer;
    case Phantom::kThreeWire:
    case Phantom::kWire: return CalibrationMethod::kWirePhantom;
    case Phantom::kSingleWall:
    case Phantom::kCambridge: return CalibrationMethod::kPlane;
  }
  return CalibrationMethod::kPlane;
}

bool IsPlanePhantom(Phantom phantom) { return MethodOf(phantom) == CalibrationMethod::kPlane; }

bool NeedsDefinition(Phantom phantom) {
  return MethodOf(phantom) == CalibrationMethod::kWirePhantom;
}

std::optional<PhantomDefinition> DefaultDefinition(Phantom phantom) {
  if (phantom == Phantom::kThreeWire) return BuiltInThreeWirePhantom();
  return std::nullopt;
}

std::optional<PhantomDefinition> DefinitionFor(Phantom phantom,
                                               const std::optional<PhantomDefinition>& given) {
  if (!NeedsDefinition(phantom)) return std::nullopt;
  if (given) return given;
  return DefaultDefinition(phantom);
}

}  // namespace uscal
