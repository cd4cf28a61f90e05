// Every malformed metafile gives ONE InputError line naming the file and the problem, before
// any memory the header asks for is allocated (issue 2, "Reliability").
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/io/sequence_metafile.h"
#include "core/util/atomic_file.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectInputError;

class SequenceMetafileBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    SequenceWriteOptions raw;
    raw.compress = false;
    WriteSequenceMetafile(testing::MakeTestSequence(8, 6, 3, 1), dir_ + "/raw.igs.mha", raw);
    WriteSequenceMetafile(testing::MakeTestSequence(8, 6, 3, 1), dir_ + "/zip.igs.mha");
    raw_ = ReadWholeFile(dir_ + "/raw.igs.mha");
    zip_ = ReadWholeFile(dir_ + "/zip.igs.mha");
  }

  // `good` with `from` replaced by `to` (which must be there once).
  static std::string Replace(const std::string& good, const std::string& from, const std::string& to) {
    const size_t at = good.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string bad = good;
    return at == std::string::npos ? bad : bad.replace(at, from.size(), to);
  }

  // Writes `content` and expects both readers to refuse it with `words` in the message.
  void ExpectRejected(const std::string& content, const std::string& words) {
    const std::string path = dir_ + "/bad" + std::to_string(count_++) + ".igs.mha";
    testing::WriteBytes(path, content);
    ExpectInputError([&] { ReadSequenceMetafile(path); }, path, words);
    ExpectInputError(
        [&] {
          SequenceMetafileReader reader(path);
          TrackedFrame frame;
          while (reader.ReadNextFrame(&frame)) {
          }
        },
        path, words);
  }

  size_t HeaderEnd(const std::string& file) const {
    return file.find("ElementDataFile = LOCAL\n") + std::string("ElementDataFile = LOCAL\n").size();
  }

  std::string dir_;
  std::string raw_, zip_;
  int count_ = 0;
};

TEST_F(SequenceMetafileBadInputTest, TruncatedData) {
  ExpectRejected(raw_.substr(0, raw_.size() - 1), "needs 144 bytes of pixels but only 143");
  ExpectRejected(zip_.substr(0, zip_.size() - 10), "but only");
  ExpectRejected(raw_.substr(0, HeaderEnd(raw_) - 30), "without an ElementDataFile");
  ExpectRejected("", "without an ElementDataFile");
}

TEST_F(SequenceMetafileBadInputTest, CompressedStreamTooShortForDimSize) {
  // CompressedDataSize cut to match a file cut short: the stream itself ends early.
  const std::string size_line = zip_.substr(zip_.find("CompressedDataSize = "));
  const std::string old_size = size_line.substr(21, size_line.find('\n') - 21);
  const size_t smaller = std::stoul(old_size) - 10;
  std::string cut = Replace(zip_, "CompressedDataSize = " + old_size, "CompressedDataSize = " + std::to_string(smaller));
  cut.resize(cut.size() - 10);
  ExpectRejected(cut, "compressed pixel data");
}

TEST_F(SequenceMetafileBadInputTest, DimSizeLargerOrSmallerThanTheData) {
  // One more frame (with its fields, so that the frame count itself is plausible).
  const std::string more = Replace(raw_, "DimSize = 8 6 3", "DimSize = 8 6 4");
  ExpectRejected(Replace(more, "ElementDataFile", "Seq_Frame0003_Timestamp = 1\nElementDataFile"),
                 "needs 192 bytes of pixels but only 144");
  const std::string zmore = Replace(zip_, "DimSize = 8 6 3", "DimSize = 8 6 4");
  ExpectRejected(Replace(zmore, "ElementDataFile", "Seq_Frame0003_Timestamp = 1\nElementDataFile"),
                 "holds only 144 of the 192 bytes");
  // Fewer pixels than the stream holds.
  ExpectRejected(Replace(zip_, "DimSize = 8 6 3", "DimSize = 8 5 3"), "holds more than the 120 bytes");
}

TEST_F(SequenceMetafileBadInputTest, NegativeOrHugeSizesAreRefusedBeforeAllocating) {
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = -8 6 3"), "not a non-negative integer");
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = 8 6"), "expected 3 integers, found 2");
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = 8 x 3"), "'x' is not a non-negative integer");
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = 8 0 3"), "both be 0");
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = 99999999999 6 3"), "too large");
  // A billion frames: refused from the header alone (it describes 3).
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3", "DimSize = 8 6 1000000000"),
                 "DimSize says 1000000000 frames but the header has");
  // 60000 x 60000 pixels from a few hundred compressed bytes: more than zlib can inflate.
  ExpectRejected(Replace(zip_, "DimSize = 8 6 3", "DimSize = 60000 60000 3"),
                 "more than");
  ExpectRejected(Replace(zip_, "CompressedDataSize = ", "CompressedDataSize = 9"), "but only");
}

