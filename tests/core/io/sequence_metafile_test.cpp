#include "core/io/sequence_metafile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>

#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;
using testing::ExpectSameSequence;
using testing::MakeTestSequence;
using testing::TempDir;
using testing::WriteBytes;

TEST(SequenceMetafileTest, ReadsTheWaterTankRecording) {
  USCAL_REQUIRE_SHARED_DATA(path, "WaterTankBottomTranslationCombined.igs.mha");
  const TrackedSequence sequence = ReadSequenceMetafile(path);
  EXPECT_EQ(sequence.width, 820);
  EXPECT_EQ(sequence.height, 616);
  EXPECT_EQ(sequence.orientation, "MFA");
  ASSERT_EQ(sequence.frames.size(), 201u);
  EXPECT_EQ(sequence.TransformNames(),
            (std::vector<std::string>{"ProbeToTracker", "ReferenceToTracker", "StylusToTracker"}));
  const TrackedFrame& first = sequence.frames.front();
  // Values from the header text (Seq_Frame0000_...).
  EXPECT_EQ(first.frame_number, 1449);
  EXPECT_DOUBLE_EQ(first.timestamp, 7417.7313);
  EXPECT_DOUBLE_EQ(*first.unfiltered_timestamp, 7417.73);
  const Eigen::Matrix4d probe = *first.Pose(kTrackerFromProbe);
  EXPECT_DOUBLE_EQ(probe(0, 0), 0.0378701);
  EXPECT_DOUBLE_EQ(probe(0, 3), 199.132);
  EXPECT_DOUBLE_EQ(probe(2, 3), 7.70186);
  EXPECT_DOUBLE_EQ(probe(3, 3), 1);
  EXPECT_TRUE(first.image_ok);
  EXPECT_DOUBLE_EQ(sequence.frames.back().timestamp, 7435.148643);
  // All frames share one pixel block, in order.
  for (size_t i = 1; i < sequence.frames.size(); ++i) {
    ASSERT_EQ(sequence.frames[i].image.data(),
              sequence.frames[i - 1].image.data() + 820 * 616);
  }
  // A B-mode frame is not blank.
  const cv::Mat mat = sequence.frames[100].image.AsMat();
  EXPECT_GT(cv::countNonZero(mat), 1000);
}

TEST(SequenceMetafileTest, ReadsTheNwireRecordingAndItsHeaderInfo) {
  USCAL_REQUIRE_SHARED_DATA(path, "NwirePhantomFreehand.igs.mha");
  const SequenceMetafileReader reader(path);
  EXPECT_EQ(reader.info().frames, 97);
  EXPECT_EQ(reader.info().width, 820);
  EXPECT_EQ(reader.info().height, 616);
  EXPECT_EQ(reader.info().element_type, "MET_UCHAR");
  EXPECT_TRUE(reader.info().compressed);
  EXPECT_EQ(reader.info().compressed_data_size, 547799);
  EXPECT_EQ(reader.info().data_file, "LOCAL");
  const TrackedSequence sequence = ReadSequenceMetafile(path);
  ASSERT_EQ(sequence.frames.size(), 97u);
  EXPECT_FALSE(sequence.frames[0].FindTransform(kTrackerFromStylus)->ok());
  EXPECT_TRUE(sequence.frames[0].FindTransform(kTrackerFromProbe)->ok());
  EXPECT_EQ(sequence.extra_header.front(),
            (std::pair<std::string, std::string>("AnatomicalOrientation", "RAI")));
}

TEST(SequenceMetafileTest, StreamingReaderGivesTheSameFramesAsTheWholeFileReader) {
  USCAL_REQUIRE_SHARED_DATA(path, "NwirePhantomFreehand.igs.mha");
  const TrackedSequence whole = ReadSequenceMetafile(path);
  SequenceMetafileReader reader(path);
  TrackedSequence streamed = reader.sequence_header();
  TrackedFrame frame;
  while (reader.ReadNextFrame(&frame)) streamed.frames.push_back(frame);
  EXPECT_FALSE(reader.ReadNextFrame(&frame));
  ExpectSameSequence(whole, streamed);
}

