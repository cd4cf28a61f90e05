#include "core/util/printable.h"

#include <gtest/gtest.h>

namespace uscal {
namespace {

TEST(PrintableTest, PlainNamesPassUnchanged) {
  EXPECT_EQ(EscapeUnprintable("ProbeToReference"), "ProbeToReference");
  EXPECT_EQ(EscapeUnprintable("Image_Reference 1.5"), "Image_Reference 1.5");
}

TEST(PrintableTest, TerminalEscapeSequencesAreWrittenAsHex) {
  const std::string title = "Probe\x1b]0;owned\x07";
  const std::string escaped = EscapeUnprintable(title);
  EXPECT_EQ(escaped, "Probe\\x1b]0;owned\\x07");
  for (const char c : escaped) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << static_cast<int>(c);
  EXPECT_EQ(EscapeUnprintable("a\nb\rc\x7f"), "a\\x0ab\\x0dc\\x7f");
}

TEST(PrintableTest, HighBytesAndBackslashesStayUnambiguous) {
  EXPECT_EQ(EscapeUnprintable("\xe9t\xc3\xa9"), "\\xe9t\\xc3\\xa9");
  EXPECT_EQ(EscapeUnprintable("a\\x1b"), "a\\\\x1b");  // not confused with an escaped ESC
  EXPECT_EQ(EscapeUnprintable(std::string("a\0b", 3)), "a\\x00b");
}

}  // namespace
}  // namespace uscal