TEST_F(SequenceMetafileBadInputTest, NonNumericMatricesAndWrongCounts) {
  const std::string key = "Seq_Frame0001_ProbeToTrackerTransform = ";
  const size_t at = raw_.find(key) + key.size();
  const std::string matrix = raw_.substr(at, raw_.find('\n', at) - at);
  ExpectRejected(Replace(raw_, matrix, matrix.substr(0, matrix.rfind(' '))),
                 "Seq_Frame0001_ProbeToTrackerTransform: expected 16 numbers (4x4 row-major), found 15");
  ExpectRejected(Replace(raw_, matrix, matrix + " 1"), "found 17");
  ExpectRejected(Replace(raw_, matrix, "abc" + matrix.substr(matrix.find(' '))),
                 "Seq_Frame0001_ProbeToTrackerTransform: number 1 ('abc') is not a finite number");
  ExpectRejected(Replace(raw_, matrix, "nan" + matrix.substr(matrix.find(' '))), "is not a finite number");
  ExpectRejected(Replace(raw_, "Seq_Frame0000_Timestamp = ", "Seq_Frame0000_Timestamp = 1x"),
                 "Seq_Frame0000_Timestamp: '1x");
  ExpectRejected(Replace(raw_, "Seq_Frame0000_FrameNumber = 1449", "Seq_Frame0000_FrameNumber = 1.5"),
                 "not an integer");
  ExpectRejected(Replace(raw_, "Seq_Frame0000_ProbeToTrackerTransformStatus = OK",
                         "Seq_Frame0000_ProbeToTrackerTransformStatus = MAYBE"),
                 "expected OK or INVALID, found 'MAYBE'");
}

// Before: a translation of 1e300 went through (pivot printed a tip of 2e298 mm and exit 0),
// and a bottom row 5 5 5 5 was accepted. Now an OK pose must be rigid and within 10 m.
TEST_F(SequenceMetafileBadInputTest, AbsurdPosesNameTheLineAndTheKey) {
  const std::string key = "Seq_Frame0001_ProbeToTrackerTransform = ";
  const size_t at = raw_.find(key) + key.size();
  const std::string matrix = raw_.substr(at, raw_.find('\n', at) - at);
  std::vector<std::string> numbers;
  for (size_t start = 0; start < matrix.size();) {
    const size_t end = std::min(matrix.find(' ', start), matrix.size());
    numbers.push_back(matrix.substr(start, end - start));
    start = end + 1;
  }
  ASSERT_EQ(numbers.size(), 16u);
  auto with = [&](int index, const std::string& value) {
    std::vector<std::string> changed = numbers;
    changed[index] = value;
    std::string text;
    for (const std::string& number : changed) text += (text.empty() ? "" : " ") + number;
    return Replace(raw_, matrix, text);
  };
  const int line = 1 + static_cast<int>(std::count(raw_.begin(), raw_.begin() + at, '\n'));
  const std::string where = ":" + std::to_string(line) + ": Seq_Frame0001_ProbeToTrackerTransform: ";
  ExpectRejected(with(3, "1e300"), where + "translation 1e+300 mm is beyond 10 m");
  ExpectRejected(with(15, "5"), where + "bottom row is 0 0 0 5, not 0 0 0 1");
  ExpectRejected(with(0, "3"), where + "rotation block is not orthonormal");
  // An INVALID pose means nothing and is kept as written (PLUS writes identity, some zeros).
  const std::string status = "Seq_Frame0001_ProbeToTrackerTransformStatus = OK";
  ASSERT_NE(raw_.find(status), std::string::npos);
  const std::string invalid = Replace(with(0, "0"), status, "Seq_Frame0001_ProbeToTrackerTransformStatus = INVALID");
  testing::WriteBytes(dir_ + "/invalid_zero.igs.mha", invalid);
  EXPECT_NO_THROW(ReadSequenceMetafile(dir_ + "/invalid_zero.igs.mha"));
}

