#include "core/io/igstk_xml.h"

#include <pugixml.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <strings.h>

#include "core/io/text_fields.h"
#include "core/io/value_checks.h"
#include "core/io/xml_text.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

bool SameName(const char* a, const char* b) { return strcasecmp(a, b) == 0; }

// "0.1538730166": fixed notation, 10 decimals (Yaniv 2011, Table 1).
std::string Fixed10(double value, const std::string& path, const std::string& what) {
  if (!std::isfinite(value)) ThrowInputError(path, 0, what + " is not finite");
  char buffer[400];
  std::snprintf(buffer, sizeof(buffer), "%.10f", value);
  return buffer;
}

// The text of a leaf element; IGSTK refuses nested elements.
std::string LeafText(const pugi::xml_node& element, const std::string& path) {
  std::string text;
  for (const pugi::xml_node& child : element.children()) {
    if (child.type() == pugi::node_element) {
      ThrowInputError(path, 0, std::string("<") + element.name() + "> contains the nested element <" +
                                   child.name() + ">");
    }
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) text += child.value();
  }
  return std::string(Trim(text));
}

struct Elements {
  pugi::xml_node description, computation_date, transformation;
};

Elements FindElements(const pugi::xml_node& root, const std::string& path) {
  Elements found;
  for (const pugi::xml_node& child : root.children()) {
    if (child.type() != pugi::node_element) continue;
    pugi::xml_node* slot = SameName(child.name(), "description")        ? &found.description
                           : SameName(child.name(), "computation_date") ? &found.computation_date
                           : SameName(child.name(), "transformation")   ? &found.transformation
                                                                        : nullptr;
    if (slot == nullptr) continue;  // unknown elements are ignored, as IGSTK does
    if (*slot) ThrowInputError(path, 0, std::string("<") + child.name() + "> given twice");
    *slot = child;
  }
  std::string missing;
  for (const auto& [node, name] : {std::pair{found.description, "description"},
                                   std::pair{found.computation_date, "computation_date"},
                                   std::pair{found.transformation, "transformation"}}) {
    if (!node) missing += std::string(missing.empty() ? "" : ", ") + "<" + name + ">";
  }
  if (!missing.empty()) ThrowInputError(path, 0, "missing element(s) " + missing);
  return found;
}

double EstimationError(const pugi::xml_node& transformation, const std::string& path) {
  for (const pugi::xml_attribute& attribute : transformation.attributes()) {
    if (!SameName(attribute.name(), "estimation_error")) continue;
    const std::optional<double> value = ParseFiniteDouble(Trim(attribute.value()));
    if (!value) {
      ThrowInputError(path, 0, std::string("estimation_error '") + attribute.value() + "' is not a number");
    }
    return *value;
  }
  ThrowInputError(path, 0, "<transformation> has no estimation_error attribute");
}

void SetTransformation(const std::vector<double>& numbers, const std::string& path, int line,
                       PrecomputedTransform* transform) {
  if (numbers.size() == 12) {
    transform->kind = PrecomputedTransform::kAffine;
    for (int i = 0; i < 12; ++i) transform->affine(i / 4, i % 4) = numbers[i];
    Eigen::Matrix4d homogeneous = Eigen::Matrix4d::Identity();
    homogeneous.topRows<3>() = transform->affine;
    ThrowIfProblem(AffineProblem(homogeneous), path, line, "<transformation> affine");
    return;
  }
  if (numbers.size() == 7) {
    transform->kind = PrecomputedTransform::kRigid;
    const Eigen::Quaterniond q(numbers[3], numbers[0], numbers[1], numbers[2]);  // w x y z
    // IGSTK's tolerance on the quaternion read from a file.
    if (std::abs(q.squaredNorm() - 1) > 0.1) {
      ThrowInputError(path, 0, "<transformation>: rigid quaternion (qx qy qz qw) has squared norm " +
                                   FormatShortest(q.squaredNorm()) + ", not within 0.1 of 1");
    }
    transform->rotation = q.normalized();
    transform->translation = Eigen::Vector3d(numbers[4], numbers[5], numbers[6]);
    for (int i = 0; i < 3; ++i) {
      ThrowIfProblem(PositionProblem(numbers[4 + i]), path, line, "<transformation> rigid t" + std::string(1, "xyz"[i]));
    }
    transform->affine << transform->rotation.toRotationMatrix(), transform->translation;
    return;
  }
  if (numbers.size() == 21) {
    ThrowInputError(path, 0, "<transformation> holds a perspective transform (21 numbers): not a calibration uscal reads");
  }
  ThrowInputError(path, 0, "<transformation> holds " + std::to_string(numbers.size()) +
                               " numbers: expected 12 (affine, 3 rows of a00 a01 a02 t0) or 7 "
                               "(rigid, qx qy qz qw tx ty tz)");
}

}  // namespace

