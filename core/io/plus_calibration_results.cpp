#include "core/io/plus_calibration_results.h"

#include <pugixml.hpp>

#include "core/io/text_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {
namespace {

class ResultsParser {
 public:
  ResultsParser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& what) const {
    ThrowInputError(path_, LineOfOffset(text_, node.offset_debug()),
                    "<" + std::string(node.name()) + "> " + what);
  }

  std::vector<double> Numbers(const pugi::xml_node& node, const char* attribute,
                              size_t count) const {
    const pugi::xml_attribute value = node.attribute(attribute);
    if (!value) Fail(node, std::string(attribute) + ": missing");
    const std::vector<std::string_view> tokens = SplitBlanks(value.value());
    if (tokens.size() != count) {
      Fail(node, std::string(attribute) + ": expected " + std::to_string(count) +
                     " numbers, found " + std::to_string(tokens.size()));
    }
    std::vector<double> numbers;
    for (const std::string_view token : tokens) {
      const std::optional<double> number = ParseFiniteDouble(token);
      if (!number)
        Fail(node, std::string(attribute) + ": '" + std::string(token) + "' is not a number");
      numbers.push_back(*number);
    }
    return numbers;
  }

  double Number(const pugi::xml_node& node, const char* attribute) const {
    return Numbers(node, attribute, 1)[0];
  }

  Eigen::Matrix4d Matrix(const pugi::xml_node& node, const char* attribute) const {
    const std::vector<double> numbers = Numbers(node, attribute, 16);
    Eigen::Matrix4d matrix;
    for (int i = 0; i < 16; ++i) matrix(i / 4, i % 4) = numbers[i];
    return matrix;
  }

  Eigen::Vector2d Pixel(const pugi::xml_node& point) const {
    // PLUS writes "u v 0".
    const std::vector<double> numbers = Numbers(point, "Position", 3);
    return {numbers[0], numbers[1]};
  }

  void ReadPose(const pugi::xml_node& tracked, const std::string& name,
                std::optional<Eigen::Matrix4d>* pose) const {
    std::optional<Eigen::Matrix4d> matrix;
    std::string status = "OK";
    for (const pugi::xml_node field : tracked.children("CustomFrameField")) {
      const std::string field_name = field.attribute("Name").value();
      if (field_name == name) matrix = Matrix(field, "Value");
      if (field_name == name + "Status") status = field.attribute("Value").value();
    }
    if (matrix && status == "OK") *pose = matrix;
  }

  PlusResultsFrame Frame(const pugi::xml_node& node) const {
    PlusResultsFrame frame;
    const std::optional<long long> index = ParseInteger(Trim(node.attribute("Index").value()));
    if (!index || *index < 0)
      Fail(node,
           std::string("Index '") + node.attribute("Index").value() + "' is not a frame index");
    frame.index = static_cast<int>(*index);
    frame.status = node.attribute("SegmentationStatus").value();
    if (frame.status.empty()) Fail(node, "SegmentationStatus: missing");
    if (frame.status == "OK") {
      for (const pugi::xml_node point : node.child("SegmentedPoints").children("Point")) {
        const std::string wire = point.attribute("WireName").value();
        if (wire.empty()) Fail(point, "WireName: missing");
        frame.dots.push_back({wire, Pixel(point)});
      }
    }
    if (const pugi::xml_node tracked = node.child("TrackedFrame")) {
      ReadPose(tracked, "ProbeToTrackerTransform", &frame.tracker_from_probe);
      ReadPose(tracked, "ReferenceToTrackerTransform", &frame.tracker_from_reference);
      if (tracked.attribute("Timestamp")) frame.timestamp = Number(tracked, "Timestamp");
    }
    return frame;
  }

  std::vector<PlusResultsFrame> Frames(const pugi::xml_node& data) const {
    std::vector<PlusResultsFrame> frames;
    for (const pugi::xml_node node : data.children("Frame")) frames.push_back(Frame(node));
    return frames;
  }

