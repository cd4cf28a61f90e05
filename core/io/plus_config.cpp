#include "core/io/plus_config.h"

#include <pugixml.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/io/text_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

// Names the element in messages the way it reads in the file: <Wire Name="7:G1_g1">.
std::string ElementLabel(const pugi::xml_node& node) {
  std::string label = "<" + std::string(node.name());
  for (const char* key : {"Name", "Type", "From", "To"}) {
    if (const pugi::xml_attribute attribute = node.attribute(key)) {
      label += " " + std::string(key) + "=\"" + attribute.value() + "\"";
    }
  }
  return label + ">";
}

// Reads one document and reports its faults with the line of the element at fault.
class ConfigParser {
 public:
  ConfigParser(std::string_view text, const std::string& path) : text_(text), path_(path) {
    const pugi::xml_parse_result result = document_.load_buffer(text.data(), text.size());
    if (!result) {
      ThrowInputError(path, LineOfOffset(text, result.offset),
                      std::string("not well-formed XML: ") + result.description());
    }
    root_ = document_.document_element();
    if (std::string(root_.name()) != "PlusConfiguration") {
      Fail(root_, "",
           std::string("root element is <") + root_.name() +
               ">, not <PlusConfiguration> (a PLUS device-set configuration)");
    }
  }

  const pugi::xml_node& Root() const { return root_; }

  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& attribute,
                         const std::string& what) const {
    const int line = node ? LineOfOffset(text_, node.offset_debug()) : 0;
    ThrowInputError(path_, line,
                    ElementLabel(node) + (attribute.empty() ? "" : " " + attribute) + ": " + what);
  }

  // The numbers of a blank-separated attribute; nullopt when it is absent.
  std::optional<std::vector<double>> Numbers(const pugi::xml_node& node, const char* attribute,
                                             size_t count) const {
    const pugi::xml_attribute value = node.attribute(attribute);
    if (!value) return std::nullopt;
    const std::vector<std::string_view> tokens = SplitBlanks(value.value());
    if (tokens.size() != count) {
      Fail(node, attribute,
           "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
               ", found " + std::to_string(tokens.size()));
    }
    std::vector<double> numbers;
    for (const std::string_view token : tokens) {
      const std::optional<double> number = ParseFiniteDouble(token);
      if (!number) Fail(node, attribute, "'" + std::string(token) + "' is not a number");
      numbers.push_back(*number);
    }
    return numbers;
  }

  Eigen::Vector3d RequiredPoint(const pugi::xml_node& node, const char* attribute) const {
    const std::optional<std::vector<double>> numbers = Numbers(node, attribute, 3);
    if (!numbers) Fail(node, attribute, "missing (expected 3 numbers x y z, mm)");
    return Eigen::Vector3d((*numbers)[0], (*numbers)[1], (*numbers)[2]);
  }

  std::string RequiredName(const pugi::xml_node& node) const {
    const std::string name = std::string(Trim(node.attribute("Name").value()));
    if (name.empty()) Fail(node, "Name", "missing or empty");
    return name;
  }

  PlusSegmentationParameters Segmentation(const pugi::xml_node& node) const {
    PlusSegmentationParameters p;
    ReadPositive(node, "ApproximateSpacingMmPerPixel", &p.approximate_spacing_mm_per_pixel);
    ReadPositive(node, "MorphologicalOpeningCircleRadiusMm",
                 &p.morphological_opening_circle_radius_mm);
    ReadPositive(node, "MorphologicalOpeningBarSizeMm", &p.morphological_opening_bar_size_mm);
    ReadPercent(node, "MaxLinePairDistanceErrorPercent", &p.max_line_pair_distance_error_percent);
    ReadAngle(node, "AngleToleranceDegrees", &p.angle_tolerance_degrees, 0, 90);
    ReadAngle(node, "MaxAngleDifferenceDegrees", &p.max_angle_difference_degrees, 0, 90);
    ReadAngle(node, "MinThetaDegrees", &p.min_theta_degrees, -90, 90);
    ReadAngle(node, "MaxThetaDegrees", &p.max_theta_degrees, -90, 90);
    ReadPositive(node, "MaxLineShiftMm", &p.max_line_shift_mm);
    ReadPercent(node, "ThresholdImagePercent", &p.threshold_image_percent);
    ReadPositive(node, "CollinearPointsMaxDistanceFromLineMm",
                 &p.collinear_points_max_distance_from_line_mm);
    if (p.min_theta_degrees >= p.max_theta_degrees) {
      Fail(node, "MinThetaDegrees", "must be less than MaxThetaDegrees");
    }
    if (const pugi::xml_attribute flag =
            node.attribute("UseOriginalImageIntensityForDotIntensityScore")) {
      const std::string value(Trim(flag.value()));
      if (value == "TRUE" || value == "true" || value == "1") {
        p.use_original_image_intensity_for_dot_intensity_score = true;
      } else if (value != "FALSE" && value != "false" && value != "0") {
        Fail(node, flag.name(), "'" + value + "' is neither TRUE nor FALSE");
      }
    }
    if (const std::optional<std::vector<double>> count =
            Numbers(node, "NumberOfMaximumFiducialPointCandidates", 1)) {
      if ((*count)[0] != std::floor((*count)[0]) || (*count)[0] < 3 || (*count)[0] > 1000) {
        Fail(node, "NumberOfMaximumFiducialPointCandidates",
             "must be a whole number from 3 to 1000");
      }
      p.number_of_maximum_fiducial_point_candidates = static_cast<int>((*count)[0]);
    }
    p.clip_rectangle_origin = Pixels(node, "ClipRectangleOrigin", 0);
    p.clip_rectangle_size = Pixels(node, "ClipRectangleSize", 1);
    if (p.clip_rectangle_origin.has_value() != p.clip_rectangle_size.has_value()) {
      Fail(node, p.clip_rectangle_origin ? "ClipRectangleSize" : "ClipRectangleOrigin",
           "missing (ClipRectangleOrigin and ClipRectangleSize go together)");
    }
    return p;
  }

 private:
  void ReadBounded(const pugi::xml_node& node, const char* attribute, double* value, double low,
                   double high, bool low_open, const std::string& range) const {
    const std::optional<std::vector<double>> number = Numbers(node, attribute, 1);
    if (!number) return;
    const double x = (*number)[0];
    if (x > high || x < low || (low_open && x == low)) Fail(node, attribute, "must be " + range);
    *value = x;
  }
  void ReadPositive(const pugi::xml_node& node, const char* attribute, double* value) const {
    ReadBounded(node, attribute, value, 0, 1e6, true, "a positive number");
  }
  void ReadPercent(const pugi::xml_node& node, const char* attribute, double* value) const {
    ReadBounded(node, attribute, value, 0, 100, false, "from 0 to 100 (percent)");
  }
  void ReadAngle(const pugi::xml_node& node, const char* attribute, double* value, double low,
                 double high) const {
    char range[64];
    std::snprintf(range, sizeof(range), "from %g to %g degrees", low, high);
    ReadBounded(node, attribute, value, low, high, false, range);
  }
  // Whole pixels; a size (least = 1) must be positive, an origin (least = 0) not negative.
  std::optional<Eigen::Vector2i> Pixels(const pugi::xml_node& node, const char* attribute,
                                        int least) const {
    const std::optional<std::vector<double>> numbers = Numbers(node, attribute, 2);
    if (!numbers) return std::nullopt;
    Eigen::Vector2i pixels;
    for (int i = 0; i < 2; ++i) {
      const double x = (*numbers)[i];
      if (x != std::floor(x) || x < least || x > 1e5) {
        Fail(node, attribute,
             least == 0 ? "expected two whole numbers >= 0 (pixels)"
                        : "expected two whole numbers >= 1 (pixels)");
      }
      pixels[i] = static_cast<int>(x);
    }
    return pixels;
  }

  std::string_view text_;
  std::string path_;
  pugi::xml_document document_;
  pugi::xml_node root_;
};

