#pragma once
// B-mode image formation for the simulated phantoms (docs/simulation.md, "Image model").
//
// Echoes are drawn into an echo map in pixels, then blurred by the point spread function,
// modulated by speckle, attenuated with depth, log-compressed to 8 bits and masked to the
// scan region. An echo starts where the pulse meets the reflector and extends away from the
// probe by the pulse length, so after the (symmetric) blur its leading edge still marks the
// reflector's true position, which is what the line detector of seed 000's Appendix finds.
// Reflectors are seen through the beam's elevational thickness (a Gaussian profile): a wire
// near the plane still echoes, weaker; a wall seen obliquely echoes first from the beam's
// edge nearest to it (seed 000, Fig. 5).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/simulation/phantom_model.h"
#include "core/simulation/probe_model.h"

namespace uscal {

// What one frame sees: the plane's pose at the moment of the image, and the pointer's shaft
// (tip to handle) when there is one.
struct FrameScene {
  Eigen::Matrix4d plane_from_phantom = Eigen::Matrix4d::Identity();
  std::optional<Wire> stylus_shaft;
};

// Acoustic settings (defaults for a 7 MHz linear array in water, as in seed 000).
struct EchoModelOptions {
  double beam_thickness_mm = 2.0;    // elevational FWHM of the pulse-echo beam profile
  double pulse_length_mm = 0.6;      // the echo's extent away from the probe
  double lateral_psf_mm = 0.18;      // Gaussian sigma of the point spread, lateral
  double axial_psf_mm = 0.05;        // and axial
  double attenuation_per_mm = 0.012; // what remains after time-gain compensation
  double specular_width_deg = 13;    // a wall's echo falls as exp(-(incidence/width)^2)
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
  // An echo starting at at_mm and running `length_mm` along `direction`, its strength
  // falling as exp(-distance / decay_mm).
  void Deposit(float* echo, const Eigen::Vector2d& at_mm, const Eigen::Vector2d& direction,
               double amplitude, double length_mm, double decay_mm) const;
  // The echo of a reflector: one pulse length at full strength, then its ring-down tail.
  void DepositEcho(float* echo, const Eigen::Vector2d& at_mm, const Eigen::Vector2d& direction,
                   double amplitude, const double (&tail)[3]) const;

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
