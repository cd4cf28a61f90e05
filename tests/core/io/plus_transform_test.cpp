#include "core/io/plus_transform.h"

#include <gtest/gtest.h>

#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

// A hand-made example: x of the image along -y of the probe at 0.2 mm/pixel, y of the image
// along x at 0.1 mm/pixel, the plane normal along z; origin at (10, 20, 30) mm.
PlusTransformElement Example() {
  PlusTransformElement transform;
  transform.matrix << 0, 0.1, 0, 10,
                      -0.2, 0, 0, 20,
                      0, 0, 1, 30,
                      0, 0, 0, 1;
  transform.error_mm = 0.571604;
  std::tm when{};
  when.tm_year = 2014 - 1900;
  when.tm_mon = 0;
  when.tm_mday = 2;
  when.tm_hour = 11;
  when.tm_min = 56;
  when.tm_sec = 36;
  transform.date = PlusDate(when);
  return transform;
}

TEST(PlusTransformTest, WritesTheElementOfFormats13) {
  EXPECT_EQ(Example().date, "010214_115636");
  EXPECT_EQ(PlusTransformXmlText(Example(), "mem.xml"),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<CoordinateDefinitions>\n"
            "  <Transform From=\"Image\" To=\"Probe\"\n"
            "    Matrix=\"0 0.1 0 10\n"
            "          -0.2 0 0 20\n"
            "          0 0 1 30\n"
            "          0 0 0 1\"\n"
            "    Error=\"0.571604\" Date=\"010214_115636\" />\n"
            "</CoordinateDefinitions>\n");
}

TEST(PlusTransformTest, ErrorIsWrittenOnlyWhenPositive) {
  PlusTransformElement transform = Example();
  transform.error_mm = 0;
  EXPECT_EQ(PlusTransformXmlText(transform, "mem.xml").find("Error"), std::string::npos);
}

TEST(PlusTransformTest, RoundTripsAndReadsAPlusDeviceSet) {
  const std::string path = testing::TempDir("PlusTransformRoundTrip") + "/plus.xml";
  WritePlusTransformXml(Example(), path);
  const PlusTransformElement read = ReadPlusTransformXml(path);
  EXPECT_TRUE(read.matrix == Example().matrix);
  EXPECT_EQ(read.error_mm, 0.571604);
  EXPECT_EQ(read.date, "010214_115636");
  // The example of formats.md 1.3 inside a device set, next to other transforms.
  const PlusTransformElement plus = ParsePlusTransformXml(
      "<PlusConfiguration><CoordinateDefinitions>"
      "<Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/>"
      "<Transform From=\"Image\" To=\"Probe\"\n"
      "  Matrix=\"-0.000538836 0.0744513 0.00095356 11.225\n"
      "          -0.0803396 -8.23381e-005 0.00160118 48.4359\n"
      "          0.00166894 -0.000915702 0.0773854 -0.302106\n"
      "          0 0 0 1\"\n"
      "  Error=\"0.571604\" Date=\"010214_115636\" />"
      "</CoordinateDefinitions></PlusConfiguration>",
      "device_set.xml");
  EXPECT_DOUBLE_EQ(plus.matrix(0, 1), 0.0744513);
  EXPECT_DOUBLE_EQ(plus.matrix(1, 1), -8.23381e-5);
  EXPECT_DOUBLE_EQ(plus.matrix(2, 3), -0.302106);
}

TEST(PlusTransformTest, BadInput) {
  const std::string path = testing::TempDir("PlusTransformBad") + "/bad.xml";
  auto rejected = [&](const std::string& text, const std::string& words) {
    testing::WriteBytes(path, text);
    ExpectInputError([&] { ReadPlusTransformXml(path); }, path, words);
  };
  rejected("<a><Transform From=\"Image\" To=\"Probe\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0\"/></a>",
           "Matrix: expected 16 numbers, found 15");
  rejected("<a><Transform From=\"Image\" To=\"Probe\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 x\"/></a>",
           "'x' is not a number");
  rejected("<a><Transform From=\"Probe\" To=\"Tracker\" Matrix=\"\"/></a>",
           "no <Transform From=\"Image\" To=\"Probe\"> element");
  rejected("<a><Transform", "not well-formed XML");
  // Before: a bottom row 5 5 5 5 was accepted. The line of the element is named.
  rejected("<a>\n<Transform From=\"Image\" To=\"Probe\" Matrix=\"0.1 0 0 0 0 0.1 0 0 0 0 0.1 0 5 5 5 5\"/></a>",
           ":2: <Transform> Matrix: bottom row is 5 5 5 5, not 0 0 0 1");
  rejected("<a><Transform From=\"Image\" To=\"Probe\" Matrix=\"0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1\"/></a>",
           "3x3 block is singular (all zero)");
  rejected("<a><Transform From=\"Image\" To=\"Probe\" Matrix=\"1 0 0 1e300 0 1 0 0 0 0 1 0 0 0 0 1\"/></a>",
           "translation 1e+300 mm is beyond 10 m");
}

}  // namespace
}  // namespace uscal
