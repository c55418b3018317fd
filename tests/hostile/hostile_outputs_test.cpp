// hostile_outputs_test.cpp: every output of every command in one table, each driven through the same
// checks, so that an output added to a command without its row is the only way to skip them:
//   - an output that is one of the command's inputs (the model, --script, --panels, a reference) is
//     refused (exit 2) and the input kept;
//   - an output that is a FIFO, a directory or a link to a device is refused (exit 3, at once) and left;
//   - a write that fails (`ulimit -f 0`) leaves the file that was there as it was, and no temporary;
//   - a 250-character name (legal: NAME_MAX is 255) is written.
// The window's outputs are checked before a window opens; its writes run under Xvfb (xvfb-run), each with
// its own XDG_CONFIG_HOME, so the user's settings are never touched. The settings file (imgui.ini in
// $XDG_CONFIG_HOME/quatview) is an output too: it may not be an input, and a refused one costs the
// settings only (exit 0, the file left as it was).
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hostile_files.h"
#include "run_process.h"
#include "temp_folder.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

const std::string& kBin = kQuatview;
const std::string& kModel = kBundledModel;

// One output of one command. In `arguments`, OUT is the output's path, MODEL, SCRIPT, PANELS, REF (a
// picture unlike the model's) and BASE (the model's picture) the inputs' (all shell-quoted when
// substituted; no test path holds these words); `extension` is what the command wants the name to end
// in; `written_exit` the exit status of a run that writes it (4: the output of a failed comparison).
struct OutputKind {
  const char* name;
  const char* arguments;
  const char* extension;
  bool window;    // the viewer: its writes need a display (xvfb-run)
  bool settings;  // the settings file: OUT is $XDG_CONFIG_HOME/quatview/imgui.ini, not an argument
  int written_exit = 0;
};

const OutputKind kOutputs[] = {
    {"render --output", "render MODEL --size 64x64 --ui --panels PANELS --script SCRIPT -o OUT", ".png", false, false},
    {"render --state-out", "render MODEL --size 64x64 --ui --panels PANELS --script SCRIPT -o OTHER --state-out OUT",
     ".json", false, false},
    {"render --trace", "render MODEL --size 64x64 --script SCRIPT -o OTHER --trace OUT", ".jsonl", false, false},
    {"render --diff", "render MODEL --size 64x64 --script SCRIPT --reference REF -o OTHER --diff OUT", ".png", false,
     false, 4},
    {"compare --diff", "compare BASE REF --diff OUT", ".png", false, false, 4},
    {"generate --output", "generate aircraft -o OUT", ".glb", false, false},
    {"window --record", "MODEL --exit-after 1 --record OUT", ".jsonl", true, false},
    {"window --state-out", "MODEL --exit-after 1 --state-out OUT", ".json", true, false},
    {"window --screenshot-on-exit", "MODEL --exit-after 1 --screenshot-on-exit OUT", ".png", true, false},
    {"window settings file", "MODEL --exit-after 1", ".ini", true, true},
};

class HostileOutputs : public ::testing::Test {
 protected:
  TempFolder folder_;
  std::string file(const std::string& name) const { return folder_.file(name); }
  std::string config() const { return file("config"); }
  std::string settings_file() const { return config() + "/quatview/imgui.ini"; }

  void SetUp() override {
    fs::copy_file(kModel, file("model.glb"));
    write_text(file("events.jsonl"), "{\"t\":0,\"event\":\"frame\"}\n");
    write_text(file("panels.ini"), "[Window][Model]\nCollapsed=0\n");
    fs::create_directories(config() + "/quatview");
    for (const auto& [name, orientation] :
         {std::pair{"base.png", "axis:0,1,0:0"}, std::pair{"ref.png", "axis:0,1,0:90"}})
      ASSERT_EQ(run_process("exec " + shell_quote(kBin) + " render " + shell_quote(file("model.glb")) +
                            " --size 64x64 --orientation " + orientation + " -o " + shell_quote(file(name)))
                    .exit_code,
                0);
  }

