#include "core/io/points_csv.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

TrackedPoints RandomPoints(unsigned seed, bool phantom, bool tip) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> number(-1000, 1000);
  TrackedPoints points;
  for (int i = 0; i < 20; ++i) {
    TrackedPoint point;
    point.frame = i % 3 == 0 ? -1 : i;
    point.label = i % 4 == 0 ? "" : i % 4 == 1 ? "x" : i % 4 == 2 ? "wire, \"left\"" : " padded ";
    point.u = number(random);
    point.v = number(random);
    point.tracker_from_probe = testing::RandomRigidPose(random, 1000);
    if (phantom && i % 2 == 0) point.tracker_from_phantom = testing::RandomRigidPose(random, 1000);
    if (tip && i % 3 != 1) point.tip_in_tracker = Eigen::Vector3d(number(random), number(random), number(random));
    points.push_back(point);
  }
  return points;
}

void ExpectSamePoints(const TrackedPoints& a, const TrackedPoints& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].frame, b[i].frame);
    EXPECT_EQ(a[i].label, b[i].label);
    EXPECT_EQ(a[i].u, b[i].u);
    EXPECT_EQ(a[i].v, b[i].v);
    EXPECT_TRUE(a[i].tracker_from_probe == b[i].tracker_from_probe);
    ASSERT_EQ(a[i].tracker_from_phantom.has_value(), b[i].tracker_from_phantom.has_value());
    if (a[i].tracker_from_phantom) {
      EXPECT_TRUE(*a[i].tracker_from_phantom == *b[i].tracker_from_phantom);
    }
    ASSERT_EQ(a[i].tip_in_tracker.has_value(), b[i].tip_in_tracker.has_value());
    if (a[i].tip_in_tracker) {
      EXPECT_TRUE(*a[i].tip_in_tracker == *b[i].tip_in_tracker);
    }
  }
}

TEST(PointsCsvTest, RoundTripsExactlyWithAndWithoutOptionalColumns) {
  const std::string dir = testing::TempDir("PointsCsvRoundTrip");
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const TrackedPoints points = RandomPoints(seed, seed % 2 == 0, seed % 4 < 2);
    const std::string path = dir + "/p" + std::to_string(seed) + ".csv";
    WritePointsCsv(points, path);
    ExpectSamePoints(points, ReadPointsCsv(path));
  }
}

TEST(PointsCsvTest, ColumnsByNameInAnyOrderWithCommentsAndUnknownColumns) {
  std::string text = "# clicked by hand\n\nv,note,u";
  for (int i = 23; i >= 0; --i) {
    if (i % 10 < 4) text += ",ProbeToTracker_" + std::to_string(i / 10) + std::to_string(i % 10);
  }
  text += "\n2.5,hello,1.25";
  // A rigid pose: identity rotation, translation (3, 13, 23).
  for (int i = 23; i >= 0; --i) {
    if (i % 10 < 4) text += "," + std::to_string(i % 10 == 3 ? i : i / 10 == i % 10 ? 1 : 0);
  }
  text += "\n# the end\n";
  const TrackedPoints points = ParsePointsCsv(text, "mem.csv");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].u, 1.25);
  EXPECT_EQ(points[0].v, 2.5);
  EXPECT_EQ(points[0].frame, -1);
  EXPECT_EQ(points[0].label, "");
  EXPECT_EQ(points[0].tracker_from_probe(1, 1), 1);
  EXPECT_EQ(points[0].tracker_from_probe(1, 2), 0);
  EXPECT_EQ(points[0].tracker_from_probe(2, 3), 23);
  EXPECT_EQ(points[0].tracker_from_probe(3, 3), 1);
  EXPECT_FALSE(points[0].tracker_from_phantom);
}

class PointsCsvBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("PointsCsvBadInput");
    WritePointsCsv(RandomPoints(3, true, true), dir_ + "/good.csv");
    good_ = ReadWholeFile(dir_ + "/good.csv");
  }
  void ExpectRejected(const std::string& content, const std::string& words) {
    const std::string path = dir_ + "/bad" + std::to_string(count_++) + ".csv";
    testing::WriteBytes(path, content);
    ExpectInputError([&] { ReadPointsCsv(path); }, path, words);
  }
  std::string Header() const { return good_.substr(0, good_.find('\n')); }
  std::string dir_, good_;
  int count_ = 0;
};

TEST_F(PointsCsvBadInputTest, MissingColumns) {
  std::string no_u = good_;
  no_u.replace(no_u.find(",u,"), 3, ",w,");
  ExpectRejected(no_u, "missing column u");
  std::string no_pose = good_;
  no_pose.replace(no_pose.find("ProbeToTracker_13"), 17, "ProbeToTracker_99");
  ExpectRejected(no_pose, "missing column(s) ProbeToTracker_13");
  ExpectRejected("frame,u,v\n1,2,3\n", "missing columns ProbeToTracker_00 ... ProbeToTracker_23");
  std::string half_tip = good_;
  half_tip.replace(half_tip.find("TipInTracker_y"), 14, "TipInTracker_q");
  ExpectRejected(half_tip, "missing column(s) TipInTracker_y");
}

TEST_F(PointsCsvBadInputTest, NonNumbersNameFileLineAndColumn) {
  const size_t row2 = good_.find('\n') + 1;
  std::string bad = good_;
  // Row 2 of the file: frame,label,u,...  -> replace u by text.
  const size_t u_start = bad.find(',', bad.find(',', row2) + 1) + 1;
  bad.replace(u_start, bad.find(',', u_start) - u_start, "abc");
  ExpectRejected(bad, ":2: column u: 'abc' is not a finite number");
  std::string bad_frame = good_;
  bad_frame.replace(row2, 0, "x");
  ExpectRejected(bad_frame, ":2: column frame:");
  // Point 0 has a tip: leaving only its z empty is an error.
  std::string partial = good_;
  const size_t last_comma = partial.rfind(',', partial.find('\n', row2));
  partial.replace(last_comma + 1, partial.find('\n', row2) - last_comma - 1, "");
  ExpectRejected(partial, ":2: column TipInTracker_z: '' is not a finite number");
}

TEST_F(PointsCsvBadInputTest, TruncatedOrEmptyFilesAndBrokenRows) {
  ExpectRejected(good_.substr(0, good_.size() / 2), "cells but the header has");
  ExpectRejected("", "no header line");
  ExpectRejected("# only a comment\n", "no header line");
  ExpectRejected(Header() + "\n\"unterminated,1,2\n", "unterminated quote");
  ExpectRejected("u,v,u\n", "column u appears twice");
  ExpectRejected("u,,v\n", "header column 2 has no name");
  ExpectInputError([&] { ReadPointsCsv(dir_ + "/absent.csv"); }, dir_ + "/absent.csv", "cannot open");
}

// Numbers that parse but mean nothing are refused where they are read, naming the file, the
// line and the column (before: 1e300 printed a screen of inf/NaN, then blamed the output).
TEST_F(PointsCsvBadInputTest, AbsurdNumbersNameFileLineAndColumn) {
  const TrackedPoints points = RandomPoints(5, true, true);
  auto with = [&](const std::function<void(TrackedPoint*)>& change) {
    TrackedPoints changed = points;
    change(&changed[0]);
    return PointsCsvText(changed, "x.csv");
  };
  ExpectRejected(with([](TrackedPoint* p) { p->u = 1e300; }), ":2: column u: 1e+300 px is beyond 100,000 pixels");
  ExpectRejected(with([](TrackedPoint* p) { p->v = -250000; }), ":2: column v: -250000 px is beyond");
  ExpectRejected(with([](TrackedPoint* p) { p->tracker_from_probe(0, 3) = 1e300; }),
                 ":2: column ProbeToTracker_03: 1e+300 mm is beyond 10 m");
  ExpectRejected(with([](TrackedPoint* p) { p->tracker_from_probe.topLeftCorner<3, 3>().setZero(); }),
                 ":2: columns ProbeToTracker_00 ... ProbeToTracker_23: rotation block is not orthonormal");
  ExpectRejected(with([](TrackedPoint* p) { p->tracker_from_probe.topLeftCorner<3, 3>() *= 2; }),
                 "rotation block is not orthonormal");
  ExpectRejected(with([](TrackedPoint* p) { p->tracker_from_probe.row(2) *= -1; }), "is a reflection");
  ExpectRejected(with([](TrackedPoint* p) { (*p->tracker_from_phantom)(2, 3) = -11000; }),
                 ":2: column PhantomToTracker_23: -11000 mm is beyond 10 m");
  ExpectRejected(with([](TrackedPoint* p) { (*p->tip_in_tracker)[1] = 2e4; }),
                 ":2: column TipInTracker_y: 20000 mm is beyond 10 m");
}

