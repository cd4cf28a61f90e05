// .igs.nrrd (PLUS's and 3D Slicer's NRRD form of a tracked sequence): PLUS's own twin of a
// shared recording reads identically to the .igs.mha, our files round-trip, and broken files
// are refused with one line. Also the Kinds key and the XX orientation PLUS writes.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/sequence_metafile.h"
#include "core/io/sequence_recorder.h"
#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

TEST(NrrdSequenceTest, PlusTwinReadsIdenticallyToTheMha) {
  USCAL_REQUIRE_SHARED_DATA(mha, "NwirePhantomFreehand.igs.mha");
  USCAL_REQUIRE_SHARED_DATA(nrrd, "NwirePhantomFreehand.igs.nrrd");
  const TrackedSequence from_mha = ReadSequenceMetafile(mha);
  const TrackedSequence from_nrrd = ReadSequenceMetafile(nrrd);
  EXPECT_EQ(from_nrrd.frames.size(), 97u);
  EXPECT_EQ(from_nrrd.width, 820);
  EXPECT_EQ(from_nrrd.height, 616);
  testing::ExpectSameSequence(from_mha, from_nrrd);
  // The streaming reader (detect-lines, playback) gives the same frames.
  SequenceMetafileReader reader(nrrd);
  EXPECT_TRUE(reader.info().compressed);
  TrackedFrame frame;
  for (size_t i = 0; reader.ReadNextFrame(&frame); ++i) {
    ASSERT_LT(i, from_mha.frames.size());
    ASSERT_EQ(frame.image.size_bytes(), from_mha.frames[i].image.size_bytes());
    EXPECT_EQ(0, std::memcmp(frame.image.data(), from_mha.frames[i].image.data(),
                             frame.image.size_bytes()));
  }
}

TEST(NrrdSequenceTest, RoundTripsCompressedRawAndTrackerOnly) {
  const std::string dir = testing::TempDir("NrrdRoundTrip");
  const TrackedSequence sequence = testing::MakeTestSequence(23, 11, 5, 7);
  for (const bool compress : {true, false}) {
    const std::string path = dir + (compress ? "/gz.igs.nrrd" : "/raw.igs.nrrd");
    SequenceWriteOptions options;
    options.compress = compress;
    WriteSequenceMetafile(sequence, path, options);
    const std::string text = ReadWholeFile(path);
    EXPECT_EQ(text.rfind("NRRD0004\n", 0), 0u);
    EXPECT_NE(text.find(compress ? "encoding: gz\n" : "encoding: raw\n"), std::string::npos);
    EXPECT_NE(text.find("kinds: domain domain list\nsizes: 23 11 5\n"), std::string::npos);
    EXPECT_NE(text.find("Seq_Frame0002_Status:=INVALID\n"), std::string::npos);
    testing::ExpectSameSequence(sequence, ReadSequenceMetafile(path));
  }
  const TrackedSequence poses = testing::MakeTestSequence(0, 0, 4, 8);
  WriteSequenceMetafile(poses, dir + "/poses.igs.nrrd");
  const TrackedSequence read = ReadSequenceMetafile(dir + "/poses.igs.nrrd");
  testing::ExpectSameSequence(poses, read);
  EXPECT_EQ(read.orientation, "XX");
}