int AddWire(const ConfigParser& parser, const pugi::xml_node& node, std::set<std::string>* names,
            PhantomDefinition* phantom) {
  Wire wire;
  wire.name = parser.RequiredName(node);
  if (!names->insert(wire.name).second) parser.Fail(node, "Name", "wire name given twice");
  wire.from = parser.RequiredPoint(node, "EndPointFront");
  wire.to = parser.RequiredPoint(node, "EndPointBack");
  if ((wire.to - wire.from).norm() < 1e-6)
    parser.Fail(node, "EndPointBack", "equals EndPointFront (zero length)");
  phantom->wires.push_back(std::move(wire));
  return static_cast<int>(phantom->wires.size()) - 1;
}

PhantomDefinition ReadPhantom(const ConfigParser& parser, const pugi::xml_node& definition,
                              PlusPhantomDescription* description) {
  PhantomDefinition phantom;
  if (const pugi::xml_node node = definition.child("Description")) {
    description->name = node.attribute("Name").value();
    description->type = node.attribute("Type").value();
    description->version = node.attribute("Version").value();
    description->wiring_version = node.attribute("WiringVersion").value();
    description->institution = node.attribute("Institution").value();
    if (!description->type.empty() && description->type != "Multi-N" &&
        description->type != "Double-N") {
      parser.Fail(node, "Type",
                  "'" + description->type + "' is not supported (Multi-N or Double-N)");
    }
  }
  phantom.name = description->name.empty() ? "PLUS phantom" : description->name;
  const pugi::xml_node geometry = definition.child("Geometry");
  if (!geometry) parser.Fail(definition, "", "has no <Geometry>");
  std::set<std::string> wire_names;
  for (const pugi::xml_node& pattern : geometry.children("Pattern")) {
    const std::string type = pattern.attribute("Type").value();
    if (type != "NWire") {
      parser.Fail(pattern, "Type",
                  type.empty() ? std::string("missing (NWire)")
                               : "'" + type + "' is not supported (NWire)");
    }
    std::vector<int> indices;
    for (const pugi::xml_node& wire : pattern.children("Wire")) {
      indices.push_back(AddWire(parser, wire, &wire_names, &phantom));
    }
    if (indices.size() != 3) {
      parser.Fail(pattern, "",
                  "has " + std::to_string(indices.size()) + " <Wire> elements (an N has 3)");
    }
    const NWirePattern n{{indices[0], indices[1], indices[2]}};
    const std::string problem = NWirePatternProblem(phantom, n);
    if (!problem.empty()) parser.Fail(pattern, "", "not an N pattern: " + problem);
    phantom.patterns.push_back(n);
  }
  if (phantom.patterns.empty()) parser.Fail(geometry, "", "has no <Pattern Type=\"NWire\">");
  std::set<std::string> landmark_names;
  for (const pugi::xml_node& node : geometry.child("Landmarks").children("Landmark")) {
    PhantomLandmark landmark;
    landmark.name = parser.RequiredName(node);
    if (!landmark_names.insert(landmark.name).second)
      parser.Fail(node, "Name", "landmark name given twice");
    landmark.position = parser.RequiredPoint(node, "Position");
    phantom.landmarks.push_back(std::move(landmark));
  }
  return phantom;
}

