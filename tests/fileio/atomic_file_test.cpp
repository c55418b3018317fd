// Tests of fileio/atomic_file.h, atomic_file_set.h and new_file.h: a temporary's name fits NAME_MAX
// whatever the target's length; the outputs of a set are placed together or none; new names never
// replace a file.
#include <climits>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fileio/atomic_file.h"
#include "fileio/atomic_file_set.h"
#include "fileio/new_file.h"
#include "temp_folder.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

TEST(AtomicFile, TheTemporaryOfTheLongestLegalNameFitsNameMax) {
  TempFolder folder;
  for (const std::size_t length : {1u, 200u, 240u, 250u, 255u}) {
    const std::string target = folder.file(std::string(length, 'n'));
    const std::string temporary = sibling_temporary_name(target, "tmp");
    const std::string name = fs::path(temporary).filename().string();
    EXPECT_LE(name.size(), std::size_t(NAME_MAX)) << length;
    EXPECT_EQ(name.front(), '.');
    EXPECT_NE(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_EQ(fs::path(temporary).parent_path(), folder.path());
    const Expected<void> written = write_file_atomically(target, "bytes");
    ASSERT_TRUE(written.has_value()) << length << ": " << written.error().message;
    EXPECT_EQ(read_all(target), "bytes");
  }
  EXPECT_EQ(names_in(folder.path()).size(), 5u);  // the five targets, no temporary
}

TEST(AtomicFile, ANameCutForItsTemporaryEndsOnACharacterBoundary) {
  TempFolder folder;
  std::string name;
  while (name.size() < 250) name += "\xC3\xA4";  // ä, two bytes each
  const std::string temporary = fs::path(sibling_temporary_name(folder.file(name), "tmp")).filename().string();
  const std::size_t cut = temporary.find(".tmp-");
  ASSERT_NE(cut, std::string::npos);
  EXPECT_EQ((cut - 1) % 2, 0u) << "a UTF-8 character was split: " << temporary;
}

TEST(AtomicFileSet, AllOutputsArePlacedTogether) {
  TempFolder folder;
  write_text(folder.file("a.png"), "old a");
  AtomicFileSet files;
  ASSERT_TRUE(files.add(folder.file("a.png"), "new a").has_value());
  ASSERT_TRUE(files.add(folder.file("b.json"), "new b").has_value());
  // Nothing is placed before the commit.
  EXPECT_EQ(read_all(folder.file("a.png")), "old a");
  EXPECT_FALSE(fs::exists(folder.file("b.json")));
  ASSERT_TRUE(files.commit().has_value());
  EXPECT_EQ(read_all(folder.file("a.png")), "new a");
  EXPECT_EQ(read_all(folder.file("b.json")), "new b");
  EXPECT_EQ(names_in(folder.path()), (std::set<std::string>{"a.png", "b.json"}));
}

TEST(AtomicFileSet, OneFailedOutputLeavesEveryTargetAsItWas) {
  TempFolder folder;
  write_text(folder.file("state.json"), "old state");
  AtomicFileSet files;
  ASSERT_TRUE(files.add(folder.file("state.json"), "new state").has_value());
  ASSERT_TRUE(files.add(folder.file("picture.png"), "new picture").has_value());
  // The second target turns into a folder after its temporary was written: its commit must fail, and
  // the first output must not be placed either.
  fs::create_directory(folder.file("picture.png"));
  const Expected<void> committed = files.commit();
  ASSERT_FALSE(committed.has_value());
  EXPECT_NE(committed.error().message.find("picture.png"), std::string::npos) << committed.error().message;
  EXPECT_EQ(read_all(folder.file("state.json")), "old state");
  EXPECT_TRUE(fs::is_directory(folder.file("picture.png")));
  EXPECT_EQ(names_in(folder.path()), (std::set<std::string>{"state.json", "picture.png"}));
}

TEST(AtomicFileSet, AnAbandonedSetLeavesNoTemporary) {
  TempFolder folder;
  {
    AtomicFileSet files;
    ASSERT_TRUE(files.add(folder.file("x"), "x").has_value());
  }
  EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(NewFile, TwoFilesOfOneStemGetTwoNamesAndNothingIsReplaced) {
  TempFolder folder;
  const std::string pictures = folder.file("Pictures/quatview");  // made as needed
  write_text(folder.file("keep"), "");
  const Expected<std::string> first = write_new_file(pictures, "quatview-20261221-120000", ".png", "one", "PNG");
  const Expected<std::string> second = write_new_file(pictures, "quatview-20261221-120000", ".png", "two", "PNG");
  const Expected<std::string> third = write_new_file(pictures, "quatview-20261221-120000", ".png", "three", "PNG");
  ASSERT_TRUE(first && second && third);
  EXPECT_EQ(*first, pictures + "/quatview-20261221-120000.png");
  EXPECT_EQ(*second, pictures + "/quatview-20261221-120000-2.png");
  EXPECT_EQ(*third, pictures + "/quatview-20261221-120000-3.png");
  EXPECT_EQ(read_all(*first), "one");
  EXPECT_EQ(read_all(*second), "two");
  EXPECT_EQ(read_all(*third), "three");
  EXPECT_EQ(names_in(pictures).size(), 3u);
}

TEST(NewFile, AnExistingFileOrLinkOfTheNameIsPassedOver) {
  TempFolder folder;
  write_text(folder.file("shot.png"), "mine");
  fs::create_symlink(folder.file("elsewhere"), folder.file("shot-2.png"));  // dangling: still a name taken
  const Expected<std::string> written = write_new_file(folder.path().string(), "shot", ".png", "new", "PNG");
  ASSERT_TRUE(written.has_value()) << written.error().message;
  EXPECT_EQ(*written, folder.file("shot-3.png"));
  EXPECT_EQ(read_all(folder.file("shot.png")), "mine");
  EXPECT_FALSE(fs::exists(folder.file("elsewhere")));
}

TEST(NewFile, AFolderThatCannotBeMadeIsOneError) {
  TempFolder folder;
  write_text(folder.file("file"), "");
  const Expected<std::string> written = write_new_file(folder.file("file/sub"), "shot", ".png", "x", "PNG");
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(written.error().kind, ErrorKind::cannot_write);
  EXPECT_NE(written.error().message.find("is a regular file"), std::string::npos) << written.error().message;
}

}  // namespace
}  // namespace qv
