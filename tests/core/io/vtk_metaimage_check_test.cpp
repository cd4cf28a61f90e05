// An independent check of the metafiles uscal writes: VTK's own MetaImage reader (vtkmetaio,
// not our code) must read them with identical pixels (issue 2, "Must show").
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>

#include <cstring>

#include "core/io/sequence_metafile.h"
#include "core/io/sequence_recorder.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

// Reads `path` with vtkMetaImageReader and expects its volume to be the sequence's frames.
void ExpectVtkReadsSamePixels(const std::string& path, const TrackedSequence& sequence) {
  vtkNew<vtkMetaImageReader> reader;
  ASSERT_TRUE(reader->CanReadFile(path.c_str())) << path;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], sequence.width);
  ASSERT_EQ(dims[1], sequence.height);
  ASSERT_EQ(dims[2], static_cast<int>(sequence.frames.size()));
  ASSERT_EQ(image->GetScalarType(), VTK_UNSIGNED_CHAR);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 1);
  const auto* voxels = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  const size_t frame_bytes = static_cast<size_t>(sequence.width) * sequence.height;
  for (size_t i = 0; i < sequence.frames.size(); ++i) {
    // VTK keeps the file's order: x fastest, then y, then the frame (no flip on reading).
    EXPECT_EQ(0, std::memcmp(voxels + i * frame_bytes, sequence.frames[i].image.data(), frame_bytes))
        << "frame " << i << " of " << path;
  }
}

TEST(VtkMetaImageCheckTest, VtkReadsWhatWeWriteCompressedAndRaw) {
  const std::string dir = testing::TempDir("VtkMetaImageCheck");
  const TrackedSequence sequence = testing::MakeTestSequence(64, 48, 9, 11);
  for (const bool compress : {true, false}) {
    SequenceWriteOptions options;
    options.compress = compress;
    const std::string mha = dir + (compress ? "/c.igs.mha" : "/r.igs.mha");
    WriteSequenceMetafile(sequence, mha, options);
    ExpectVtkReadsSamePixels(mha, sequence);
    const std::string mhd = dir + (compress ? "/c.igs.mhd" : "/r.igs.mhd");
    WriteSequenceMetafile(sequence, mhd, options);
    ExpectVtkReadsSamePixels(mhd, sequence);
  }
}

TEST(VtkMetaImageCheckTest, VtkReadsARecordersFile) {
  const std::string path = testing::TempDir("VtkMetaImageCheckRecorder") + "/rec.igs.mha";
  const TrackedSequence sequence = testing::MakeTestSequence(50, 20, 7, 12);
  SequenceRecorder recorder(path, 50, 20);
  for (const TrackedFrame& frame : sequence.frames) recorder.AddFrame(frame);
  // Not closed: the file must be right while recording.
  ExpectVtkReadsSamePixels(path, sequence);
}

TEST(VtkMetaImageCheckTest, VtkAndWeAgreeOnTheRealRecording) {
  USCAL_REQUIRE_SHARED_DATA(path, "NwirePhantomFreehand.igs.mha");
  ExpectVtkReadsSamePixels(path, ReadSequenceMetafile(path));
}

}  // namespace
}  // namespace uscal