PrecomputedTransform ParsePrecomputedTransformXml(std::string_view text, const std::string& path) {
  pugi::xml_document document;
  const pugi::xml_parse_result result =
      // UTF-8 whatever the declaration says: ReadTextFile already turned Latin-1 into UTF-8.
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    ThrowInputError(path, LineOfOffset(text, result.offset),
                    std::string("not well-formed XML: ") + result.description());
  }
  pugi::xml_node root;
  for (const pugi::xml_node& child : document.children()) {
    if (child.type() != pugi::node_element) continue;
    if (root) ThrowInputError(path, 0, std::string("a second root element <") + child.name() + ">");
    root = child;
  }
  if (!root || !SameName(root.name(), "precomputed_transform")) {
    ThrowInputError(path, 0, std::string("root element is <") + (root ? root.name() : "") +
                                 ">, expected <precomputed_transform>");
  }
  const Elements elements = FindElements(root, path);
  PrecomputedTransform transform;
  transform.description = LeafText(elements.description, path);
  transform.computation_date = LeafText(elements.computation_date, path);
  transform.estimation_error = EstimationError(elements.transformation, path);
  std::vector<double> numbers;
  const std::string body = LeafText(elements.transformation, path);
  for (const std::string_view token : SplitBlanks(body)) {
    const std::optional<double> number = ParseFiniteDouble(token);
    if (!number) {
      ThrowInputError(path, 0, "<transformation>: '" + std::string(token) + "' is not a number");
    }
    numbers.push_back(*number);
  }
  SetTransformation(numbers, path, LineOfOffset(text, elements.transformation.offset_debug()), &transform);
  return transform;
}

PrecomputedTransform ReadPrecomputedTransformXml(const std::string& path) {
  return ParsePrecomputedTransformXml(ReadTextFile(path, InputKind::kXml), path);
}

std::string PrecomputedTransformXmlText(const PrecomputedTransform& transform, const std::string& path) {
  const std::string indent = "    ";
  const std::string gap = "      ";
  std::string body;
  if (transform.kind == PrecomputedTransform::kAffine) {
    for (int row = 0; row < 3; ++row) {
      body += indent;
      for (int col = 0; col < 4; ++col) {
        body += (col > 0 ? gap : "") + Fixed10(transform.affine(row, col), path, "transformation");
      }
      body += "\n";
    }
  } else {
    const Eigen::Quaterniond& q = transform.rotation;
    const Eigen::Vector3d& t = transform.translation;
    body += indent;
    const double numbers[7] = {q.x(), q.y(), q.z(), q.w(), t.x(), t.y(), t.z()};
    for (int i = 0; i < 7; ++i) body += (i > 0 ? gap : "") + Fixed10(numbers[i], path, "transformation");
    body += "\n";
  }
  return "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
         "\n"
         "<precomputed_transform>\n"
         "\n" +
         indent + "<description>\n" + indent + EscapeXml(transform.description) + "\n" + indent +
         "</description>\n"
         "\n" +
         indent + "<computation_date>\n" + indent + EscapeXml(transform.computation_date) + "\n" +
         indent + "</computation_date>\n"
         "\n" +
         indent + "<transformation estimation_error=\"" +
         Fixed10(transform.estimation_error, path, "estimation_error") + "\">\n" + body + indent +
         "</transformation>\n"
         "\n"
         "</precomputed_transform>\n";
}

void WritePrecomputedTransformXml(const PrecomputedTransform& transform, const std::string& path) {
  WriteFileAtomically(path, PrecomputedTransformXmlText(transform, path));
}

namespace {
const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                               "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
}  // namespace

std::string IgstkDate(const std::tm& when) {
  // Not strftime's %b, which follows the locale: IGSTK files have English month names.
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%04d %s %02d %02d:%02d:%02d", when.tm_year + 1900,
                kMonths[((when.tm_mon % 12) + 12) % 12], when.tm_mday, when.tm_hour, when.tm_min,
                when.tm_sec);
  return buffer;
}

std::string IgstkDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return IgstkDate(local);
}

std::optional<std::tm> ParseIgstkDate(const std::string& text) {
  int year = 0, day = 0, hour = 0, minute = 0, second = 0;
  char month[4] = {};
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d %3s %d %d:%d:%d %c", &year, month, &day, &hour, &minute, &second,
                  &extra) != 6) {
    return std::nullopt;
  }
  for (int m = 0; m < 12; ++m) {
    if (std::string(month) != kMonths[m]) continue;
    std::tm when{};
    when.tm_year = year - 1900;
    when.tm_mon = m;
    when.tm_mday = day;
    when.tm_hour = hour;
    when.tm_min = minute;
    when.tm_sec = second;
    const bool valid = day >= 1 && day <= 31 && hour >= 0 && hour < 24 && minute >= 0 &&
                       minute < 60 && second >= 0 && second <= 60;
    return valid ? std::optional<std::tm>(when) : std::nullopt;
  }
  return std::nullopt;
}

namespace {

PrecomputedTransform CalibrationTransform(const ProbeFromImage& probe_from_image, double rms_mm,
                                          const std::string& description) {
  PrecomputedTransform transform;
  transform.description = description;
  transform.computation_date = IgstkDateNow();
  transform.estimation_error = rms_mm;
  transform.kind = PrecomputedTransform::kAffine;
  transform.affine = probe_from_image.Affine();
  return transform;
}

}  // namespace

void WriteCalibrationXml(const ProbeFromImage& probe_from_image, double rms_mm,
                         const std::string& description, const std::string& path) {
  WritePrecomputedTransformXml(CalibrationTransform(probe_from_image, rms_mm, description), path);
}

std::string CalibrationXmlText(const ProbeFromImage& probe_from_image, double rms_mm,
                               const std::string& description, const std::string& path) {
  return PrecomputedTransformXmlText(CalibrationTransform(probe_from_image, rms_mm, description), path);
}

}  // namespace uscal
