// hostile_signals_test.cpp: signals and streams that used to kill quatview without a word, and the
// outputs of one command committed together. `ulimit -f` (SIGXFSZ at its default) and a closed stdout
// pipe (SIGPIPE) are a failed write: exit 3, one line, no temporary; SIGQUIT, SIGUSR1, SIGUSR2 and
// SIGALRM mid-write leave the old file or the complete new one, and no temporary; an input swapped for a
// FIFO while it is opened is refused, never waited on.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "hostile_files.h"
#include "run_process.h"
#include "temp_folder.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

const std::string& kBin = kQuatview;
const std::string& kModel = kBundledModel;

std::string q(const std::string& word) { return shell_quote(word); }

class HostileSignals : public ::testing::Test {
 protected:
  TempFolder folder_;
  std::string file(const std::string& name) const { return folder_.file(name); }
};

TEST_F(HostileSignals, AFileSizeLimitIsExitThreeNotDeathBySigxfsz) {
  const std::string png = file("out.png");
  std::ofstream(png) << "old";
  // The shell leaves SIGXFSZ at its default, which kills (exit 153) and left the temporary behind.
  const ProcessRun r =
      run_process("ulimit -f 16; exec " + q(kBin) + " render " + q(kModel) + " --size 512x512 -o " + q(png), 60);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "File too large")) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_EQ(read_all(png), "old");
  EXPECT_EQ(names_in(folder_.path()), (std::set<std::string>{"out.png"}));
}

TEST_F(HostileSignals, AClosedStdoutPipeIsExitThreeWithOneLine) {
  for (const std::string& command : {std::string("rotation convert quat:1,0,0,0"), "info " + q(kModel)}) {
    // `| true` has exited when quatview writes: the write meets a closed pipe (SIGPIPE, exit 141, no
    // message, before).
    const std::string line = "( sleep 0.5; " + q(kBin) + " " + command + " 2> " + q(file("err")) + "; echo $? > " +
                             q(file("code")) + " ) | true";
    const ProcessRun r = run_process(line, 30);
    ASSERT_FALSE(r.timed_out);
    EXPECT_EQ(read_all(file("code")), "3\n") << command << "\n" << read_all(file("err"));
    const std::string err = read_all(file("err"));
    EXPECT_TRUE(contains(err, "cannot write to standard output (Broken pipe)")) << command << "\n" << err;
    EXPECT_EQ(line_count(err), 1) << err;
  }
}

TEST_F(HostileSignals, QuitUsr1Usr2AndAlrmMidWriteLeaveNoTemporary) {
  const std::string glb = file("sphere.glb");
  const ProcessRun reference =
      run_process("exec " + q(kBin) + " generate sphere --triangles 1000000 -o " + q(file("reference.glb")));
  ASSERT_EQ(reference.exit_code, 0);
  const std::string complete = file_sha256(file("reference.glb"));
  ASSERT_EQ(run_process("exec " + q(kBin) + " generate aircraft -o " + q(glb)).exit_code, 0);
  const std::string old = file_sha256(glb);
  const char* signals[] = {"QUIT", "USR1", "USR2", "ALRM"};
  // The temporary exists in the last part of the run (the mesh is made first, the write and its fsync
  // come last): the signals arrive over the second half of the reference run's time.
  for (int i = 0; i < 12; ++i) {
    const char* signal = signals[i % 4];
    const int delay_ms = static_cast<int>(reference.seconds * 1000.0 * (0.5 + 0.045 * i));
    const std::string line = "ulimit -c 0; " + q(kBin) + " generate sphere --triangles 1000000 -o " + q(glb) +
                             " >/dev/null 2>&1 & pid=$!; sleep " + std::to_string(delay_ms / 1000.0) + "; kill -" +
                             signal + " $pid 2>/dev/null; wait $pid; true";
    run_process("exec sh -c " + shell_quote(line), 60);
    const std::string now = file_sha256(glb);
    EXPECT_TRUE(now == old || now == complete) << "after " << delay_ms << " ms and SIG" << signal;
    for (const std::string& name : names_in(folder_.path()))
      EXPECT_FALSE(contains(name, ".tmp-")) << name << " after SIG" << signal << " at " << delay_ms << " ms";
  }
}

TEST_F(HostileSignals, APngThatFailsLeavesStateJsonAsItWasToo) {
  const std::string png = file("out.png"), state = file("state.json");
  std::ofstream(png) << "old picture";
  std::ofstream(state) << "{\"old\":true}\n";
  // 16 KiB: the 512x512 PNG does not fit, STATE.json (a few KiB) does. STATE.json was placed before the
  // PNG was written, so a failed PNG left a new STATE.json beside the old picture.
  const ProcessRun r = run_process("ulimit -f 16; exec " + q(kBin) + " render " + q(kModel) + " --size 512x512 -o " +
                                       q(png) + " --state-out " + q(state),
                                   60);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(read_all(state), "{\"old\":true}\n");
  EXPECT_EQ(read_all(png), "old picture");
  EXPECT_EQ(names_in(folder_.path()), (std::set<std::string>{"out.png", "state.json"}));
  // Unlimited, both are placed.
  const ProcessRun ok = run_process(
      "exec " + q(kBin) + " render " + q(kModel) + " --size 512x512 -o " + q(png) + " --state-out " + q(state), 60);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(contains(read_all(state), "\"orientation\""));
  EXPECT_NE(read_all(png), "old picture");
}

// --panels swapped between a regular file and a FIFO while the render starts: the name was checked with
// is_regular_file and then opened again by name, so a swap between the two opened the FIFO and hung the
// render. Opened once and checked on its descriptor, each run reads the file or refuses the FIFO at once.
TEST_F(HostileSignals, APanelsFileSwappedForAFifoNeverHangsTheRender) {
  std::ofstream(file("regular.ini")) << "[Window][Model]\nCollapsed=0\n";
  ASSERT_EQ(::mkfifo(file("pipe").c_str(), 0600), 0);
  std::atomic<bool> stop{false};
  std::thread swapper([&] {
    // panels.ini is a symlink, replaced by rename (atomic) to point at one and then the other.
    for (int i = 0; !stop.load(); ++i) {
      const std::string next = file("next.ini");
      ::unlink(next.c_str());
      if (::symlink(file(i % 2 ? "pipe" : "regular.ini").c_str(), next.c_str()) == 0)
        ::rename(next.c_str(), file("panels.ini").c_str());
    }
  });
  int hung = 0, read = 0, refused = 0;
  for (int run = 0; run < 24; ++run) {
    const ProcessRun r = run_process("exec " + q(kBin) + " render " + q(kModel) + " --size 32x32 --ui --panels " +
                                         q(file("panels.ini")) + " -o " + q(file("out.png")),
                                     10);
    if (r.timed_out) ++hung;
    if (r.exit_code == 0) ++read;
    if (r.exit_code == 2 && contains(r.output, "not a regular file")) ++refused;
  }
  stop = true;
  swapper.join();
  EXPECT_EQ(hung, 0);
  EXPECT_EQ(read + refused, 24) << read << " read, " << refused << " refused";
  RecordProperty("read", read);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace qv
