// No user-facing text names a paper by "seed" (our word for the spec files, which a user or
// an auditor does not have): every string literal of ui/, app/ and core/ (the report
// writers, error messages, the CLI's help) cites papers by authors and year
// (docs/references.md). Comments are not user-facing and are not read here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace uscal {
namespace {

namespace fs = std::filesystem;

// The string literals of C++ source `text` with their line numbers, comments skipped.
std::vector<std::pair<int, std::string>> StringLiterals(const std::string& text) {
  std::vector<std::pair<int, std::string>> literals;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      --i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i) {
        line += text[i] == '\n';
      }
      ++i;
    } else if (c == '\'') {
      for (++i; i < text.size() && text[i] != '\''; ++i) i += text[i] == '\\';
    } else if (c == '"') {
      std::string literal;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') literal += text[i++];
        literal += text[i];
      }
      literals.push_back({line, literal});
    }
  }
  return literals;
}

TEST(UserTextTest, TheLiteralReaderSkipsCommentsAndFindsStrings) {
  const auto literals = StringLiterals(
      "// \"seed 000\" in a comment\nconst char* a = \"one \\\"two\\\"\"; /* \"x\"\n */ "
      "char q = '\"';\nf(\"seed 001\");\n");
  ASSERT_EQ(literals.size(), 2u);
  EXPECT_EQ(literals[0].second, "one \\\"two\\\"");
  EXPECT_EQ(literals[1], std::make_pair(4, std::string("seed 001")));
}

TEST(UserTextTest, NoUserFacingStringMentionsASeed) {
  const std::regex seed(R"(\bseeds? 00[0-9]|seeds?/)", std::regex::icase);
  std::vector<std::string> found;
  for (const char* folder : {"ui", "app", "core"}) {
    const fs::path root = fs::path(USCAL_SOURCE_DIR) / folder;
    ASSERT_TRUE(fs::is_directory(root)) << root;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".cpp" && extension != ".h") continue;
      std::ifstream file(entry.path());
      std::stringstream text;
      text << file.rdbuf();
      for (const auto& [line, literal] : StringLiterals(text.str())) {
        if (std::regex_search(literal, seed)) {
          found.push_back(fs::relative(entry.path(), USCAL_SOURCE_DIR).string() + ":" +
                          std::to_string(line) + ": \"" + literal + "\"");
        }
      }
    }
  }
  std::string list;
  for (const std::string& f : found) list += "\n  " + f;
  EXPECT_TRUE(found.empty()) << found.size()
                             << " user-facing strings cite a seed; cite the paper by authors "
                                "and year (docs/references.md):"
                             << list;
}

}  // namespace
}  // namespace uscal