TEST(SequenceMetafileTest, RealRecordingSurvivesARoundTrip) {
  USCAL_REQUIRE_SHARED_DATA(path, "NwirePhantomFreehand.igs.mha");
  const TrackedSequence original = ReadSequenceMetafile(path);
  const std::string copy = TempDir("SequenceMetafileRealRoundTrip") + "/copy.igs.mha";
  WriteSequenceMetafile(original, copy);
  const TrackedSequence again = ReadSequenceMetafile(copy);
  ExpectSameSequence(original, again);
  // The same keys and values; the writer puts the geometry keys in PLUS's order.
  auto sorted = [](auto keys) {
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  EXPECT_EQ(sorted(original.extra_header), sorted(again.extra_header));
}

struct RoundTripCase {
  const char* name;
  const char* extension;
  bool compress;
};

class SequenceRoundTripTest : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(SequenceRoundTripTest, WritesAndReadsBackEverything) {
  const RoundTripCase& c = GetParam();
  const std::string dir = TempDir(std::string("SequenceRoundTrip_") + c.name);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const TrackedSequence sequence = MakeTestSequence(37 * seed, 23, 5 + seed, seed);
    const std::string path = dir + "/s" + std::to_string(seed) + c.extension;
    SequenceWriteOptions options;
    options.compress = c.compress;
    WriteSequenceMetafile(sequence, path, options);
    const TrackedSequence read = ReadSequenceMetafile(path);
    ExpectSameSequence(sequence, read);
    EXPECT_EQ(sequence.extra_header.size(), read.extra_header.size() - 5)
        << "the five geometry keys PLUS writes are added";
    EXPECT_EQ(SequenceMetafileReader(path).info().compressed, c.compress);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, SequenceRoundTripTest,
    ::testing::Values(RoundTripCase{"mha_compressed", ".igs.mha", true},
                      RoundTripCase{"mha_raw", ".igs.mha", false},
                      RoundTripCase{"mhd_zraw", ".igs.mhd", true},
                      RoundTripCase{"mhd_raw", ".igs.mhd", false}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(SequenceMetafileTest, MhdKeepsItsPixelsBesideItUnderItsOwnName) {
  const std::string dir = TempDir("SequenceMetafileMhdNames");
  WriteSequenceMetafile(MakeTestSequence(8, 4, 2, 7), dir + "/a.igs.mhd");
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.igs.zraw"));
  EXPECT_EQ(SequenceMetafileReader(dir + "/a.igs.mhd").info().data_file, "a.igs.zraw");
  SequenceWriteOptions raw;
  raw.compress = false;
  WriteSequenceMetafile(MakeTestSequence(8, 4, 2, 7), dir + "/b.igs.mhd", raw);
  EXPECT_EQ(std::filesystem::file_size(dir + "/b.igs.raw"), 8u * 4 * 2);
}

TEST(SequenceMetafileTest, TrackerOnlySequenceRoundTrips) {
  const TrackedSequence sequence = MakeTestSequence(0, 0, 6, 3);
  const std::string path = TempDir("SequenceMetafileTrackerOnly") + "/t.igs.mha";
  WriteSequenceMetafile(sequence, path);
  const SequenceMetafileReader reader(path);
  EXPECT_EQ(reader.info().width, 0);
  EXPECT_EQ(reader.info().frames, 6);
  EXPECT_EQ(reader.info().orientation, "XX");
  ExpectSameSequence(sequence, ReadSequenceMetafile(path));
}

TEST(SequenceMetafileTest, FramesWithoutImagesGetBlankSlots) {
  TrackedSequence sequence = MakeTestSequence(6, 5, 3, 9);
  sequence.frames[1].image = GrayImage();
  sequence.frames[1].image_ok = false;
  const std::string path = TempDir("SequenceMetafileBlankSlot") + "/b.igs.mha";
  WriteSequenceMetafile(sequence, path);
  const TrackedSequence read = ReadSequenceMetafile(path);
  EXPECT_FALSE(read.frames[1].image_ok);
  EXPECT_EQ(cv::countNonZero(read.frames[1].image.AsMat()), 0);
}

TEST(SequenceMetafileTest, FrameIndicesPastFourDigitsRoundTrip) {
  TrackedSequence sequence = MakeTestSequence(0, 0, 10001, 5);
  const std::string path = TempDir("SequenceMetafileManyFrames") + "/m.igs.mha";
  WriteSequenceMetafile(sequence, path);
  EXPECT_NE(ReadWholeFile(path).find("Seq_Frame10000_Timestamp"), std::string::npos);
  ExpectSameSequence(sequence, ReadSequenceMetafile(path));
}

TEST(SequenceMetafileTest, WriterRejectsWhatItCannotWrite) {
  const std::string dir = TempDir("SequenceMetafileWriterRejects");
  const TrackedSequence good = MakeTestSequence(4, 4, 2, 1);
  ExpectInputError([&] { WriteSequenceMetafile(good, dir + "/x.png"); }, dir + "/x.png", ".igs.mha");
  TrackedSequence wrong_size = good;
  wrong_size.frames[1].image = GrayImage(5, 4);
  ExpectInputError([&] { WriteSequenceMetafile(wrong_size, dir + "/w.igs.mha"); }, dir + "/w.igs.mha",
                   "frame 1 is 5 x 4");
  TrackedSequence bad_field = good;
  bad_field.frames[0].fields["Bad"] = "two\nlines";
  ExpectInputError([&] { WriteSequenceMetafile(bad_field, dir + "/f.igs.mha"); }, dir + "/f.igs.mha",
                   "Bad");
  TrackedSequence nan_pose = good;
  nan_pose.frames[0].transforms["ProbeToTracker"].matrix(0, 0) = std::nan("");
  ExpectInputError([&] { WriteSequenceMetafile(nan_pose, dir + "/n.igs.mha"); }, dir + "/n.igs.mha",
                   "not finite");
  TrackedSequence rf = good;
  rf.orientation = "FM";
  ExpectInputError([&] { WriteSequenceMetafile(rf, dir + "/r.igs.mha"); }, dir + "/r.igs.mha", "FM");
  // Nothing was left behind by the failed writes.
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  SequenceWriteOptions options;
  options.compression_level = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("compression_level"), std::string::npos);
}

TEST(SequenceMetafileTest, DefaultWriteOptionsArePinned) {
  const SequenceWriteOptions options;
  EXPECT_TRUE(options.compress);
  EXPECT_EQ(options.compression_level, 1);
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
