// Inputs that once broke a parser (tests/core/io/regressions/README.md): each must read, or
// fail with one InputError line naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "core/io/igstk_xml.h"
#include "core/io/lines_csv.h"
#include "core/io/phantom_json.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

const std::map<std::string, std::function<void(const std::string&)>>& Readers() {
  static const std::map<std::string, std::function<void(const std::string&)>> readers = {
      {"metafile_", [](const std::string& path) { ReadSequenceMetafile(path); }},
      {"points_", [](const std::string& path) { ReadPointsCsv(path); }},
      {"lines_", [](const std::string& path) { ReadLinesCsv(path); }},
      {"phantom_", [](const std::string& path) { ReadPhantomDefinition(path); }},
      {"igstk_", [](const std::string& path) { ReadPrecomputedTransformXml(path); }},
  };
  return readers;
}

TEST(RegressionInputsTest, EveryFileReadsOrFailsWithOneLine) {
  const std::filesystem::path dir = std::filesystem::path(USCAL_SOURCE_DIR) / "tests/core/io/regressions";
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    const auto reader = std::find_if(Readers().begin(), Readers().end(), [&](const auto& r) {
      return name.rfind(r.first, 0) == 0;
    });
    ASSERT_NE(reader, Readers().end()) << name << ": name must start with the parser's prefix";
    ++inputs;
    try {
      reader->second(entry.path().string());
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << name << ": " << message;
      EXPECT_NE(message.find(name), std::string::npos) << name << ": " << message;
    }
  }
  EXPECT_GT(inputs, 0) << "no regression inputs in " << dir;
}

}  // namespace
}  // namespace uscal
