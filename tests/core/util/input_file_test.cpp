#include "core/util/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <vector>

#include "core/util/errors.h"
#include "core/util/log.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(InputFileTest, RefusesWhatIsNotARegularFileAndSaysWhy) {
  const std::string dir = testing::TempDir("InputFileTest_NotRegular");
  const std::string fifo = dir + "/pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO would block a plain open() forever; the check must refuse it without opening it.
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(fifo); }), fifo + ": is a FIFO (pipe), not a file");
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(dir); }), dir + ": is a directory, not a file");
  EXPECT_EQ(ErrorOf([&] { ReadTextFile("/dev/zero", InputKind::kCsv); }),
            "/dev/zero: is a device, not a file");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile("/dev/urandom"); }),
            "/dev/urandom: is a device, not a file");
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(dir + "/absent.json"); }),
            dir + "/absent.json: cannot open file: no such file");
}

TEST(InputFileTest, SizeCapIsCheckedBeforeReadingAndCanBeRaised) {
  const std::string path = testing::TempDir("InputFileTest_Cap") + "/big.json";
  Write(path, std::string(2'000'001, ' '));
  SetInputSizeLimitOverride(1'000'000);
  EXPECT_EQ(
      ErrorOf([&] { ReadTextFile(path); }),
      path + ": is 3 MB, more than the 1 MB a JSON file may have (raise it with --max-input-mb)");
  SetInputSizeLimitOverride(3'000'000);
  EXPECT_EQ(ReadTextFile(path).size(), 2'000'001u);
  SetInputSizeLimitOverride(0);
  EXPECT_EQ(InputSizeLimit(InputKind::kCsv), 256'000'000u);
  EXPECT_EQ(InputSizeLimit(InputKind::kXml), 16'000'000u);
  EXPECT_EQ(InputSizeLimit(InputKind::kBinary), 0u);
}

TEST(InputFileTest, ByteOrderMarkIsDroppedAndNulIsRefusedWithItsLine) {
  const std::string dir = testing::TempDir("InputFileTest_Bom");
  Write(dir + "/bom.csv",
        "\xEF\xBB\xBF"
        "frame,u\n1,2\n");
  EXPECT_EQ(ReadTextFile(dir + "/bom.csv"), "frame,u\n1,2\n");
  Write(dir + "/nul.csv", std::string("a\nb\nc\0d\n", 8));
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(dir + "/nul.csv"); }),
            dir + "/nul.csv:3: binary data (a NUL byte) in a text file");
}

TEST(InputFileTest, Latin1IsConvertedToUtf8WithOneWarningNamingTheLine) {
  const std::string path = testing::TempDir("InputFileTest_Latin1") + "/points.csv";
  Write(path, "label\nok\nZ\xFCrich wire\n");
  std::vector<std::string> warnings;
  const LogSink previous = SetLogSink([&](LogLevel level, const std::string& line) {
    if (level == LogLevel::kWarning) warnings.push_back(line);
  });
  const std::string text = ReadTextFile(path);
  SetLogSink(previous);
  EXPECT_EQ(text, "label\nok\nZ\xC3\xBCrich wire\n");
  EXPECT_EQ(FirstInvalidUtf8(text), std::string::npos);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind(path + ":3: not UTF-8; read as Latin-1", 0), 0u) << warnings[0];
}

TEST(InputFileTest, Utf8ValidatorRefusesOverlongSurrogatesAndTruncation) {
  EXPECT_EQ(FirstInvalidUtf8("plain \xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"), std::string::npos);
  EXPECT_EQ(FirstInvalidUtf8("ab\xC0\xAF"), 2u);         // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8("a\xED\xA0\x80"), 1u);      // surrogate U+D800
  EXPECT_EQ(FirstInvalidUtf8("a\xF4\x90\x80\x80"), 1u);  // beyond U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8("abc\xE2\x82"), 3u);        // cut in the middle
  EXPECT_EQ(FirstInvalidUtf8("\xFF"), 0u);
}

}  // namespace
}  // namespace uscal
