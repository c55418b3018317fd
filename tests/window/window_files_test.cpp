// Files the real window writes (Xvfb, xdotool; drive_window.sh gives each run its own XDG_CONFIG_HOME
// and pictures folder): the settings go to $XDG_CONFIG_HOME/quatview/imgui.ini, not to the folder the
// window runs in, with the recent files absolute; a FIFO or a link to a device planted as that file is
// neither waited on nor replaced; F12 screenshots go to the Model panel's folder under names that never
// collide, and F9 does not end the recording --record names; a folder typed into the Model panel is
// where the next screenshot goes, and is kept.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "window_run.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::set<std::string> files_in(const std::string& folder) {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) names.insert(entry.path().filename().string());
  return names;
}

TEST(WindowFiles, SettingsGoToTheConfigFolderWithRecentFilesAbsolute) {
  const WindowRun run = run_window("files_settings", "still");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_FALSE(contains(run.notes, "imgui.ini in the current folder")) << run.notes;
  const std::string ini = read_text(run.dir + "/config/quatview/imgui.ini");
  EXPECT_TRUE(contains(ini, "[quatview][Panels]")) << ini;
  EXPECT_TRUE(contains(ini, "\nrecent=/")) << ini;
  EXPECT_TRUE(contains(ini, "[Window][Trackball]")) << ini;
}

TEST(WindowFiles, APlantedFifoOrDeviceLinkIsNeitherWaitedOnNorReplaced) {
  {
    const PreparedConfig config("files_fifo");
    ASSERT_EQ(::mkfifo(config.settings_file().c_str(), 0600), 0);
    const WindowRun run = run_window("files_fifo", "still");  // a FIFO read by ImGui hung the window
    EXPECT_EQ(run.exit_code, 0);
    const std::string err = read_text(run.dir + "/stderr");
    EXPECT_TRUE(contains(err, "FIFO")) << err;
    struct stat info {};
    ASSERT_EQ(::lstat(config.settings_file().c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
  }
  {
    const PreparedConfig config("files_device");
    fs::create_symlink("/dev/null", config.settings_file());
    const WindowRun run = run_window("files_device", "still");
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_TRUE(fs::is_symlink(config.settings_file()));
    struct stat info {};
    ASSERT_EQ(::stat("/dev/null", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
    EXPECT_TRUE(contains(read_text(run.dir + "/stderr"), "character device")) << read_text(run.dir + "/stderr");
  }
}

TEST(WindowFiles, ScreenshotsNeverShareANameAndF9KeepsTheRecordingOfRecord) {
  const WindowRun run = run_window("files_screenshots", "screenshots");
  EXPECT_EQ(run.exit_code, 0);
  const std::string pictures = run.dir + "/pictures/quatview";
  const std::set<std::string> names = files_in(pictures);
  // F12, F12, Shift+F12 within a second or two: three files, each a whole PNG; no recording beside them.
  ASSERT_EQ(names.size(), 3u) << pictures;
  for (const std::string& name : names) {
    EXPECT_EQ(fs::path(name).extension(), ".png") << name;
    const Expected<Image> image = read_png(pictures + "/" + name);
    EXPECT_TRUE(image.has_value()) << name;
  }
  // F9 came first: the --record file still holds the whole session, the O presses after it included (F9
  // ended it before, and it was not written at exit), and no second recording was made.
  const std::string record = read_text(run.dir + "/record.jsonl");
  std::size_t o_presses = 0;
  for (std::size_t at = record.find("\"key\":\"o\""); at != std::string::npos;
       at = record.find("\"key\":\"o\"", at + 1))
    ++o_presses;
  EXPECT_EQ(o_presses, 2u) << record;
  for (const std::string& name : files_in(run.dir)) {
    if (name == "record.jsonl") continue;
    EXPECT_NE(fs::path(name).extension(), ".jsonl") << name;
  }
}

TEST(WindowFiles, AFolderTypedInTheModelPanelIsWhereScreenshotsGoAndIsKept) {
  const PreparedConfig config("files_folder");
  {
    // The Model panel open (its field is then at (1100, 485) in the 1280x800 window).
    std::FILE* ini = std::fopen(config.settings_file().c_str(), "w");
    ASSERT_NE(ini, nullptr);
    std::fputs("[Window][Model]\nCollapsed=0\n", ini);
    std::fclose(ini);
  }
  const WindowRun run = run_window("files_folder", "output_folder", 1100, 485);
  EXPECT_EQ(run.exit_code, 0);
  const std::set<std::string> names = files_in(run.dir + "/chosen");
  ASSERT_EQ(names.size(), 1u) << read_text(run.dir + "/stderr");
  EXPECT_EQ(fs::path(*names.begin()).extension(), ".png");
  EXPECT_TRUE(files_in(run.dir + "/pictures/quatview").empty());
  EXPECT_TRUE(contains(read_text(config.settings_file()), "\noutput_folder=" + run.dir + "/chosen\n"))
      << read_text(config.settings_file());
}

}  // namespace
}  // namespace qv