  // The command line of `kind` writing to `out`, with the inputs at `model`, `script`, `panels`.
  std::string command(const OutputKind& kind, const std::string& out, const std::string& model,
                      const std::string& script, const std::string& panels, const std::string& limit = "",
                      const std::string& ref = "", const std::string& base = "") const {
    std::string arguments = kind.arguments;
    const std::pair<std::string, std::string> values[] = {{"OUT", shell_quote(out)},
                                                          {"MODEL", shell_quote(model)},
                                                          {"SCRIPT", shell_quote(script)},
                                                          {"PANELS", shell_quote(panels)},
                                                          {"REF", shell_quote(ref.empty() ? file("ref.png") : ref)},
                                                          {"BASE", shell_quote(base.empty() ? file("base.png") : base)},
                                                          {"OTHER", shell_quote(file("other.png"))}};
    for (const auto& [key, value] : values)
      for (std::size_t at = arguments.find(key); at != std::string::npos; at = arguments.find(key, at + value.size()))
        arguments.replace(at, key.size(), value);
    const std::string run = limit + "exec " + shell_quote(kBin) + " " + arguments;
    const std::string env = "XDG_CONFIG_HOME=" + shell_quote(config()) + " ";
    if (!kind.window) return env + run;
    return env + "exec xvfb-run -a -s '-screen 0 1280x1024x24' sh -c " + shell_quote(run);
  }
  std::string command(const OutputKind& kind, const std::string& out, const std::string& limit = "") const {
    return command(kind, out, file("model.glb"), file("events.jsonl"), file("panels.ini"), limit);
  }

  // The output file of a run: the argument, or for the settings file its fixed place.
  std::string target(const OutputKind& kind, const std::string& name) const {
    return kind.settings ? settings_file() : file(name + kind.extension);
  }

  std::set<std::string> temporaries() const {
    std::set<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(folder_.path()))
      if (contains(entry.path().filename().string(), ".tmp-")) found.insert(entry.path().string());
    return found;
  }
};

// Every file option a command's --help lists is an output with a row above or one of the inputs named
// here: an output added to a command fails this test until the table has its row. (--screenshot-on-exit
// is for tests and has no help line; its row is above all the same.)
TEST_F(HostileOutputs, EveryFileOptionOfEveryCommandHasARow) {
  const std::set<std::string> inputs = {"render --panels", "render --script", "render --reference"};
  std::set<std::string> rows;
  for (const OutputKind& kind : kOutputs) rows.insert(kind.name);
  const std::regex file_option(R"(^\s+(?:-[a-z], )?(--[a-z-]+) ([A-Z][A-Z0-9_]*(?:\.[a-z]+)?)\s)");
  int found = 0;
  for (const std::string command : {"render", "compare", "generate", "info", "rotation", "window"}) {
    const ProcessRun help =
        run_process("exec " + shell_quote(kBin) + (command == "window" ? "" : " " + command) + " --help");
    ASSERT_EQ(help.exit_code, 0) << command;
    std::istringstream lines(help.output);
    for (std::string line; std::getline(lines, line);) {
      std::smatch match;
      if (!std::regex_search(line, match, file_option)) continue;
      const std::string metavar = match[2];
      if (metavar.find("FILE") == std::string::npos && metavar.find('.') == std::string::npos) continue;
      const std::string option = command + " " + match[1].str();
      ++found;
      EXPECT_TRUE(rows.count(option) || inputs.count(option)) << option << " " << metavar << ": no row in kOutputs";
    }
  }
  // render: --output --panels --script --state-out --reference --diff --trace; compare --diff;
  // generate --output; the window's two
  EXPECT_EQ(found, 11);
}

