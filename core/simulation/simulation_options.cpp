#include "core/simulation/simulation_options.h"

#include <array>
#include <cmath>
#include <utility>

namespace uscal {
namespace {

constexpr std::array<std::pair<ScanProtocol, const char*>, 8> kProtocolNames = {{
    {ScanProtocol::kPaper, "paper"},
    {ScanProtocol::kMinimal, "minimal"},
    {ScanProtocol::kTranslationOnly, "translation-only"},
    {ScanProtocol::kNoTilt, "no-tilt"},
    {ScanProtocol::kOperatorTranslationFirst, "operator-translation-first"},
    {ScanProtocol::kOperatorNoTiltFirst, "operator-no-tilt-first"},
    {ScanProtocol::kOperatorFollowsAdvice, "operator-follows-advice"},
    {ScanProtocol::kOperatorNoTiltFollowsAdvice, "operator-no-tilt-follows-advice"},
}};
constexpr std::array<std::pair<ProbeGeometry, const char*>, 2> kProbeNames = {{
    {ProbeGeometry::kLinear, "linear"},
    {ProbeGeometry::kCurvilinear, "curvilinear"},
}};

template <typename Enum, size_t N>
const char* NameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
  for (const auto& [key, name] : table) {
    if (key == value) return name;
  }
  return "?";
}

template <typename Enum, size_t N>
std::optional<Enum> Parse(const std::array<std::pair<Enum, const char*>, N>& table,
                          const std::string& text) {
  for (const auto& [key, name] : table) {
    if (text == name) return key;
  }
  return std::nullopt;
}

template <typename Enum, size_t N>
std::string JoinNames(const std::array<std::pair<Enum, const char*>, N>& table) {
  std::string joined;
  for (const auto& entry : table) {
    if (!joined.empty()) joined += "|";
    joined += entry.second;
  }
  return joined;
}

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

bool InRange(double value, double low, double high) {
  return std::isfinite(value) && value >= low && value <= high;
}

// Rendering keeps every frame in memory (one block, as a sequence file holds them).
constexpr double kMaxImageBytes = 4.0e9;
constexpr int kMaxFrames = 1000000;

}  // namespace

const char* ProtocolName(ScanProtocol protocol) { return NameOf(kProtocolNames, protocol); }
const char* ProbeGeometryName(ProbeGeometry probe) { return NameOf(kProbeNames, probe); }

std::optional<ScanProtocol> ParseScanProtocol(const std::string& text) {
  return Parse(kProtocolNames, text);
}
std::optional<ProbeGeometry> ParseProbeGeometry(const std::string& text) {
  return Parse(kProbeNames, text);
}
std::string AllProtocolNames() { return JoinNames(kProtocolNames); }

bool FollowsAdvice(ScanProtocol protocol) {
  return protocol == ScanProtocol::kOperatorFollowsAdvice ||
         protocol == ScanProtocol::kOperatorNoTiltFollowsAdvice;
}

int DefaultFrameCount(Phantom phantom) {
  switch (phantom) {
    case Phantom::kCrossWire: return 53;
    case Phantom::kThreeWire: return 193;
    case Phantom::kWire: return 193;
    case Phantom::kSingleWall: return 578;
    case Phantom::kCambridge: return 530;
    case Phantom::kPointer: return 60;
    case Phantom::kPivot: return 40;
  }
  return 0;
}

