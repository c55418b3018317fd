// A set of outputs is committed together: all targets replaced, or, when any file of the set fails,
// none of them touched and no temporary left behind.
#include "fileio/atomic_file_set.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "temp_folder.h"

namespace qv {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::size_t entries(const std::filesystem::path& folder) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()));
}

TEST(AtomicFileSet, NothingIsReplacedBeforeTheCommitAndEverythingAfterIt) {
  TempFolder folder;
  const std::string a = folder.file("a.txt"), b = folder.file("b.txt");
  put(a, "old a");
  AtomicFileSet set;
  ASSERT_TRUE(set.add(a, "new a"));
  ASSERT_TRUE(set.add(b, "new b"));
  EXPECT_EQ(contents(a), "old a");
  EXPECT_FALSE(std::filesystem::exists(b));
  EXPECT_EQ(entries(folder.path()), 3u);  // a and the two temporaries
  ASSERT_TRUE(set.commit());
  EXPECT_EQ(contents(a), "new a");
  EXPECT_EQ(contents(b), "new b");
  EXPECT_EQ(entries(folder.path()), 2u);
  EXPECT_EQ(set.size(), 0u);
}

TEST(AtomicFileSet, AFileThatCannotBeWrittenLeavesEveryTargetAsItWas) {
  TempFolder folder;
  const std::string a = folder.file("a.txt"), dir = folder.file("sub");
  put(a, "old a");
  std::filesystem::create_directory(dir);
  {
    AtomicFileSet set;
    ASSERT_TRUE(set.add(a, "new a"));
    const Expected<void> refused = set.add(dir, "x");  // a directory is never replaced
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().kind, ErrorKind::cannot_write);
    EXPECT_NE(refused.error().message.find("sub"), std::string::npos) << refused.error().message;
  }  // dropped without a commit
  EXPECT_EQ(contents(a), "old a");
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  EXPECT_EQ(entries(folder.path()), 2u);  // no temporary left
}

TEST(AtomicFileSet, HoldsMoreFilesThanTheProcessMayOpen) {
  TempFolder folder;
  // At most 64 descriptors while 200 temporaries are held: none of them may stay open.
  struct rlimit before {};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &before), 0);
  struct rlimit low = before;
  low.rlim_cur = 64;
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &low), 0);
  AtomicFileSet set;
  bool all_added = true;
  for (int i = 0; i < 200 && all_added; ++i)
    all_added = set.add(folder.file(std::to_string(i)), std::to_string(i)).has_value();
  const bool committed = all_added && set.commit().has_value();
  ::setrlimit(RLIMIT_NOFILE, &before);
  ASSERT_TRUE(committed);
  EXPECT_EQ(contents(folder.file("199")), "199");
  EXPECT_EQ(entries(folder.path()), 200u);
}

}  // namespace
}  // namespace qv