// Before: a header-only file reached the calibration and gave exit 3 without naming the file.
TEST_F(PointsCsvBadInputTest, HeaderOnlyIsRefusedNamingTheFile) {
  ExpectRejected(Header() + "\n", "no points: the file has a header but no rows");
  ExpectRejected("\xEF\xBB\xBF" + Header() + "\n# nothing\n", "no points");
}

// Before: a BOM glued itself to the first column's name, so "frame" was lost ("frames: 0
// distinct") and every point counted as a frame of its own.
TEST(PointsCsvTextTest, ByteOrderMarkKeepsTheFirstColumn) {
  const std::string dir = testing::TempDir("PointsCsvBom");
  const TrackedPoints points = RandomPoints(2, false, false);
  testing::WriteBytes(dir + "/bom.csv", "\xEF\xBB\xBF" + PointsCsvText(points, "bom.csv"));
  ExpectSamePoints(points, ReadPointsCsv(dir + "/bom.csv"));
}

// Before: a Latin-1 label went on as invalid UTF-8 and the JSON writer of evaluate failed
// with "internal error: incomplete UTF-8 string". Now it is read as Latin-1, in UTF-8.
TEST(PointsCsvTextTest, Latin1LabelIsReadAsUtf8) {
  const std::string dir = testing::TempDir("PointsCsvLatin1");
  TrackedPoints points = RandomPoints(4, false, false);
  points[0].label = "Z\xFCrich";
  testing::WriteBytes(dir + "/latin1.csv", PointsCsvText(points, "latin1.csv"));
  const TrackedPoints read = ReadPointsCsv(dir + "/latin1.csv");
  EXPECT_EQ(read[0].label, "Z\xC3\xBCrich");
}

TEST(PointsCsvTextTest, StreamedReadGivesThePointsOfTheWholeRead) {
  const std::string dir = testing::TempDir("PointsCsvStream");
  const TrackedPoints points = RandomPoints(6, true, true);
  WritePointsCsv(points, dir + "/p.csv");
  TrackedPoints streamed;
  ForEachPointInCsv(dir + "/p.csv", [&](const TrackedPoint& point) { streamed.push_back(point); });
  ExpectSamePoints(points, streamed);
  const std::string text = PointsCsvText(points, "h.csv");
  testing::WriteBytes(dir + "/h.csv", text.substr(0, text.find('\n') + 1));
  ExpectInputError([&] { ForEachPointInCsv(dir + "/h.csv", [](const TrackedPoint&) {}); }, dir + "/h.csv",
                   "no points");
}

TEST(PointsCsvWriteTest, RefusesWhatCannotBeReadBack) {
  const std::string dir = testing::TempDir("PointsCsvWriteRefuses");
  TrackedPoints points = RandomPoints(1, false, false);
  points[1].label = "two\nlines";
  ExpectInputError([&] { WritePointsCsv(points, dir + "/l.csv"); }, dir + "/l.csv", "line break");
  points = RandomPoints(1, false, false);
  points[2].u = std::numeric_limits<double>::infinity();
  ExpectInputError([&] { WritePointsCsv(points, dir + "/i.csv"); }, dir + "/i.csv", "point 2 u is not finite");
}

}  // namespace
}  // namespace uscal