bool IsRigid(const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix3d rotation = matrix.topLeftCorner<3, 3>();
  return (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <
             1e-3 &&
         rotation.determinant() > 0;
}

PlusTransformElement ReadTransform(const ConfigParser& parser, const pugi::xml_node& node) {
  PlusTransformElement transform;
  transform.from = std::string(Trim(node.attribute("From").value()));
  transform.to = std::string(Trim(node.attribute("To").value()));
  if (transform.from.empty()) parser.Fail(node, "From", "missing or empty");
  if (transform.to.empty()) parser.Fail(node, "To", "missing or empty");
  const std::optional<std::vector<double>> numbers = parser.Numbers(node, "Matrix", 16);
  if (!numbers) parser.Fail(node, "Matrix", "missing (expected 16 numbers, a 4x4 row by row)");
  for (int i = 0; i < 16; ++i) transform.matrix(i / 4, i % 4) = (*numbers)[i];
  if (transform.matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    parser.Fail(node, "Matrix", "the last row must be 0 0 0 1");
  }
  if (std::abs(transform.matrix.topLeftCorner<3, 3>().determinant()) < 1e-12) {
    parser.Fail(node, "Matrix", "is singular");
  }
  const bool rigid_frames = (transform.from == "Phantom" && transform.to == "Reference") ||
                            (transform.from == "StylusTip" && transform.to == "Stylus");
  if (rigid_frames && !IsRigid(transform.matrix)) {
    parser.Fail(node, "Matrix", "is not a rigid transform (rotation not orthonormal within 0.001)");
  }
  if (const std::optional<std::vector<double>> error = parser.Numbers(node, "Error", 1)) {
    if ((*error)[0] < 0) parser.Fail(node, "Error", "must not be negative");
    transform.error_mm = (*error)[0];
  }
  transform.date = node.attribute("Date").value();
  return transform;
}

std::string Vector3Text(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%g, %g, %g)", p.x(), p.y(), p.z());
  return buffer;
}

}  // namespace

