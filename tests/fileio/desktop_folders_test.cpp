// Tests of fileio/desktop_folders.h and fileio/regular_file.h's bounded read: the folders follow the XDG
// Base Directory specification and xdg-user-dirs' user-dirs.dirs (values hand-worked from the
// specifications' examples), and a whole-file read refuses FIFOs and devices at once and stays within
// its bound.
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "fileio/desktop_folders.h"
#include "fileio/regular_file.h"
#include "temp_folder.h"

namespace qv {
namespace {

EnvironmentLookup table(std::map<std::string, std::string> values) {
  return [values = std::move(values)](const char* name) -> const char* {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : it->second.c_str();
  };
}

TEST(DesktopFolders, SettingsFollowXdgConfigHomeElseHome) {
  EXPECT_EQ(settings_folder(table({{"HOME", "/users/ada"}})), "/users/ada/.config/quatview");
  EXPECT_EQ(settings_folder(table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", "/cfg"}})), "/cfg/quatview");
  // A relative XDG_CONFIG_HOME is invalid and ignored (the specification).
  EXPECT_EQ(settings_folder(table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", "cfg"}})),
            "/users/ada/.config/quatview");
  EXPECT_EQ(settings_folder(table({})), "");
  EXPECT_EQ(settings_folder(table({{"HOME", "relative"}})), "");
}

TEST(DesktopFolders, UserDirsGivesThePicturesFolderAsTheShellWould) {
  const std::string home = "/users/ada";
  // The file xdg-user-dirs-update writes (English locale).
  const std::string standard =
      "# This file is written by xdg-user-dirs-update\n"
      "XDG_DESKTOP_DIR=\"$HOME/Desktop\"\n"
      "XDG_PICTURES_DIR=\"$HOME/Pictures\"\n"
      "XDG_VIDEOS_DIR=\"$HOME/Videos\"\n";
  EXPECT_EQ(pictures_dir_from_user_dirs(standard, home), "/users/ada/Pictures");
  EXPECT_EQ(pictures_dir_from_user_dirs("XDG_PICTURES_DIR=\"$HOME/Bilder\"\n", home), "/users/ada/Bilder");
  EXPECT_EQ(pictures_dir_from_user_dirs("XDG_PICTURES_DIR=\"/srv/photos/\"", home), "/srv/photos");
  EXPECT_EQ(pictures_dir_from_user_dirs("  XDG_PICTURES_DIR=\"$HOME/My \\\"Shots\\\"\"  \n", home),
            "/users/ada/My \"Shots\"");
  // The last assignment wins, as sourcing the file gives.
  EXPECT_EQ(pictures_dir_from_user_dirs("XDG_PICTURES_DIR=\"$HOME/a\"\nXDG_PICTURES_DIR=\"$HOME/b\"\n", home),
            "/users/ada/b");
  // Unusable values are skipped: relative, unquoted, unterminated, a command substitution, $HOMEx.
  for (const char* bad : {"XDG_PICTURES_DIR=\"Pictures\"", "XDG_PICTURES_DIR=$HOME/Pictures",
                          "XDG_PICTURES_DIR=\"$HOME/Pictures", "XDG_PICTURES_DIR=\"`rm -rf ~`\"",
                          "XDG_PICTURES_DIR=\"$HOMEx/Pictures\"", "# XDG_PICTURES_DIR=\"$HOME/P\"", "", "\n\n"})
    EXPECT_EQ(pictures_dir_from_user_dirs(bad, home), "") << bad;
  EXPECT_EQ(pictures_dir_from_user_dirs("XDG_PICTURES_DIR=\"$HOME/P\"", ""), "");
}

TEST(DesktopFolders, PicturesDefaultFromUserDirsElseTheVariableElsePictures) {
  TempFolder folder;
  const std::string config = folder.file("config");
  std::filesystem::create_directories(config);
  std::ofstream(config + "/user-dirs.dirs") << "XDG_PICTURES_DIR=\"$HOME/Bilder\"\n";
  EXPECT_EQ(default_pictures_folder(table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", config}})),
            "/users/ada/Bilder/quatview");
  // No user-dirs.dirs: the variable, else ~/Pictures.
  const std::string empty = folder.file("empty");
  std::filesystem::create_directories(empty);
  EXPECT_EQ(default_pictures_folder(
                table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", empty}, {"XDG_PICTURES_DIR", "/shots"}})),
            "/shots/quatview");
  EXPECT_EQ(default_pictures_folder(table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", empty}})),
            "/users/ada/Pictures/quatview");
  EXPECT_EQ(default_pictures_folder(table({})), "");
}

TEST(DesktopFolders, AUserDirsFifoIsNotWaitedOn) {
  TempFolder folder;
  ASSERT_EQ(::mkfifo(folder.file("user-dirs.dirs").c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(default_pictures_folder(table({{"HOME", "/users/ada"}, {"XDG_CONFIG_HOME", folder.path().string()}})),
            "/users/ada/Pictures/quatview");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(DesktopFolders, MakeFoldersMakesEveryMissingParent) {
  TempFolder folder;
  const std::string deep = folder.file("a/b/c");
  ASSERT_TRUE(make_folders(deep, 0700).has_value());
  EXPECT_TRUE(std::filesystem::is_directory(deep));
  EXPECT_TRUE(make_folders(deep, 0700).has_value());  // already there
  struct stat info {};
  ASSERT_EQ(::stat(deep.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0077, 0u);
}

TEST(BoundedFile, ReadsTheWholeFileWithinItsBound) {
  TempFolder folder;
  std::ofstream(folder.file("f"), std::ios::binary) << std::string(1000, 'x');
  const Expected<std::string> whole = read_bounded_file(folder.file("f"), 1000);
  ASSERT_TRUE(whole.has_value());
  EXPECT_EQ(whole->size(), 1000u);
  const Expected<std::string> over = read_bounded_file(folder.file("f"), 999);
  ASSERT_FALSE(over.has_value());
  EXPECT_EQ(over.error().message, "is larger than 999 bytes");
  // /proc reports size 0: the bound holds while reading.
  const Expected<std::string> proc = read_bounded_file("/proc/self/status", 10);
  ASSERT_FALSE(proc.has_value());
  EXPECT_EQ(proc.error().message, "is larger than 10 bytes");
}

TEST(BoundedFile, FifosDevicesAndFoldersAreRefusedAtOnce) {
  TempFolder folder;
  ASSERT_EQ(::mkfifo(folder.file("pipe").c_str(), 0600), 0);
  for (const std::string& path : {folder.file("pipe"), std::string("/dev/zero"), folder.path().string()}) {
    const Expected<std::string> read = read_bounded_file(path, 1 << 20);
    ASSERT_FALSE(read.has_value()) << path;
    EXPECT_NE(read.error().message.find("not a regular file"), std::string::npos) << read.error().message;
  }
}

}  // namespace
}  // namespace qv
