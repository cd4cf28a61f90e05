#include "core/util/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/util/errors.h"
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

}  // namespace
}  // namespace uscal