bool PlusSegmentationParameters::operator==(const PlusSegmentationParameters& o) const {
  return approximate_spacing_mm_per_pixel == o.approximate_spacing_mm_per_pixel &&
         morphological_opening_circle_radius_mm == o.morphological_opening_circle_radius_mm &&
         morphological_opening_bar_size_mm == o.morphological_opening_bar_size_mm &&
         clip_rectangle_origin == o.clip_rectangle_origin &&
         clip_rectangle_size == o.clip_rectangle_size &&
         max_line_pair_distance_error_percent == o.max_line_pair_distance_error_percent &&
         angle_tolerance_degrees == o.angle_tolerance_degrees &&
         max_angle_difference_degrees == o.max_angle_difference_degrees &&
         min_theta_degrees == o.min_theta_degrees && max_theta_degrees == o.max_theta_degrees &&
         max_line_shift_mm == o.max_line_shift_mm &&
         threshold_image_percent == o.threshold_image_percent &&
         collinear_points_max_distance_from_line_mm ==
             o.collinear_points_max_distance_from_line_mm &&
         use_original_image_intensity_for_dot_intensity_score ==
             o.use_original_image_intensity_for_dot_intensity_score &&
         number_of_maximum_fiducial_point_candidates ==
             o.number_of_maximum_fiducial_point_candidates;
}

const PlusTransformElement* PlusConfiguration::FindTransform(const std::string& from,
                                                             const std::string& to) const {
  for (const PlusTransformElement& transform : transforms) {
    if (transform.from == from && transform.to == to) return &transform;
  }
  return nullptr;
}

namespace {
std::optional<Eigen::Matrix4d> MatrixOf(const PlusTransformElement* transform) {
  return transform ? std::optional<Eigen::Matrix4d>(transform->matrix) : std::nullopt;
}
}  // namespace

std::optional<Eigen::Matrix4d> PlusConfiguration::ReferenceFromPhantom() const {
  return MatrixOf(FindTransform("Phantom", "Reference"));
}
std::optional<Eigen::Matrix4d> PlusConfiguration::StylusFromTip() const {
  return MatrixOf(FindTransform("StylusTip", "Stylus"));
}
std::optional<Eigen::Matrix4d> PlusConfiguration::ProbeFromImage() const {
  return MatrixOf(FindTransform("Image", "Probe"));
}

std::string PlusConfiguration::BriefReport() const {
  std::string text = "PLUS configuration";
  if (!device_set_name.empty()) text += " '" + device_set_name + "'";
  if (phantom) {
    text += ", phantom '" + phantom->name + "' (" + std::to_string(phantom->patterns.size()) +
            " N patterns, " + std::to_string(phantom->wires.size()) + " wires)";
  } else {
    text += ", no phantom";
  }
  return text + ", " + std::to_string(transforms.size()) + " transforms" +
         (segmentation ? ", segmentation parameters" : "");
}