TEST(NrrdSequenceTest, BrokenFilesAreRefusedWithOneLine) {
  const std::string dir = testing::TempDir("NrrdBad");
  const std::string good = dir + "/good.igs.nrrd";
  WriteSequenceMetafile(testing::MakeTestSequence(16, 8, 3, 1), good);
  const std::string bytes = ReadWholeFile(good);
  const size_t data = bytes.find("\n\n") + 2;
  const std::string header = bytes.substr(0, data);
  const std::string path = dir + "/bad.igs.nrrd";
  auto rejected = [&](const std::string& content, const std::string& words) {
    testing::WriteBytes(path, content);
    ExpectInputError([&] { ReadSequenceMetafile(path); }, path, words);
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string changed = bytes;
    const size_t at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return changed.replace(at, from.size(), to);
  };
  rejected(bytes.substr(0, data + (bytes.size() - data) / 2), "");  // gzip stream cut
  rejected(header.substr(0, header.size() - 1), "ends without its blank line");
  rejected(header.substr(0, header.size() / 2), "");
  const struct {
    const char* from;
    const char* to;
    const char* words;
  } edits[] = {
      {"NRRD0004", "NRRD0009", "is not a NRRD magic line"},
      {"type: uint8", "type: float", "type: float is not supported"},
      {"encoding: gz", "encoding: bz2", "encoding: bz2 is not supported"},
      {"dimension: 3", "dimension: 2", "dimension: 2 is not supported"},
      {"sizes: 16 8 3", "sizes: 16 8", "sizes: expected 3 numbers"},
      {"sizes: 16 8 3", "sizes: 16 8 9", "DimSize says 9 frames"},
      {"kinds: domain domain list", "kinds: domain list domain", "kinds:"},
      {"endian: little", "sizes: 16 8 3", "field 'sizes' given twice"},
      {"endian: little", "line skip: 2", "line skip: 2 is not supported"},
      {"endian: little", "centers: cell", "NRRD field 'centers' is not supported"},
      {"endian: little", "no separator here", "expected 'field: value'"},
      {"sizes: 16 8 3\n", "", "missing NRRD field 'sizes'"},
      {"Seq_Frame0001_Timestamp:=", "Seq_Frame0001_Timestamp:=x", "Seq_Frame0001_Timestamp"},
      {"Seq_Frame0001_Timestamp:=", "Seq_Frame0000_Timestamp:=", "given twice"},
      {"ultrasound image type:=BRIGHTNESS", "ultrasound image type:=RF_REAL",
       "RF_REAL is not supported"},
  };
  for (const auto& edit : edits) rejected(replaced(edit.from, edit.to), edit.words);
  // Raw pixels that stop short.
  SequenceWriteOptions raw;
  raw.compress = false;
  WriteSequenceMetafile(testing::MakeTestSequence(16, 8, 3, 1), good, raw);
  const std::string raw_bytes = ReadWholeFile(good);
  rejected(raw_bytes.substr(0, raw_bytes.size() - 10), "truncated");
}

TEST(NrrdSequenceTest, ReadsPixelsFromADataFileBesideTheHeader) {
  const std::string dir = testing::TempDir("NrrdDataFile");
  const TrackedSequence sequence = testing::MakeTestSequence(12, 9, 3, 5);
  SequenceWriteOptions raw;
  raw.compress = false;
  WriteSequenceMetafile(sequence, dir + "/whole.igs.nrrd", raw);
  const std::string bytes = ReadWholeFile(dir + "/whole.igs.nrrd");
  const size_t data = bytes.find("\n\n") + 2;
  testing::WriteBytes(dir + "/pixels.raw", bytes.substr(data));
  // A detached header: "data file:" names the pixels, the header may end without a blank line.
  testing::WriteBytes(dir + "/detached.igs.nrrd",
                      bytes.substr(0, data - 1) + "data file: pixels.raw\n");
  testing::ExpectSameSequence(sequence, ReadSequenceMetafile(dir + "/detached.igs.nrrd"));
  testing::WriteBytes(dir + "/missing.igs.nrrd", bytes.substr(0, data - 1) + "data file: none.raw\n");
  ExpectInputError([&] { ReadSequenceMetafile(dir + "/missing.igs.nrrd"); },
                   dir + "/missing.igs.nrrd", "cannot open");
}

TEST(NrrdSequenceTest, MetafileMessagesNoLongerMisleadOnOtherFiles) {
  const std::string path = testing::TempDir("NrrdNotAMetafile") + "/notes.igs.mha";
  testing::WriteBytes(path, "just some text\n");
  ExpectInputError([&] { ReadSequenceMetafile(path); }, path,
                   "not a sequence file: line 1 is neither 'Key = Value' (MetaImage) nor NRRD000N");
}

TEST(SequenceKindsTest, WrittenSequencesCarryKindsAndTrackerOnlyRecordingsXX) {
  const std::string dir = testing::TempDir("SequenceKinds");
  WriteSequenceMetafile(testing::MakeTestSequence(16, 8, 2, 1), dir + "/s.igs.mha");
  const std::string text = ReadWholeFile(dir + "/s.igs.mha");
  EXPECT_NE(text.find("DimSize = 16 8 2\nKinds = domain domain list\n"), std::string::npos);
  {
    SequenceRecorder recorder(dir + "/poses.igs.mha", 0, 0, "MF");
    recorder.AddFrame(testing::MakeTestSequence(0, 0, 1, 2).frames[0]);
    recorder.Close();
  }
  const std::string recorded = ReadWholeFile(dir + "/poses.igs.mha");
  EXPECT_NE(recorded.find("UltrasoundImageOrientation = XX\n"), std::string::npos);
  EXPECT_NE(recorded.find("Kinds = domain domain list\n"), std::string::npos);
  EXPECT_EQ(ReadSequenceMetafile(dir + "/poses.igs.mha").orientation, "XX");
}

}  // namespace
}  // namespace uscal
