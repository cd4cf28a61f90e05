#include "core/evaluation/distances_csv.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/util/errors.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(DistancesCsvTest, ReadsColumnsByNameWithCommentsAndCrLf) {
  const std::vector<KnownDistance> d = ParseDistancesCsv(
      "# pins of Prager et al. 1998 Fig. 10\r\n"
      "distance_mm, note ,label_a,label_b\r\n"
      "\r\n"
      "100.02,measured,pin1,pin2\r\n"
      "# a comment between rows\n"
      "99.5,,pin2,pin3\n",
      "DIST.csv");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].label_a, "pin1");
  EXPECT_EQ(d[0].label_b, "pin2");
  EXPECT_DOUBLE_EQ(d[0].distance_mm, 100.02);
  EXPECT_EQ(d[0].origin, "DIST.csv:4");
  EXPECT_EQ(d[1].label_a, "pin2");
  EXPECT_DOUBLE_EQ(d[1].distance_mm, 99.5);
}

TEST(DistancesCsvTest, ReadsAFile) {
  const std::string path = testing::TempDir("DistancesCsvTest") + "/dist.csv";
  std::ofstream(path) << "label_a,label_b,distance_mm\na,b,100\n";
  EXPECT_EQ(ReadDistancesCsv(path).size(), 1u);
  EXPECT_THROW(ReadDistancesCsv(path + ".missing"), InputError);
}

// Each malformed input gives one InputError naming the file (and line) and the problem.
struct BadInput {
  const char* text;
  const char* expected;  // part of the message
};

class DistancesCsvBadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(DistancesCsvBadInputTest, OneClearLine) {
  try {
    ParseDistancesCsv(GetParam().text, "DIST.csv");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind("DIST.csv", 0), 0u) << message;
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, DistancesCsvBadInputTest,
    ::testing::Values(BadInput{"", "empty file"}, BadInput{"# only a comment\n", "empty file"},
                      BadInput{"label_a,label_b,distance_mm\n", "no distances"},
                      BadInput{"label_a,label_b\na,b\n", "missing column 'distance_mm'"},
                      BadInput{"label_a,distance_mm\na,5\n", "missing column 'label_b'"},
                      BadInput{"label_a,label_b,distance_mm\na,b,abc\n", ":2: column distance_mm"},
                      BadInput{"label_a,label_b,distance_mm\na,b,100mm\n", "'100mm'"},
                      BadInput{"label_a,label_b,distance_mm\na,b,-3\n", "positive"},
                      BadInput{"label_a,label_b,distance_mm\na,b,0\n", "positive"},
                      BadInput{"label_a,label_b,distance_mm\na,b,inf\n", "positive"},
                      BadInput{"label_a,label_b,distance_mm\na,b,nan\n", "positive"},
                      BadInput{"label_a,label_b,distance_mm\na,b,1e999\n", "positive"},
                      BadInput{"label_a,label_b,distance_mm\na,b,\n", "column distance_mm"},
                      BadInput{"label_a,label_b,distance_mm\na,b\n", ":2: expected 3 fields"},
                      BadInput{"label_a,label_b,distance_mm\na,b,1,2\n", "expected 3 fields"},
                      BadInput{"label_a,label_b,distance_mm\n,b,1\n", "must not be empty"},
                      BadInput{"label_a,label_b,distance_mm\na,a,1\n", "paired with itself"},
                      BadInput{"label_a,label_b,distance_mm\na,b,1\nb,a,2\n",
                               ":3: the pair b-a is given twice (also line 2)"},
                      BadInput{"label_a,label_b,distance_mm\n\"a\",b,1\n", "quoted"}),
    [](const ::testing::TestParamInfo<BadInput>& case_info) {
      return "Case" + std::to_string(case_info.index);
    });

}  // namespace
}  // namespace uscal