TEST_F(SequenceMetafileBadInputTest, MissingKeys) {
  ExpectRejected(Replace(raw_, "DimSize = 8 6 3\n", ""), "missing key DimSize");
  ExpectRejected(Replace(raw_, "ElementType = MET_UCHAR\n", ""), "missing key ElementType");
  ExpectRejected(Replace(raw_, "ObjectType = Image\n", ""), "missing key ObjectType");
  ExpectRejected(Replace(raw_, "NDims = 3\n", ""), "missing key NDims");
  // A status OK whose matrix is not there.
  const std::string key = "Seq_Frame0001_ProbeToTrackerTransform = ";
  const size_t at = raw_.find(key);
  std::string no_matrix = raw_;
  no_matrix.erase(at, raw_.find('\n', at) + 1 - at);
  ExpectRejected(no_matrix, "Seq_Frame0001_ProbeToTrackerTransformStatus is OK but");
  // A frame with no fields at all.
  std::string no_frame = raw_;
  for (size_t p; (p = no_frame.find("Seq_Frame0002_")) != std::string::npos;) {
    no_frame.erase(p, no_frame.find('\n', p) + 1 - p);
  }
  ExpectRejected(no_frame, "frame 2 has no Seq_Frame fields");
}

TEST_F(SequenceMetafileBadInputTest, WrongElementTypeChannelsOrOrientation) {
  ExpectRejected(Replace(raw_, "MET_UCHAR", "MET_SHORT"), "ElementType = MET_SHORT is not supported (uscal reads MET_UCHAR)");
  ExpectRejected(Replace(raw_, "ElementType", "ElementNumberOfChannels = 3\nElementType"),
                 "ElementNumberOfChannels = 3 is not supported");
  ExpectRejected(Replace(raw_, "NDims = 3", "NDims = 2"), "NDims = 2 is not supported");
  ExpectRejected(Replace(raw_, "ObjectType = Image", "ObjectType = Mesh"), "ObjectType = Mesh");
  ExpectRejected(Replace(raw_, "UltrasoundImageOrientation = MF", "UltrasoundImageOrientation = FM"),
                 "UltrasoundImageOrientation FM is not supported");
  ExpectRejected(Replace(raw_, "BinaryData = True", "BinaryData = False"), "BinaryData = False");
  ExpectRejected(Replace(raw_, "CompressedData = False", "CompressedData = Maybe"), "expected True or False");
}

TEST_F(SequenceMetafileBadInputTest, CorruptCompressedStream) {
  std::string corrupt = zip_;
  const size_t data = HeaderEnd(zip_);
  corrupt[data] = 0x12;  // not a zlib header
  ExpectRejected(corrupt, "compressed pixel data is corrupt (zlib: incorrect header check)");
  std::string flipped = zip_;
  for (size_t i = data + 4; i < flipped.size() - 4; i += 3) flipped[i] = static_cast<char>(~flipped[i]);
  ExpectRejected(flipped, "compressed pixel data");
}

TEST_F(SequenceMetafileBadInputTest, MalformedHeaderLines) {
  ExpectRejected(Replace(raw_, "NDims = 3", "NDims 3"), ":2: expected 'Key = Value'");
  ExpectRejected(Replace(raw_, "NDims = 3", "NDims = 3\nNDims = 3"), "key NDims given twice (first on line 2)");
  ExpectRejected(Replace(raw_, "Seq_Frame0001_Timestamp", "Seq_Frame1_Timestamp"), "zero padded");
  ExpectRejected(Replace(raw_, "Seq_Frame0001_Timestamp", "Seq_FrameX_Timestamp"), "with a frame index");
  ExpectRejected(Replace(raw_, "Seq_Frame0001_Timestamp", "Seq_Frame0007_Timestamp"),
                 "Seq_Frame0007_Timestamp: frame 7 but DimSize says 3 frames");
  ExpectRejected(Replace(raw_, "NDims = 3", std::string("NDims = 3\0", 10)), "binary data inside the text header");
  ExpectRejected(Replace(raw_, "NDims = 3", "NDims = 3 " + std::string(2 << 20, 'x')), "longer than 1 MiB");
  ExpectRejected(Replace(raw_, "ElementDataFile = LOCAL", "ElementDataFile = LIST"), "ElementDataFile = LIST is not supported");
  ExpectRejected(Replace(raw_, "ElementDataFile = LOCAL", "ElementDataFile = missing.raw"), "ElementDataFile missing.raw: cannot open");
}

TEST_F(SequenceMetafileBadInputTest, NotAFileAtAll) {
  ExpectInputError([&] { ReadSequenceMetafile(dir_ + "/absent.igs.mha"); }, dir_ + "/absent.igs.mha",
                   "cannot open file");
  ExpectInputError([&] { ReadSequenceMetafile(dir_); }, dir_, "is a directory");
  ExpectRejected("\x89PNG\r\n\x1a\n", "is neither 'Key = Value' (MetaImage) nor NRRD000N");
}

}  // namespace
}  // namespace uscal
