#include "core/io/lines_csv.h"

#include <gtest/gtest.h>

#include <random>

#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

LineRecords RandomLines(unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(0, 800);
  std::uniform_int_distribution<int> count(0, 500);
  LineRecords lines;
  for (int frame = 0; frame < 30; ++frame) {
    LineRecord record;
    record.frame = frame;
    record.has_line = frame % 5 != 0;
    record.accepted = record.has_line && frame % 3 != 0;
    if (record.has_line) {
      record.x1 = coordinate(random);
      record.y1 = coordinate(random);
      record.x2 = coordinate(random);
      record.y2 = coordinate(random);
    }
    record.consensus = count(random);
    record.m = record.consensus + count(random);
    record.reason = record.accepted ? "" : record.has_line ? "low_consensus" : "no_edges";
    lines.push_back(record);
  }
  return lines;
}

TEST(LinesCsvTest, RoundTripsExactly) {
  const std::string dir = testing::TempDir("LinesCsvRoundTrip");
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const LineRecords lines = RandomLines(seed);
    const std::string path = dir + "/l" + std::to_string(seed) + ".csv";
    WriteLinesCsv(lines, path);
    const LineRecords read = ReadLinesCsv(path);
    ASSERT_EQ(read.size(), lines.size());
    for (size_t i = 0; i < lines.size(); ++i) {
      EXPECT_EQ(read[i].frame, lines[i].frame);
      EXPECT_EQ(read[i].accepted, lines[i].accepted);
      EXPECT_EQ(read[i].has_line, lines[i].has_line);
      EXPECT_EQ(read[i].x1, lines[i].x1);
      EXPECT_EQ(read[i].y1, lines[i].y1);
      EXPECT_EQ(read[i].x2, lines[i].x2);
      EXPECT_EQ(read[i].y2, lines[i].y2);
      EXPECT_EQ(read[i].consensus, lines[i].consensus);
      EXPECT_EQ(read[i].m, lines[i].m);
      EXPECT_EQ(read[i].reason, lines[i].reason);
    }
  }
}

TEST(LinesCsvTest, WritesTheHeaderOfTheContract) {
  const std::string text = LinesCsvText(RandomLines(1), "mem.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,accepted,x1,y1,x2,y2,consensus,m,reason");
  // Frame 0 has no line: empty ends.
  const std::string row1 = text.substr(text.find('\n') + 1);
  EXPECT_EQ(row1.rfind("0,0,,,,,", 0), 0u) << row1;
}

class LinesCsvBadInputTest : public ::testing::Test {
 protected:
  void ExpectRejected(const std::string& content, const std::string& words) {
    const std::string path = testing::TempDir("LinesCsvBadInput") + "/bad.csv";
    testing::WriteBytes(path, content);
    ExpectInputError([&] { ReadLinesCsv(path); }, path, words);
  }
  const std::string header_ = "frame,accepted,x1,y1,x2,y2,consensus,m,reason\n";
};

TEST_F(LinesCsvBadInputTest, EveryKindOfBrokenRow) {
  ExpectRejected("frame,accepted,x1,y1,x2,consensus,m,reason\n", "missing column y2");
  ExpectRejected(header_ + "0,1,1,2,3,4,5,6,\n1,1,1,2,3\n", ":3: 5 cells but the header has 9");
  ExpectRejected(header_ + "0,1,1,2,3,x,5,6,\n", ":2: column y2: 'x' is not a finite number");
  ExpectRejected(header_ + "0,yes,1,2,3,4,5,6,\n", ":2: column accepted: expected 1 or 0, found 'yes'");
  ExpectRejected(header_ + "0,0,1,,3,4,5,6,no_edges\n", "all be numbers or all be empty");
  ExpectRejected(header_ + "0,1,,,,,5,6,\n", "accepted is 1 but the line's ends are empty");
  ExpectRejected(header_ + "-3,0,,,,,5,6,no_edges\n", "column frame: -3 is not a frame index");
  ExpectRejected(header_ + "0,0,,,,,-5,6,no_edges\n", "column consensus: -5 is not a count");
  ExpectRejected(header_ + "0,0,,,,,5,1.5,no_edges\n", "column m: '1.5' is not an integer");
  ExpectRejected("", "no header line");
}

}  // namespace
}  // namespace uscal
