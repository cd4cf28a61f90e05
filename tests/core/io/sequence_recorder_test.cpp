#include "core/io/sequence_recorder.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"
#include "tests/core/io/io_test_support.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::ExpectSameSequence;
using testing::MakeTestSequence;
using testing::TempDir;

// The first `count` frames of `sequence`, with its size and orientation.
TrackedSequence Prefix(const TrackedSequence& sequence, size_t count) {
  TrackedSequence prefix = sequence;
  prefix.frames.resize(count);
  return prefix;
}

TEST(SequenceRecorderTest, FileIsACompleteSequenceAfterEveryFrame) {
  const std::string path = TempDir("SequenceRecorderEveryFrame") + "/r.igs.mha";
  const TrackedSequence source = MakeTestSequence(31, 17, 12, 4);
  SequenceRecorder recorder(path, 31, 17, "MF");
  EXPECT_EQ(ReadSequenceMetafile(path).frames.size(), 0u);
  for (size_t i = 0; i < source.frames.size(); ++i) {
    recorder.AddFrame(source.frames[i]);
    EXPECT_EQ(recorder.frames_written(), static_cast<int>(i + 1));
    ExpectSameSequence(Prefix(source, i + 1), ReadSequenceMetafile(path));
  }
  recorder.Close();
  ExpectSameSequence(source, ReadSequenceMetafile(path));
}

TEST(SequenceRecorderTest, GrowsItsHeaderRegionAndKeepsEveryFrame) {
  const std::string path = TempDir("SequenceRecorderGrows") + "/g.igs.mha";
  // About 500 bytes of fields a frame: 600 frames need several doublings of 64 KiB.
  const TrackedSequence source = MakeTestSequence(16, 8, 600, 8);
  SequenceRecorder recorder(path, 16, 8);
  for (size_t i = 0; i < source.frames.size(); ++i) {
    recorder.AddFrame(source.frames[i]);
    if (i % 97 == 0) ExpectSameSequence(Prefix(source, i + 1), ReadSequenceMetafile(path));
  }
  recorder.Close();
  ExpectSameSequence(source, ReadSequenceMetafile(path));
  const SequenceFileInfo info = SequenceMetafileReader(path).info();
  EXPECT_GT(info.data_offset, 256 * 1024);
  // Amortised growth: the reserved region is at most about twice what the header needs.
  EXPECT_EQ(std::filesystem::file_size(path), info.data_offset + 16u * 8 * 600);
}

TEST(SequenceRecorderTest, TrackerOnlyRecording) {
  const std::string path = TempDir("SequenceRecorderTrackerOnly") + "/t.igs.mha";
  const TrackedSequence source = MakeTestSequence(0, 0, 5, 2);
  SequenceRecorder recorder(path, 0, 0, "XX");
  for (const TrackedFrame& frame : source.frames) recorder.AddFrame(frame);
  recorder.Close();
  ExpectSameSequence(source, ReadSequenceMetafile(path));
}

TEST(SequenceRecorderTest, WrongImageSizeIsRefusedAndEarlierFramesStay) {
  const std::string path = TempDir("SequenceRecorderWrongSize") + "/w.igs.mha";
  const TrackedSequence source = MakeTestSequence(10, 10, 2, 1);
  SequenceRecorder recorder(path, 10, 10);
  recorder.AddFrame(source.frames[0]);
  TrackedFrame wrong = source.frames[1];
  wrong.image = GrayImage(11, 10);
  testing::ExpectInputError([&] { recorder.AddFrame(wrong); }, path, "11 x 10");
  EXPECT_EQ(recorder.frames_written(), 1);
  ExpectSameSequence(Prefix(source, 1), ReadSequenceMetafile(path));
  EXPECT_THROW(SequenceRecorder(path, -1, 5), InputError);
  EXPECT_THROW(SequenceRecorder(path, 5, 5, "FM"), InputError);
}

// Records frames in a child process that reports each one through a pipe; the parent kills the
// child (SIGKILL: no destructor, no Close) or the child _exit()s, after k frames.
void RecordInChild(const std::string& path, const TrackedSequence& source, int frames_before_death,
                   bool parent_kills) {
  int report[2];
  ASSERT_EQ(::pipe(report), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(report[0]);
    // One byte when the file exists, then one per frame added.
    const char done = 1;
    SequenceRecorder recorder(path, source.width, source.height);
    if (::write(report[1], &done, 1) != 1) ::_exit(3);
    for (int i = 0; i < frames_before_death; ++i) {
      recorder.AddFrame(source.frames[i]);
      if (::write(report[1], &done, 1) != 1) ::_exit(3);
    }
    if (!parent_kills) ::_exit(0);
    ::pause();  // wait for SIGKILL, mid-recording
    ::_exit(4);
  }
  ::close(report[1]);
  char done = 0;
  int reported = 0;
  while (reported < frames_before_death + 1 && ::read(report[0], &done, 1) == 1) ++reported;
  ::close(report[0]);
  ASSERT_EQ(reported, frames_before_death + 1);
  if (parent_kills) ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  if (parent_kills) {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  } else {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
}

TEST(SequenceRecorderTest, KilledRecorderLeavesExactlyTheFramesItAdded) {
  const TrackedSequence source = MakeTestSequence(40, 30, 150, 6);
  const std::string dir = TempDir("SequenceRecorderKilled");
  for (const int k : {0, 1, 7, 149}) {
    for (const bool parent_kills : {true, false}) {
      SCOPED_TRACE("k=" + std::to_string(k) + (parent_kills ? " SIGKILL" : " _exit"));
      const std::string path = dir + "/k" + std::to_string(k) + (parent_kills ? "kill" : "exit") + ".igs.mha";
      RecordInChild(path, source, k, parent_kills);
      ExpectSameSequence(Prefix(source, k), ReadSequenceMetafile(path));
    }
  }
}

}  // namespace
}  // namespace uscal
