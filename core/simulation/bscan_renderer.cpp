#include "core/simulation/bscan_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/geometry/fixed_angles.h"
#include "core/simulation/random_streams.h"
#include "core/simulation/rigid_transform.h"

namespace uscal {
namespace {

// Echo strengths (before log compression; 2 saturates to white).
constexpr double kWireEcho = 1.6;
constexpr double kStylusShaftEcho = 1.2;
constexpr double kStylusTipEcho = 2.2;
constexpr double kWallEcho = 1.7;        // at normal incidence
constexpr double kWallDiffuse = 0.06;    // Lambertian part, a smooth floor scatters little
constexpr double kBarEcho = 1.9;         // the roughened top of the Cambridge bar
// Ring-down behind a reflector (a wire's comet tail, the ringing of the brass bar): strength
// relative to the first echo, length and decay constant in mm.
constexpr double kWireTail[3] = {0.25, 1.2, 0.5};
constexpr double kBarTail[3] = {0.35, 2.0, 0.7};
constexpr double kNoTail[3] = {0, 0, 1};
// Multiple reflection between the probe face and a reflector: seen at twice its depth
// (Prager 1998, Fig. 7c).
constexpr double kWallReverberation = 0.4;
constexpr double kBarReverberation = 0.05;
// Background: water is nearly anechoic; behind a strong reflector it is darker still.
constexpr double kWaterLevel = 0.025;
constexpr double kShadowFactor = 0.45;
// Log compression: out = 255 log(1 + k I) / log(1 + k I_white).
constexpr double kCompression = 25, kWhite = 2.0;
constexpr int kTableSize = 8192;
constexpr double kTableStep = 1.0 / 1024;
// The elevational profile is used out to this many sigmas.
constexpr double kProfileExtent = 2.5;

}  // namespace

BScanRenderer::BScanRenderer(const ProbeModel& probe, const PhantomModel& phantom, uint64_t seed,
                             const EchoModelOptions& echo)
    : probe_(probe), phantom_(phantom), seed_(seed), echo_(echo) {
  const int w = probe.width(), h = probe.height();
  // One beam line per column: vertical for a linear array, fanned for a curvilinear one.
  beams_.resize(w);
  for (int u = 0; u < w; ++u) {
    if (probe.geometry() == ProbeGeometry::kLinear) {
      beams_[u] = {{u * probe.sx(), 0}, Eigen::Vector2d::UnitY()};
    } else {
      const double angle = probe.half_angle() * (2.0 * u / (w - 1) - 1);
      const Eigen::Vector2d direction(std::sin(angle), std::cos(angle));
      beams_[u] = {probe.apex() + probe.radius_mm() * direction, direction};
    }
  }
  gain_.resize(static_cast<size_t>(w) * h);
  depth_mm_.resize(gain_.size());
  beam_of_pixel_.resize(gain_.size());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const double depth = probe.DepthOf(probe.PlaneFromPixel({u, v}));
      depth_mm_[i] = static_cast<float>(depth);
      int beam = u;
      if (probe.geometry() == ProbeGeometry::kCurvilinear) {
        const Eigen::Vector2d from_apex = probe.PlaneFromPixel({u, v}) - probe.apex();
        const double angle = std::atan2(from_apex.x(), from_apex.y());
        beam = static_cast<int>(std::lround((angle / probe.half_angle() + 1) * 0.5 * (w - 1)));
      }
      beam_of_pixel_[i] = std::clamp(beam, 0, w - 1);
      gain_[i] = probe.InScanRegion(u, v)
                     ? static_cast<float>(std::exp(-echo_.attenuation_per_mm * depth))
                     : 0.0f;
    }
  }
  // Speckle: Rayleigh-distributed amplitudes (fully developed speckle), smoothed to the size
  // of a resolution cell, twice the image in each direction so frames can take windows.
  std::mt19937_64 rng = MakeStream(seed, RandomStream::kTexture);
  std::uniform_real_distribution<double> unit(std::numeric_limits<double>::min(), 1.0);
  cv::Mat texture(2 * h, 2 * w, CV_32F);
  for (int r = 0; r < texture.rows; ++r) {
    float* row = texture.ptr<float>(r);
    for (int c = 0; c < texture.cols; ++c) row[c] = static_cast<float>(std::sqrt(-2 * std::log(unit(rng))));
  }
  // A resolution cell: the beam's lateral width by about half the pulse's rise in depth.
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), echo_.lateral_psf_mm / probe.sx(),
                   0.5 * echo_.pulse_rise_mm / probe.sy());
  texture /= cv::mean(texture)[0];
  speckle_.assign(texture.ptr<float>(), texture.ptr<float>() + texture.total());
  compression_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    const double level = 255 * std::log1p(kCompression * i * kTableStep) / std::log1p(kCompression * kWhite);
    compression_[i] = static_cast<uint8_t>(std::clamp(level, 0.0, 255.0));
  }
}

