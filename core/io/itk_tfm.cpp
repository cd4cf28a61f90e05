#include "core/io/itk_tfm.h"

#include <vector>

#include "core/io/itk_transform_types.h"
#include "core/io/text_fields.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

constexpr std::string_view kSceneMarker = "#uscal slicer-scene:";

std::vector<double> Numbers(std::string_view value, size_t count, const std::string& key, int line,
                            const std::string& path) {
  const std::vector<std::string_view> tokens = SplitBlanks(value);
  if (tokens.size() != count) {
    ThrowInputError(path, line,
                    key + ": expected " + std::to_string(count) + " numbers, found " +
                        std::to_string(tokens.size()));
  }
  std::vector<double> numbers;
  for (const std::string_view token : tokens) {
    const std::optional<double> number = ParseFiniteDouble(token);
    if (!number)
      ThrowInputError(path, line, key + ": '" + std::string(token) + "' is not a number");
    numbers.push_back(*number);
  }
  return numbers;
}

// One "#Transform N" block as read so far.
struct TextTransform {
  std::string type;
  int line = 0;
  std::vector<double> parameters, fixed;
};

}  // namespace

std::string ItkTfmText(const Matrix34& resampling, std::optional<SlicerScene> scene,
                       const std::string& path) {
  std::string parameters;
  for (int i = 0; i < 9; ++i) {
    parameters += " " + FormatFinite(resampling(i / 3, i % 3), path, "Parameters");
  }
  for (int i = 0; i < 3; ++i)
    parameters += " " + FormatFinite(resampling(i, 3), path, "Parameters");
  std::string text = "#Insight Transform File V1.0\n";
  if (scene) {
    text += std::string(kSceneMarker) + " " + SlicerSceneName(*scene) + "\n";
  }
  return text + "#Transform 0\nTransform: AffineTransform_double_3_3\nParameters:" + parameters +
         "\nFixedParameters: 0 0 0\n";
}

ItkAffineFile ParseItkTfm(std::string_view text, const std::string& path) {
  ItkAffineFile file;
  std::vector<TextTransform> transforms;
  int line_number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = Trim(text.substr(start, end - start));
    start = end + 1;
    if (++line_number == 1 && line.rfind("#Insight Transform File", 0) != 0) {
      ThrowInputError(path, 1, "not an ITK transform file (no '#Insight Transform File' line)");
    }
    if (line.rfind(kSceneMarker, 0) == 0) {
      SlicerScene scene = SlicerScene::kPlus;
      const std::string name(Trim(line.substr(kSceneMarker.size())));
      if (!ParseSlicerScene(name, &scene)) {
        ThrowInputError(path, line_number, "slicer-scene '" + name + "': expected plus or ras");
      }
      file.scene = scene;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos)
      ThrowInputError(path, line_number, "expected 'Key: value'");
    const std::string key(Trim(line.substr(0, colon)));
    const std::string_view value = Trim(line.substr(colon + 1));
    if (key == "Transform") {
      transforms.push_back({std::string(value), line_number, {}, {}});
      continue;
    }
    if (transforms.empty()) ThrowInputError(path, line_number, key + " before any Transform line");
    TextTransform& current = transforms.back();
    if (key == "Parameters") {
      const size_t count = IsItkCompositeType(current.type) ? 0 : 12;
      current.parameters = Numbers(value, count, key, line_number, path);
    } else if (key == "FixedParameters") {
      current.fixed =
          Numbers(value, IsItkCompositeType(current.type) ? 0 : 3, key, line_number, path);
    } else {
      ThrowInputError(path, line_number, "unknown key " + key);
    }
  }
  if (line_number == 0) ThrowInputError(path, 0, "empty file");
  std::vector<ItkTransformRecord> records;
  for (const TextTransform& t : transforms) {
    records.push_back({t.type, t.line, t.parameters, t.fixed, ""});
  }
  file.resampling = SingleItkAffine(records, path);
  return file;
}

}  // namespace uscal
