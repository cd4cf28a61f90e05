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

}  // namespace
}  // namespace uscal