std::string PlusConfiguration::FullReport() const {
  std::string out =
      "device set: " + (device_set_name.empty() ? std::string("(no name)") : device_set_name) +
      "\n";
  if (phantom) {
    const PlusPhantomDescription& d = phantom_description;
    out += "phantom: " + phantom->name + " (type " + (d.type.empty() ? "not given" : d.type) +
           ", version " + (d.version.empty() ? "not given" : d.version) + ", wiring " +
           (d.wiring_version.empty() ? "not given" : d.wiring_version) + ")" +
           (d.institution.empty() ? "" : ", " + d.institution) + "\n";
    for (size_t i = 0; i < phantom->patterns.size(); ++i) {
      out += "  N pattern " + std::to_string(i + 1) + ":\n";
      for (const int index : phantom->patterns[i].wires) {
        const Wire& wire = phantom->wires[index];
        out += "    " + wire.name + ": " + Vector3Text(wire.from) + " -> " + Vector3Text(wire.to) +
               " mm\n";
      }
    }
    out += "  landmarks: " + std::to_string(phantom->landmarks.size()) + "\n";
    for (const PhantomLandmark& landmark : phantom->landmarks) {
      out += "    " + landmark.name + ": " + Vector3Text(landmark.position) + " mm\n";
    }
  } else {
    out += "phantom: none (no <PhantomDefinition>)\n";
  }
  if (segmentation) {
    const PlusSegmentationParameters& s = *segmentation;
    char buffer[512];
    std::snprintf(
        buffer, sizeof(buffer),
        "segmentation: spacing %g mm/pixel, opening circle radius %g mm, bar %g mm, "
        "threshold %g %%, collinear within %g mm, at most %d candidates\n"
        "  line pairs: distance error %g %%, angle tolerance %g deg, max angle difference %g "
        "deg, theta %g..%g deg, max shift %g mm\n",
        s.approximate_spacing_mm_per_pixel, s.morphological_opening_circle_radius_mm,
        s.morphological_opening_bar_size_mm, s.threshold_image_percent,
        s.collinear_points_max_distance_from_line_mm, s.number_of_maximum_fiducial_point_candidates,
        s.max_line_pair_distance_error_percent, s.angle_tolerance_degrees,
        s.max_angle_difference_degrees, s.min_theta_degrees, s.max_theta_degrees,
        s.max_line_shift_mm);
    out += buffer;
    if (s.clip_rectangle_origin) {
      out += "  clip rectangle: origin (" + std::to_string(s.clip_rectangle_origin->x()) + ", " +
             std::to_string(s.clip_rectangle_origin->y()) + "), size " +
             std::to_string(s.clip_rectangle_size->x()) + " x " +
             std::to_string(s.clip_rectangle_size->y()) + " pixels\n";
    } else {
      out += "  clip rectangle: whole image\n";
    }
  } else {
    out += "segmentation: no <Segmentation> (PLUS's defaults apply)\n";
  }
  out += "transforms: " + std::to_string(transforms.size()) + "\n";
  for (const PlusTransformElement& t : transforms) {
    std::string ours;
    if (t.from == "Phantom" && t.to == "Reference") ours = " (reference_from_phantom)";
    if (t.from == "StylusTip" && t.to == "Stylus") ours = " (stylus_from_tip)";
    if (t.from == "Image" && t.to == "Probe") ours = " (probe_from_image)";
    out += "  " + t.from + " -> " + t.to + ours +
           (t.error_mm > 0 ? ", error " + FormatShortest(t.error_mm) + " mm" : "") +
           (t.date.empty() ? "" : ", date " + t.date) + "\n";
    for (int row = 0; row < 4; ++row) {
      char line[160];
      std::snprintf(line, sizeof(line), "    %12.6g %12.6g %12.6g %12.6g\n", t.matrix(row, 0),
                    t.matrix(row, 1), t.matrix(row, 2), t.matrix(row, 3));
      out += line;
    }
  }
  return out;
}