double BScanRenderer::Envelope(double distance_mm, const double (&tail)[3]) const {
  // Causal: zero before the pulse front meets the reflector (distance 0), a linear rise,
  // whose slope at the start makes the log-compressed edge begin at the reflector itself.
  if (distance_mm < 0) return 0;
  const double rise = std::min(1.0, distance_mm / echo_.pulse_rise_mm);
  if (distance_mm < echo_.pulse_length_mm) return rise;
  const double past = distance_mm - echo_.pulse_length_mm;
  return past < tail[1] ? tail[0] * std::exp(-past / tail[2]) : 0.0;
}

void BScanRenderer::DepositEcho(float* echo, const Eigen::Vector2d& at_mm,
                                const Eigen::Vector2d& direction, double amplitude,
                                const double (&tail)[3]) const {
  // The envelope is sampled at the centre of every pixel row the echo reaches (the beam
  // goes down, direction.y() > 0), shared between the two columns around the path: a
  // scanner samples the returning envelope in time, so nothing lands above the reflector
  // (a splat spread over a pixel around each sample would put a faint pre-echo there, and
  // log compression would lift it to half brightness).
  const int w = probe_.width(), h = probe_.height();
  const Eigen::Vector2d start = probe_.PixelFromPlane(at_mm);
  const Eigen::Vector2d pixels_per_mm = probe_.PixelFromPlane(direction);
  if (!(pixels_per_mm.y() > 1e-9)) return;
  const double reach_mm = echo_.pulse_length_mm + (tail[0] > 0 ? tail[1] : 0.0);
  const int first_row = std::max(0, static_cast<int>(std::ceil(start.y())));
  const int last_row = std::min(h - 1, static_cast<int>(std::floor(start.y() + reach_mm * pixels_per_mm.y())));
  for (int v = first_row; v <= last_row; ++v) {
    const double distance_mm = (v - start.y()) / pixels_per_mm.y();
    const double strength = amplitude * Envelope(distance_mm, tail);
    const double u = start.x() + distance_mm * pixels_per_mm.x();
    const int u0 = static_cast<int>(std::floor(u));
    const double fu = u - u0;
    float* row = echo + static_cast<size_t>(v) * w;
    if (u0 >= 0 && u0 < w) row[u0] += static_cast<float>(strength * (1 - fu));
    if (u0 + 1 >= 0 && u0 + 1 < w) row[u0 + 1] += static_cast<float>(strength * fu);
  }
}

void BScanRenderer::DrawWire(const Wire& wire, const Eigen::Matrix4d& plane_from_phantom,
                             double amplitude, float* echo) const {
  // The part of the wire inside the beam's thickness; each point of it echoes at its
  // in-plane position, weighted by the elevational beam profile at its distance from the
  // plane. Crossing the beam obliquely, a wire draws a streak; square on, a dot.
  const Eigen::Vector3d a = TransformPoint(plane_from_phantom, wire.from);
  const Eigen::Vector3d b = TransformPoint(plane_from_phantom, wire.to);
  const double sigma = echo_.beam_thickness_mm / 2.3548;
  const double extent = kProfileExtent * sigma;
  double t0 = 0, t1 = 1;
  const double dz = b.z() - a.z();
  if (std::abs(dz) < 1e-12) {
    if (std::abs(a.z()) > extent) return;
  } else {
    double ta = (-extent - a.z()) / dz, tb = (extent - a.z()) / dz;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return;
  }
  const double length_px = (b - a).head<2>().norm() * (t1 - t0) / probe_.sx();
  const int samples = std::max(2, static_cast<int>(std::ceil(length_px / 0.5)) + 1);
  // Intensity independent of the sampling: about one deposit of `amplitude` per pixel.
  const double weight = std::clamp(length_px / (samples - 1), 1.0 / samples, 1.0);
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (t0 + (t1 - t0) * i / (samples - 1));
    const double profile = std::exp(-0.5 * p.z() * p.z() / (sigma * sigma));
    const Eigen::Vector2d at = p.head<2>();
    const Eigen::Vector2d beam = probe_.BeamDirection(at);
    DepositEcho(echo, at, beam, amplitude * weight * profile, kWireTail);
  }
}

