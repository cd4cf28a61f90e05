#include "core/util/atomic_file.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/util/errors.h"
#include "core/util/input_file.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

TEST(AtomicFileTest, WritesAndReadsBack) {
  const std::string dir = testing::TempDir("AtomicFileTest_WritesAndReadsBack");
  const std::string path = dir + "/a.txt";
  WriteFileAtomically(path, "hello");
  EXPECT_EQ(ReadWholeFile(path), "hello");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(AtomicFileTest, AbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const std::string dir = testing::TempDir("AtomicFileTest_Abandoned");
  const std::string path = dir + "/a.txt";
  WriteFileAtomically(path, "old");
  {
    AtomicFileWriter writer(path);
    writer.Write("new but never committed");
  }
  EXPECT_EQ(ReadWholeFile(path), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(AtomicFileTest, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(WriteFileAtomically("/nonexistent-folder/x.txt", "x"), InputError);
  EXPECT_THROW(ReadWholeFile("/nonexistent-folder/x.txt"), InputError);
}

TEST(AtomicFileTest, FilesWrittenTogetherAreAllOrNothing) {
  const std::string dir = testing::TempDir("AtomicFileTest_Together");
  WriteFilesAtomically({{dir + "/a.txt", "a"}, {dir + "/b.txt", "b"}});
  EXPECT_EQ(ReadWholeFile(dir + "/a.txt"), "a");
  EXPECT_EQ(ReadWholeFile(dir + "/b.txt"), "b");
  // The second file's folder does not exist: the first is not written either, and no
  // temporary file is left.
  EXPECT_THROW(WriteFilesAtomically({{dir + "/c.txt", "c"}, {"/nonexistent-folder/d.txt", "d"}}), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.txt"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);
}

// Before: a writer killed with -9 left OUT.tmp-PID behind (up to 153 MB), never cleaned.
TEST(AtomicFileTest, TemporariesOfDeadProcessesAreRemovedOnTheNextWrite) {
  const std::string dir = testing::TempDir("AtomicFileTest_Stale");
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);  // reaped: that pid is no process now
  const std::string stale = dir + "/a.txt.tmp-" + std::to_string(dead);
  const std::string alive = dir + "/a.txt.tmp-" + std::to_string(::getppid());  // a live writer
  const std::string other = dir + "/b.txt.tmp-" + std::to_string(dead);         // another target
  for (const std::string& path : {stale, alive, other}) WriteFileAtomically(path, "left over");
  WriteFileAtomically(dir + "/a.txt", "new");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(alive));
  EXPECT_TRUE(std::filesystem::exists(other));
  EXPECT_EQ(ReadWholeFile(dir + "/a.txt"), "new");
}

// Before: detect-lines X.igs.mha --out X.igs.mha replaced a recording with a CSV.
TEST(AtomicFileTest, AnInputOfThisProcessIsNeverAnOutput) {
  const std::string dir = testing::TempDir("AtomicFileTest_OverInput");
  WriteFileAtomically(dir + "/in.csv", "precious");
  std::filesystem::create_symlink(dir + "/in.csv", dir + "/link.csv");
  RememberInputs(true);
  ReadTextFile(dir + "/in.csv");
  for (const std::string& out : {dir + "/in.csv", dir + "/link.csv", dir + "/./in.csv"}) {
    try {
      WriteFileAtomically(out, "overwritten");
      ADD_FAILURE() << out << " was written over an input";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), out + ": is an input of this command (" + dir +
                                           "/in.csv); choose another output path");
    }
  }
  EXPECT_NO_THROW(WriteFileAtomically(dir + "/out.csv", "fine"));
  RememberInputs(false);
  EXPECT_EQ(ReadWholeFile(dir + "/in.csv"), "precious");
  EXPECT_NO_THROW(WriteFileAtomically(dir + "/in.csv", "may be replaced when not remembering"));
}

}  // namespace
}  // namespace uscal