  PlusCalibrationResults Parse() const {
    pugi::xml_document document;
    const pugi::xml_parse_result parsed = document.load_buffer(text_.data(), text_.size());
    if (!parsed) {
      ThrowInputError(path_, LineOfOffset(text_, parsed.offset),
                      std::string("not well-formed XML: ") + parsed.description());
    }
    const pugi::xml_node root = document.child("ProbeCalibrationResult");
    if (!root)
      ThrowInputError(path_, 0,
                      "no <ProbeCalibrationResult> root: not a PLUS calibration results file");
    PlusCalibrationResults results;
    const pugi::xml_node transform =
        root.child("CalibrationResults").find_child_by_attribute("Transform", "From", "Image");
    if (!transform || std::string(transform.attribute("To").value()) != "Probe") {
      ThrowInputError(path_, 0,
                      "<CalibrationResults> has no <Transform From=\"Image\" To=\"Probe\">");
    }
    results.probe_from_image = Matrix(transform, "Matrix");
    const pugi::xml_node report = root.child("ErrorReport");
    if (const pugi::xml_node stats = report.child("ReprojectionError3DStatistics")) {
      results.validation_mean_mm = Number(stats, "ValidationMeanMm");
      results.validation_std_mm = Number(stats, "ValidationStdDevMm");
      results.calibration_mean_mm = Number(stats, "CalibrationMeanMm");
      results.calibration_std_mm = Number(stats, "CalibrationStdDevMm");
    }
    for (const pugi::xml_node wire :
         report.child("ReprojectionError2DStatistics").children("Wire")) {
      PlusWireError2d error;
      error.wire = wire.attribute("Name").value();
      const std::vector<double> mean = Numbers(wire, "ValidationMeanPx", 2);
      const std::vector<double> std = Numbers(wire, "ValidationStdDevPx", 2);
      error.validation_mean_px = {mean[0], mean[1]};
      error.validation_std_px = {std[0], std[1]};
      results.wire_errors_2d.push_back(error);
    }
    results.calibration_frames = Frames(report.child("CalibrationData"));
    results.validation_frames = Frames(report.child("ValidationData"));
    if (results.calibration_frames.empty() && results.validation_frames.empty()) {
      ThrowInputError(path_, 0,
                      "<ErrorReport> has no <CalibrationData> or <ValidationData> frames");
    }
    return results;
  }

 private:
  std::string_view text_;
  const std::string& path_;
};

}  // namespace

PlusCalibrationResults ParsePlusCalibrationResults(std::string_view text, const std::string& path) {
  return ResultsParser(text, path).Parse();
}

PlusCalibrationResults ReadPlusCalibrationResults(const std::string& path) {
  return ParsePlusCalibrationResults(ReadTextFile(path, InputKind::kXml), path);
}

int CountSegmentedFrames(const std::vector<PlusResultsFrame>& frames) {
  int count = 0;
  for (const PlusResultsFrame& frame : frames) count += frame.segmented() ? 1 : 0;
  return count;
}

TrackedPoints PlusResultsPoints(const std::vector<PlusResultsFrame>& frames,
                                const std::optional<Eigen::Matrix4d>& reference_from_phantom) {
  TrackedPoints points;
  for (const PlusResultsFrame& frame : frames) {
    if (!frame.segmented() || !frame.tracker_from_probe) continue;
    for (const PlusSegmentedDot& dot : frame.dots) {
      TrackedPoint point;
      point.frame = frame.index;
      point.label = dot.wire;
      point.u = dot.pixel.x();
      point.v = dot.pixel.y();
      point.tracker_from_probe = *frame.tracker_from_probe;
      if (reference_from_phantom && frame.tracker_from_reference) {
        point.tracker_from_phantom = *frame.tracker_from_reference * *reference_from_phantom;
      }
      points.push_back(point);
    }
  }
  return points;
}

}  // namespace uscal