void BScanRenderer::DrawPlane(const Eigen::Matrix4d& plane_from_phantom, float* echo,
                              std::vector<float>* shadow_depth_mm) const {
  // The phantom's plane z = 0 in plane coordinates: normal . p = offset.
  const Eigen::Vector3d normal = plane_from_phantom.block<3, 1>(0, 2);
  const double offset = normal.dot(plane_from_phantom.topRightCorner<3, 1>());
  const double sigma = echo_.beam_thickness_mm / 2.3548;
  const double extent = kProfileExtent * sigma;
  for (size_t u = 0; u < beams_.size(); ++u) {
    const BeamLine& beam = beams_[u];
    const double approach = normal.head<2>().dot(beam.direction);  // < 0: beam going down
    if (approach > -1e-6) continue;
    // Path length to the plane along the beam, for a ray at elevation e.
    const auto path_to_plane = [&](double e) {
      return (offset - normal.head<2>().dot(beam.origin) - normal.z() * e) / approach;
    };
    const double centre = path_to_plane(0);
    if (centre <= 0) continue;
    const double incidence = std::acos(std::min(1.0, -approach));
    if (phantom_.physical_wall) {
      // Prager 1998, Fig. 5: each slice of the beam's thickness meets the floor at its own
      // depth; the slice nearest the floor returns first, so the echo smears toward the
      // probe. Specular reflection sends most energy away at oblique incidence.
      const double spread = incidence / Radians(echo_.specular_width_deg);
      const double specular = std::exp(-spread * spread);
      const double strength = kWallEcho * (specular + kWallDiffuse * std::cos(incidence));
      constexpr int kSlices = 9;
      double total = 0;
      double profile[kSlices];
      for (int k = 0; k < kSlices; ++k) {
        const double e = extent * (2.0 * k / (kSlices - 1) - 1);
        profile[k] = std::exp(-0.5 * e * e / (sigma * sigma));
        total += profile[k];
      }
      for (int k = 0; k < kSlices; ++k) {
        const double e = extent * (2.0 * k / (kSlices - 1) - 1);
        const double path = path_to_plane(e);
        const double share = strength * profile[k] / total;
        DepositEcho(echo, beam.origin + path * beam.direction, beam.direction, share, kNoTail);
        DepositEcho(echo, beam.origin + 2 * path * beam.direction, beam.direction,
                    share * kWallReverberation * specular, kNoTail);
      }
    } else {
      // The Cambridge bar exists only in the beam's centre slice: one sharp, strong echo at
      // any angle (a little weaker when the clamp is rotated about the bar).
      const double strength = kBarEcho * (0.75 + 0.25 * std::cos(incidence));
      DepositEcho(echo, beam.origin + centre * beam.direction, beam.direction, strength, kBarTail);
      DepositEcho(echo, beam.origin + 2 * centre * beam.direction, beam.direction,
                  strength * kBarReverberation, kBarTail);
    }
    (*shadow_depth_mm)[u] = static_cast<float>(centre);
  }
}

void BScanRenderer::Render(const FrameScene& scene, int frame, uint8_t* pixels) const {
  const int w = probe_.width(), h = probe_.height();
  cv::Mat echo = cv::Mat::zeros(h, w, CV_32F);
  float* e = echo.ptr<float>();
  std::vector<float> shadow_depth(beams_.size(), std::numeric_limits<float>::infinity());
  for (const Wire& wire : phantom_.wires) DrawWire(wire, scene.plane_from_phantom, kWireEcho, e);
  if (scene.stylus_shaft) {
    DrawWire(*scene.stylus_shaft, scene.plane_from_phantom, kStylusShaftEcho, e);
    const Eigen::Vector3d tip = TransformPoint(scene.plane_from_phantom, scene.stylus_shaft->from);
    DepositEcho(e, tip.head<2>(), probe_.BeamDirection(tip.head<2>()), kStylusTipEcho, kWireTail);
  }
  if (phantom_.plane_target) DrawPlane(scene.plane_from_phantom, e, &shadow_depth);
  // The beam's lateral profile only: the axial response is the causal envelope already
  // drawn, and a symmetric blur in depth would start every echo before its reflector.
  const double lateral_px = echo_.lateral_psf_mm / probe_.sx();
  const int lateral_size = 2 * static_cast<int>(std::ceil(3 * lateral_px)) + 1;
  cv::GaussianBlur(echo, echo, cv::Size(lateral_size, 1), lateral_px, 0);

  // Each frame sees its own window of the speckle texture (the probe moved).
  std::mt19937_64 rng = MakeStream(seed_, RandomStream::kFrameImage, static_cast<uint64_t>(frame));
  std::uniform_int_distribution<int> dx(0, w), dy(0, h);
  const int ox = dx(rng), oy = dy(rng);
  const int texture_width = 2 * w;
  for (int v = 0; v < h; ++v) {
    const float* echo_row = echo.ptr<float>(v);
    const float* speckle_row = speckle_.data() + static_cast<size_t>(v + oy) * texture_width + ox;
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const float speckle = speckle_row[u];
      const float background = static_cast<float>(kWaterLevel) *
                               (depth_mm_[i] > shadow_depth[beam_of_pixel_[i]]
                                    ? static_cast<float>(kShadowFactor)
                                    : 1.0f);
      const float intensity =
          gain_[i] * (background * speckle + echo_row[u] * (0.35f + 0.65f * speckle));
      const int index = std::min(kTableSize - 1, static_cast<int>(intensity * (1 / kTableStep)));
      pixels[i] = compression_[index];
    }
  }
}

}  // namespace uscal