TEST_F(HostileOutputs, NoOutputMayBeAnInput) {
  for (const OutputKind& kind : kOutputs) {
    for (const std::string input : {"MODEL", "SCRIPT", "PANELS", "REF", "BASE"}) {
      if (!contains(kind.arguments, input)) continue;
      // The input is a copy of the model (refused before anything is read); for the settings file, the
      // model is opened from the settings file's place.
      std::string name = "input-" + input;
      std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      const std::string path = kind.settings ? settings_file() : file(name);
      fs::copy_file(kModel, path, fs::copy_options::overwrite_existing);
      const auto given = [&](const char* role, const std::string& usual) { return input == role ? path : usual; };
      const std::string line = command(kind, path, given("MODEL", file("model.glb")),
                                       given("SCRIPT", file("events.jsonl")), given("PANELS", file("panels.ini")), "",
                                       given("REF", file("ref.png")), given("BASE", file("base.png")));
      const std::string before = file_sha256(path);
      const ProcessRun r = run_process(line, 30);
      EXPECT_EQ(r.exit_code, 2) << kind.name << " = " << input << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "same file as")) << kind.name << " = " << input << "\n" << r.output;
      EXPECT_EQ(file_sha256(path), before) << kind.name << " = " << input;
    }
  }
  // The settings file may not be another output either.
  const OutputKind& window_state = *std::find_if(std::begin(kOutputs), std::end(kOutputs), [](const OutputKind& k) {
    return std::string(k.name) == "window --state-out";
  });
  const ProcessRun r = run_process(command(window_state, settings_file()), 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "same file as the settings file")) << r.output;
}

TEST_F(HostileOutputs, OutputsThatAreNotRegularFilesAreRefusedAndLeft) {
  for (const OutputKind& kind : kOutputs) {
    for (const std::string shape : {"fifo", "folder", "device link"}) {
      const std::string path = target(kind, "odd-" + shape);
      fs::remove_all(path);
      if (shape == "fifo") {
        ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
      } else if (shape == "folder") {
        fs::create_directory(path);
      } else {
        fs::create_symlink("/dev/null", path);
      }
      const ProcessRun r = run_process(command(kind, path), 30);
      EXPECT_FALSE(r.timed_out) << kind.name << ", " << shape;
      // A command's output: refused, exit 3. The settings file: the session goes on without settings.
      EXPECT_EQ(r.exit_code, kind.settings ? 0 : 3) << kind.name << ", " << shape << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "not a regular file") || contains(r.output, "is a directory"))
          << kind.name << ", " << shape << "\n"
          << r.output;
      struct stat info {};
      ASSERT_EQ(::lstat(path.c_str(), &info), 0) << kind.name << ", " << shape;
      const bool kept = shape == "fifo"     ? S_ISFIFO(info.st_mode)
                        : shape == "folder" ? S_ISDIR(info.st_mode)
                                            : S_ISLNK(info.st_mode);
      EXPECT_TRUE(kept) << kind.name << ": the " << shape << " was replaced";
      fs::remove_all(path);
    }
  }
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
}

TEST_F(HostileOutputs, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  for (const OutputKind& kind : kOutputs) {
    const std::string path = target(kind, "kept");
    write_text(path, "the old file\n");
    // No file may grow at all (SIGXFSZ, which the shell leaves at its default, is ignored by quatview).
    const ProcessRun r = run_process(command(kind, path, "ulimit -f 0; "), 60);
    EXPECT_FALSE(r.timed_out) << kind.name;
    EXPECT_EQ(r.signal, 0) << kind.name << "\n" << r.output;
    EXPECT_EQ(r.exit_code, kind.settings ? 0 : 3) << kind.name << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "File too large")) << kind.name << "\n" << r.output;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "the old file") << kind.name;
    EXPECT_TRUE(temporaries().empty()) << kind.name << ": " << *temporaries().begin();
    fs::remove(path);
  }
}

TEST_F(HostileOutputs, ALongLegalNameIsWritten) {
  for (const OutputKind& kind : kOutputs) {
    if (kind.settings) continue;  // its name is fixed
    const std::string name = std::string(250 - std::string(kind.extension).size(), 'n') + kind.extension;
    const ProcessRun r = run_process(command(kind, file(name)), 60);
    EXPECT_EQ(r.exit_code, kind.written_exit) << kind.name << "\n" << r.output;
    EXPECT_TRUE(fs::is_regular_file(file(name))) << kind.name;
    EXPECT_GT(fs::file_size(file(name)), 0u) << kind.name;
    fs::remove(file(name));
  }
}

}  // namespace
}  // namespace qv