bool SimulationOptions::IsValid(std::string* why) const {
  if (frames < 0 || frames > kMaxFrames) {
    return Fail(why, "frames must be 0 (the protocol's default) to " + std::to_string(kMaxFrames));
  }
  if (!InRange(noise_position_mm, 0, 50)) return Fail(why, "noise-pos must be 0 to 50 mm");
  if (!InRange(noise_rotation_deg, 0, 20)) return Fail(why, "noise-rot must be 0 to 20 degrees");
  if (!InRange(outlier_fraction, 0, 1)) return Fail(why, "outliers must be a fraction 0 to 1");
  if (!InRange(dropout_fraction, 0, 0.99)) return Fail(why, "dropouts must be a fraction 0 to 0.99");
  if (!InRange(latency_s, -1, 1)) return Fail(why, "latency must be -1 to 1 s");
  if (!InRange(frame_rate_hz, 0.1, 1000)) return Fail(why, "frame rate must be 0.1 to 1000 Hz");
  if (width < 32 || width > 8192 || height < 32 || height > 8192) {
    return Fail(why, "width and height must be 32 to 8192 pixels");
  }
  if (!InRange(depth_mm, 10, 300)) return Fail(why, "depth must be 10 to 300 mm");
  for (const auto& [name, range] : {std::pair<const char*, double>{"tilt", tilt_range_deg},
                                    {"rock", rock_range_deg},
                                    {"twist", twist_range_deg}}) {
    if (range != -1 && !InRange(range, 0, 180)) {
      return Fail(why, std::string(name) +
                           "-range must be 0 to 180 degrees (or -1: the protocol's)");
    }
    if (range != -1 && phantom == Phantom::kPivot) {
      return Fail(why, std::string("--") + name + "-range does not apply to --phantom pivot");
    }
  }
  if (max_inclination_deg != -1 && !InRange(max_inclination_deg, 0, 89)) {
    return Fail(why, "max-inclination must be 0 to 89 degrees (or -1: the protocol's)");
  }
  if (!InRange(echo.beam_thickness_mm, 0.01, 20)) {
    return Fail(why, "beam-thickness must be 0.01 to 20 mm");
  }
  if (!InRange(echo.specular_width_deg, 1, 90)) {
    return Fail(why, "specular-width must be 1 to 90 degrees");
  }
  if (depth_range_fraction != -1 && !InRange(depth_range_fraction, 0, 1)) {
    return Fail(why, "depth-range must be 0 to 100 % (or -1: the protocol's)");
  }
  if (depth_range_fraction != -1 && phantom == Phantom::kPivot) {
    return Fail(why, "--depth-range does not apply to --phantom pivot");
  }
  if (!operator_advice.empty() && !FollowsAdvice(protocol)) {
    return Fail(why, "advice was given to a protocol that does not follow it");
  }
  for (size_t i = 0; i < operator_advice.size(); ++i) {
    const double t = operator_advice[i].time_s;
    if (!std::isfinite(t) || t < 0 || (i > 0 && t < operator_advice[i - 1].time_s)) {
      return Fail(why, "the operator's advice times must be finite, >= 0 and in order");
    }
  }
  if (FollowsAdvice(protocol) && phantom != Phantom::kSingleWall &&
      phantom != Phantom::kCambridge) {
    return Fail(why, std::string("--protocol ") + ProtocolName(protocol) +
                         " follows the live calibration's advice: single-wall or cambridge");
  }
  if (render_images && phantom != Phantom::kPivot &&
      static_cast<double>(width) * height * FrameCount() > kMaxImageBytes) {
    return Fail(why, "width x height x frames exceeds 4 GB of images; use fewer frames");
  }
  if (moving_phantom &&
      (phantom == Phantom::kPointer || phantom == Phantom::kPivot)) {
    return Fail(why, std::string("--moving-phantom does not apply to --phantom ") +
                         PhantomName(phantom));
  }
  if (phantom == Phantom::kWire || phantom == Phantom::kThreeWire) {
    if (phantom_definition.wires.empty()) return Fail(why, "the phantom definition has no wires");
    for (const Wire& wire : phantom_definition.wires) {
      if (!wire.from.allFinite() || !wire.to.allFinite() || (wire.to - wire.from).norm() < 1) {
        return Fail(why, "wire '" + wire.name + "' of the phantom definition is shorter than 1 mm");
      }
    }
  }
  return true;
}

}  // namespace uscal