bool LooksLikePlusConfiguration(std::string_view text) {
  return text.substr(0, 4096).find("<PlusConfiguration") != std::string_view::npos;
}

PlusConfiguration ParsePlusConfiguration(std::string_view text, const std::string& path) {
  const ConfigParser parser(text, path);
  const pugi::xml_node root = parser.Root();
  PlusConfiguration config;
  config.device_set_name =
      root.child("DataCollection").child("DeviceSet").attribute("Name").value();
  if (const pugi::xml_node definition = root.child("PhantomDefinition")) {
    config.phantom = ReadPhantom(parser, definition, &config.phantom_description);
  }
  if (const pugi::xml_node segmentation = root.child("Segmentation")) {
    config.segmentation = parser.Segmentation(segmentation);
  }
  for (const pugi::xml_node& node : root.child("CoordinateDefinitions").children("Transform")) {
    PlusTransformElement transform = ReadTransform(parser, node);
    if (config.FindTransform(transform.from, transform.to)) parser.Fail(node, "", "given twice");
    config.transforms.push_back(std::move(transform));
  }
  return config;
}

PlusConfiguration ReadPlusConfiguration(const std::string& path) {
  return ParsePlusConfiguration(ReadTextFile(path, InputKind::kXml), path);
}

PhantomDefinition ReadPlusPhantomDefinition(std::string_view text, const std::string& path) {
  PlusConfiguration config = ParsePlusConfiguration(text, path);
  if (!config.phantom) ThrowInputError(path, 0, "<PlusConfiguration>: has no <PhantomDefinition>");
  return std::move(*config.phantom);
}

std::string PlusConfigurationWithTransform(std::string_view text, const std::string& path,
                                           const PlusTransformElement& transform) {
  ParsePlusConfiguration(text, path);  // refuse what the reader refuses, before writing
  pugi::xml_document document;
  const unsigned flags = pugi::parse_default | pugi::parse_comments | pugi::parse_declaration |
                         pugi::parse_doctype | pugi::parse_pi;
  document.load_buffer(text.data(), text.size(), flags);
  pugi::xml_node root = document.document_element();
  pugi::xml_node definitions = root.child("CoordinateDefinitions");
  if (!definitions) definitions = root.append_child("CoordinateDefinitions");
  pugi::xml_node element = definitions.find_child([&](const pugi::xml_node& node) {
    return std::string(node.name()) == "Transform" &&
           transform.from == Trim(node.attribute("From").value()) &&
           transform.to == Trim(node.attribute("To").value());
  });
  if (!element) element = definitions.append_child("Transform");
  element.remove_attributes();
  element.append_attribute("From") = transform.from.c_str();
  element.append_attribute("To") = transform.to.c_str();
  std::string matrix;
  for (int i = 0; i < 16; ++i) {
    matrix += (i % 4 == 0 ? "\n        " : " ") +
              FormatFinite(transform.matrix(i / 4, i % 4), path, "Matrix");
  }
  element.append_attribute("Matrix") = matrix.c_str();
  if (transform.error_mm > 0) {
    element.append_attribute("Error") = FormatFinite(transform.error_mm, path, "Error").c_str();
  }
  if (!transform.date.empty()) element.append_attribute("Date") = transform.date.c_str();
  struct StringWriter : pugi::xml_writer {
    std::string text;
    void write(const void* data, size_t size) override {
      text.append(static_cast<const char*>(data), size);
    }
  } writer;
  document.save(writer, "  ", pugi::format_indent | pugi::format_no_declaration);
  return writer.text;
}

std::string PlusConfigurationFileWithTransform(const std::string& config_path,
                                               PlusTransformElement transform) {
  if (transform.date.empty()) transform.date = PlusDateNow();
  return PlusConfigurationWithTransform(ReadTextFile(config_path, InputKind::kXml), config_path,
                                        transform);
}

void WritePlusConfigurationWithTransform(const std::string& config_path,
                                         const PlusTransformElement& transform,
                                         const std::string& out_path) {
  WriteFileAtomically(out_path, PlusConfigurationFileWithTransform(config_path, transform));
}

}  // namespace uscal
