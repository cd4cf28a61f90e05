#pragma once
// A PLUS device-set configuration (<PlusConfiguration>, the file every PLUS fCal user has):
// the phantom (<PhantomDefinition>: Multi-N <Pattern>/<Wire>, <Landmarks>, <Description>), the
// wire-dot segmentation parameters (<Segmentation>) and the known transforms
// (<CoordinateDefinitions>/<Transform>). Other elements (devices, rendering) are not read.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/phantom_definition.h"
#include "core/io/plus_transform.h"

namespace uscal {

// The attributes of <Segmentation>, with PLUS's defaults for the ones a file leaves out.
struct PlusSegmentationParameters {
  double approximate_spacing_mm_per_pixel = 0.078;
  double morphological_opening_circle_radius_mm = 0.27;
  double morphological_opening_bar_size_mm = 2.0;
  // Pixels, x then y; no clip rectangle means the whole image (less the bar's margin).
  std::optional<Eigen::Vector2i> clip_rectangle_origin;
  std::optional<Eigen::Vector2i> clip_rectangle_size;
  double max_line_pair_distance_error_percent = 10;
  double angle_tolerance_degrees = 10;
  double max_angle_difference_degrees = 10;
  double min_theta_degrees = -70;
  double max_theta_degrees = 70;
  double max_line_shift_mm = 10;
  double threshold_image_percent = 10;
  double collinear_points_max_distance_from_line_mm = 0.6;
  bool use_original_image_intensity_for_dot_intensity_score = false;
  int number_of_maximum_fiducial_point_candidates = 20;

  bool operator==(const PlusSegmentationParameters& other) const;
};

// <PhantomDefinition><Description ...>.
struct PlusPhantomDescription {
  std::string name, type, version, wiring_version, institution;
};

struct PlusConfiguration {
  std::string device_set_name;               // <DataCollection><DeviceSet Name=..>
  std::optional<PhantomDefinition> phantom;  // wires, N patterns and landmarks
  PlusPhantomDescription phantom_description;
  std::optional<PlusSegmentationParameters> segmentation;
  std::vector<PlusTransformElement> transforms;  // in file order, each From/To pair once

  // nullptr when the file has no <Transform From=from To=to>.
  const PlusTransformElement* FindTransform(const std::string& from, const std::string& to) const;
  // PLUS's frame names in ours: Phantom->Reference is reference_from_phantom, StylusTip->Stylus
  // is stylus_from_tip, Image->Probe is probe_from_image (pixels to mm, scales included).
  std::optional<Eigen::Matrix4d> ReferenceFromPhantom() const;
  std::optional<Eigen::Matrix4d> StylusFromTip() const;
  std::optional<Eigen::Matrix4d> ProbeFromImage() const;

  // One line: device set, phantom, number of transforms. FullReport: all of it (uscal info).
  std::string BriefReport() const;
  std::string FullReport() const;
};

// True when the text's root element is <PlusConfiguration> (cheap: looks at the start only).
bool LooksLikePlusConfiguration(std::string_view text);

// Throws InputError "file:line: <Element Attr..> Attribute: what is wrong" on malformed XML, a
// root other than <PlusConfiguration>, an unsupported phantom (a <Pattern Type> other than
// NWire, a pattern of other than 3 wires, wires not forming an N), missing or non-numeric wire
// ends, duplicated wire or landmark names, bad <Segmentation> values, and <Transform> elements
// without From/To, with a Matrix that is not 16 numbers of an affine 4x4, a rotation that is not
// rigid (Phantom->Reference, StylusTip->Stylus), a non-numeric Error or a From/To given twice.
PlusConfiguration ReadPlusConfiguration(const std::string& path);
PlusConfiguration ParsePlusConfiguration(std::string_view text, const std::string& path);

// The phantom of a PLUS configuration; throws InputError when it has no <PhantomDefinition>.
PhantomDefinition ReadPlusPhantomDefinition(std::string_view text, const std::string& path);

// The text of the configuration `text` (read from `path`) with the <Transform> of
// transform.from/to set: replaced where there is one, else added to <CoordinateDefinitions>
// (created when absent). Everything else is kept. The result reads back through
// ParsePlusConfiguration with only that transform changed.
std::string PlusConfigurationWithTransform(std::string_view text, const std::string& path,
                                           const PlusTransformElement& transform);
// The device set read from `config_path` (as every XML input: size cap, BOM, no folder or
// FIFO) with `transform` set, dated now unless it has a date (`--plus-config-out`).
std::string PlusConfigurationFileWithTransform(const std::string& config_path,
                                               PlusTransformElement transform);
// Reads `config_path`, sets the transform, writes `out_path` atomically.
void WritePlusConfigurationWithTransform(const std::string& config_path,
                                         const PlusTransformElement& transform,
                                         const std::string& out_path);

}  // namespace uscal
