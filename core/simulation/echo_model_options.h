#pragma once
// The echo model's settings (core/simulation/bscan_renderer.h, docs/simulation.md): what
// `uscal simulate --beam-thickness --specular-width` change.

namespace uscal {

// Acoustic settings (defaults for a 7 MHz linear array in water, as in Prager 1998: wavelength
// 0.21 mm; docs/simulation.md compares them with the pixel size).
struct EchoModelOptions {
  double beam_thickness_mm = 2.0;    // elevational FWHM of the pulse-echo beam profile
  double pulse_length_mm = 0.6;      // the echo's extent away from the probe (3 cycles)
  double pulse_rise_mm = 0.1;        // the envelope's rise from 0 at the reflector to full: one
                                     // carrier period (lambda / 2 on the round-trip depth scale)
  double lateral_psf_mm = 0.18;      // Gaussian sigma of the pulse-echo beam's lateral profile
  double attenuation_per_mm = 0.012; // what remains after time-gain compensation
  double specular_width_deg = 13;    // a wall's echo falls as exp(-(incidence/width)^2); a
                                     // roughened floor (Prager 1998) scatters more widely
};

}  // namespace uscal
