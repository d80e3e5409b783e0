#include "core/atomic_output.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/input_error.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;

TEST(AtomicOutputTest, NothingAppearsUntilCommit) {
  TempDir dir;
  const std::string a = dir.File("a.csv"), b = dir.File("b.csv");
  {
    AtomicOutputGroup group;
    group.Open(a) << "1\n";
    group.Open(b) << "2\n";
    EXPECT_FALSE(std::filesystem::exists(a));
    group.Commit();
  }
  EXPECT_EQ(testing::ReadText(a), "1\n");
  EXPECT_EQ(testing::ReadText(b), "2\n");
}

TEST(AtomicOutputTest, AbandonedGroupLeavesNoFileAndKeepsTheOldOne) {
  TempDir dir;
  const std::string a = dir.Write("a.csv", "old\n");
  {
    AtomicOutputGroup group;
    group.Open(a) << "new, half written";
    group.Open(dir.File("b.csv")) << "x";
    // an error happens here: no Commit()
  }
  EXPECT_EQ(testing::ReadText(a), "old\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(AtomicOutputTest, UnwritableFolderIsInputError) {
  AtomicOutputGroup group;
  EXPECT_THROW(group.Open("/nonexistent-folder/x.csv"), InputError);
}

}  // namespace
}  // namespace hoverlab
