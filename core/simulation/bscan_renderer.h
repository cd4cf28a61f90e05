#pragma once
// B-mode image formation for the simulated phantoms (docs/simulation.md, "Image model").
//
// Echoes are drawn into an echo map in pixels, then blurred laterally by the beam's width,
// modulated by speckle, attenuated with depth, log-compressed to 8 bits and masked to the
// scan region. An echo is causal: nothing returns before the pulse front meets the
// reflector, then the envelope rises over the pulse's rise length and trails away from the
// probe. It is sampled at the pixel centres, as a scanner samples its envelope-detected
// signal, so no pre-echo is made before the reflector and a level reflector's leading edge
// (what the line detector of Prager 1998's Appendix finds) is its true position. Only finite
// beam widths move the leading edge toward the probe, as they do in a real scan: the
// lateral width on a line tilted in the image, the elevational thickness on a wall seen
// obliquely (Prager 1998, Fig. 5: the beam's edge nearest the wall echoes first).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/simulation/echo_model_options.h"
#include "core/simulation/phantom_model.h"
#include "core/simulation/probe_model.h"

namespace uscal {

// What one frame sees: the plane's pose at the moment of the image, and the pointer's shaft
// (tip to handle) when there is one.
struct FrameScene {
  Eigen::Matrix4d plane_from_phantom = Eigen::Matrix4d::Identity();
  std::optional<Wire> stylus_shaft;
};

class BScanRenderer {
 public:
  BScanRenderer(const ProbeModel& probe, const PhantomModel& phantom, uint64_t seed,
                const EchoModelOptions& echo = EchoModelOptions());

  // Writes width x height 8-bit pixels (row-major). Thread safe; the result depends only on
  // the scene, the frame index and the seed.
  void Render(const FrameScene& scene, int frame, uint8_t* pixels) const;

 private:
  struct BeamLine {
    Eigen::Vector2d origin;     // on the face, plane millimetres
    Eigen::Vector2d direction;  // unit, the pulse's path
  };
  void DrawWire(const Wire& wire, const Eigen::Matrix4d& plane_from_phantom, double amplitude,
                float* echo) const;
  void DrawPlane(const Eigen::Matrix4d& plane_from_phantom, float* echo,
                 std::vector<float>* shadow_depth_mm) const;
  // The echo of a reflector at at_mm whose pulse runs along `direction`: the envelope
  // rises from 0 at the reflector over the pulse's rise, holds for the pulse length, then
  // rings down (tail: strength relative to the echo, length mm, decay constant mm).
  void DepositEcho(float* echo, const Eigen::Vector2d& at_mm, const Eigen::Vector2d& direction,
                   double amplitude, const double (&tail)[3]) const;
  double Envelope(double distance_mm, const double (&tail)[3]) const;

  const ProbeModel& probe_;
  const PhantomModel& phantom_;
  uint64_t seed_;
  EchoModelOptions echo_;
  std::vector<BeamLine> beams_;        // one per image column
  std::vector<float> gain_;            // attenuation x scan-region mask, per pixel
  std::vector<float> depth_mm_;        // pulse path length per pixel (for shadows)
  std::vector<int> beam_of_pixel_;     // the beam line through each pixel
  std::vector<float> speckle_;         // 2W x 2H texture, mean 1
  std::vector<uint8_t> compression_;   // log compression table
};

}  // namespace uscal
