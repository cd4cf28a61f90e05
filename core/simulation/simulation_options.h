#pragma once
// Settings of one simulated tracked freehand examination (docs/simulation.md): which phantom,
// which scanning protocol (Prager 1998, Table 2 and Fig. 4, 6, 8), tracker noise, latency,
// dropouts, the image and the probe. The CLI (`uscal simulate`) and the GUI fill this struct.
#include <cstdint>
#include <optional>
#include <string>

#include <vector>

#include "core/data/phantom.h"
#include "core/simulation/echo_model_options.h"
#include "core/simulation/heard_advice.h"

namespace uscal {

// The scripted operator protocols scan like a person at a live calibration: the first third
// of the scan translation only (or without tilt), then, as if following the advice, the
// paper's motion, its rotations faded in over a twentieth of the scan. The operators that
// follow advice start the same way and add each held rotation only when the live
// calibration's advice names it (core/simulation/advice_following_operator.h).
enum class ScanProtocol {
  kPaper,
  kMinimal,
  kTranslationOnly,
  kNoTilt,
  kOperatorTranslationFirst,
  kOperatorNoTiltFirst,
  kOperatorFollowsAdvice,        // translation only until advised
  kOperatorNoTiltFollowsAdvice,  // the beam vertical until advised
};
// True for the protocols whose operator replies to advice (SimulationOptions::operator_advice).
bool FollowsAdvice(ScanProtocol protocol);
enum class ProbeGeometry { kLinear, kCurvilinear };

// CLI names (cli.md): "paper", "minimal", "translation-only", "no-tilt",
// "operator-translation-first", "operator-no-tilt-first", "operator-follows-advice",
// "operator-no-tilt-follows-advice"; "linear",
// "curvilinear". Parse* return nullopt for any other text. The phantom's are core/data's.
const char* ProtocolName(ScanProtocol protocol);
const char* ProbeGeometryName(ProbeGeometry probe);
std::optional<ScanProtocol> ParseScanProtocol(const std::string& text);
std::optional<ProbeGeometry> ParseProbeGeometry(const std::string& text);
// "paper|minimal|..." for help texts and error messages.
std::string AllProtocolNames();

// Prager 1998, Table 2: ~53 (cross-wire), ~193 (three-wire), ~578 (single-wall), ~530
// (Cambridge) B-scans; a wire phantom from a definition as the three-wire one; 60 for the
// pointer; 40 poses for the pivot (Detmer 1994 used 33 to 41).
int DefaultFrameCount(Phantom phantom);

struct SimulationOptions {
  Phantom phantom = Phantom::kCambridge;
  int frames = 0;  // 0: DefaultFrameCount(phantom)
  uint64_t seed = 1;
  ScanProtocol protocol = ScanProtocol::kPaper;
  // Tracker noise, applied to every recorded pose (probe, phantom, stylus) independently.
  // Position: RMS length of the 3-D error vector of the sensor's origin (each axis gets
  // noise_position_mm / sqrt(3)). Rotation: RMS angle of the error rotation, about a random
  // axis through the sensor's origin. Defaults: the Polhemus FASTRAK specification used in
  // Prager 1998 (0.03 in = 0.76 mm RMS, rounded to 0.8; 0.15 degrees RMS).
  double noise_position_mm = 0.8;
  double noise_rotation_deg = 0.15;
  // Fraction of frames whose probe pose carries a gross error (10-30 mm and 2-8 degrees).
  double outlier_fraction = 0;
  // Video-tracker latency in seconds: the pose recorded with the image taken at time t is
  // the tracker's reading of the pose at t - latency_s.
  double latency_s = 0;
  // Fraction of frames whose ProbeToTracker (StylusToTracker for the pivot) is INVALID.
  double dropout_fraction = 0;
  double frame_rate_hz = 10;  // Prager 1998 recorded below its 25 frames/s for larger motions
  // Wires of kWire and kThreeWire (docs/formats.md 2.3).
  PhantomDefinition phantom_definition = BuiltInThreeWirePhantom();
  int width = 640, height = 480;  // pixels; sx = sy = depth_mm / height
  double depth_mm = 40;           // Prager 1998: a depth setting of 40 mm throughout
  ProbeGeometry probe = ProbeGeometry::kLinear;
  bool moving_phantom = false;  // the phantom carries a sensor: PhantomToTracker per frame
  bool render_images = true;    // false: poses and truth only (fast; for calibration tests)
  // Peak-to-peak range in degrees of each rotation about an image axis, in place of the
  // protocol's (Prager 1998, Table 2) when >= 0: tilt about the lateral axis (fanning the
  // plane forwards and backwards), rocking within the plane (about the elevational axis),
  // twist about the beam. The sweep behind the calibration's motion advice
  // (`uscal bench motion-range`, docs/calibration.md) narrows one at a time. With any of
  // them given, the plane turns by one rotation vector in the image's axes instead of by
  // composed angles, so that the three turns stay apart (core/simulation/scan_trajectory.cpp).
  // A scan seldom reaches both ends of a range, and the inclination cone of the protocol
  // still bounds the two tilts together. Not for the pivot (its stylus has its own motion).
  double tilt_range_deg = -1;
  double rock_range_deg = -1;
  double twist_range_deg = -1;
  // The largest inclination of the beam to the vertical in degrees (the cone that bounds the
  // two tilts together), in place of the protocol's when >= 0: the single wall's protocol
  // keeps within 19 degrees, where a smooth floor still echoes (Prager 1998, Table 2).
  double max_inclination_deg = -1;
  // The echo model (beam thickness, the wall's specular width).
  EchoModelOptions echo;
  // Peak-to-peak range of the target's depth as a fraction of the image depth, about the
  // middle of the protocol's depth range, in place of the protocol's when >= 0 (planes: the
  // line's depth; points: the target's). The live calibration's needs sweep narrows it
  // (`uscal bench needs`, docs/live-calibration.md).
  double depth_range_fraction = -1;
  // The advice the operator of a protocol that follows advice heard, in order (times in
  // scan seconds): with the seed it makes the scan again exactly. A live source fills it as
  // the run goes (devices/simulated_ultrasound.h); empty: nothing heard, the scan stays poor.
  std::vector<HeardAdvice> operator_advice;

  // The frame count actually simulated.
  int FrameCount() const { return frames > 0 ? frames : DefaultFrameCount(phantom); }
  bool IsValid(std::string* why) const;
};

}  // namespace uscal
