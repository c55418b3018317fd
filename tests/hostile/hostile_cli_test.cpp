// hostile_cli_test.cpp: quatview run the way a careless user or an attacker runs it, for its outputs:
// nothing lost (an output that is an input), nothing destroyed (outputs that are not regular files),
// nothing half-written (failed, killed and parallel writes). Each case states what must hold: exit code,
// one clear line, files hashed before and after where data could be lost. hostile_inputs_test.cpp and
// hostile_exits_test.cpp hold the other hostile cases.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "hostile_cli.h"
#include "image/png_io.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

// --- Nothing lost: outputs that are inputs ---

TEST_F(Hostile, RenderOntoItsOwnModelIsRefusedAndTheModelKept) {
  const std::string model = model_copy();
  const std::string before = file_sha256(model);
  const ProcessRun r = quatview("render " + q(model) + " -o " + q(model) + " --size 32x32");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "same file as the model")) << r.output;
  EXPECT_EQ(file_sha256(model), before);
}

TEST_F(Hostile, EveryOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const std::string model = model_copy();
  const std::string script = file("events.jsonl");
  write_text(script, "{\"t\":0,\"event\":\"frame\"}\n");
  const std::string state = file("state.json");
  write_text(state, "{}\n");
  fs::create_hard_link(model, file("hard.glb"));
  fs::create_symlink(model, file("soft.glb"));
  const std::string png = file("out.png");
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"--state-out " + q(model), "--state-out"},
      {"--script " + q(script) + " -o " + q(script), "same file as --script"},
      {"-o " + q(state) + " --state-out " + q(state), "same file as -o"},
      {"-o " + q(png) + " --state-out " + q(folder_.path().string() + "/./out.png"), "same file as -o"},
      {"-o " + q(file("hard.glb")), "same file as the model"},
      {"-o " + q(file("soft.glb")), "same file as the model"},
  };
  const std::string hashes[] = {file_sha256(model), file_sha256(script), file_sha256(state)};
  for (const auto& c : cases) {
    std::string arguments = c.arguments;
    if (!contains(arguments, "-o ")) arguments += " -o " + q(png);
    const ProcessRun r = quatview("render " + q(model) + " " + arguments + " --size 32x32");
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << arguments << "\n" << r.output;
    EXPECT_EQ(file_sha256(model), hashes[0]) << arguments;
    EXPECT_EQ(file_sha256(script), hashes[1]) << arguments;
    EXPECT_EQ(file_sha256(state), hashes[2]) << arguments;
    EXPECT_FALSE(fs::exists(png)) << arguments;
  }
}

// --- Nothing destroyed: outputs that are not regular files ---

TEST_F(Hostile, NonRegularOutputsAreRefusedAndLeftInPlace) {
  const std::string fifo = file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(file("folder"));
  fs::create_symlink(fifo, file("link-to-pipe"));
  fs::create_symlink("/dev/null", file("link-to-null"));
  fs::create_symlink(file("nowhere"), file("dangling"));
  for (const std::string& out :
       {std::string("/dev/null"), fifo, file("folder"), file("link-to-pipe"), file("link-to-null"), file("dangling")}) {
    for (const std::string& command :
         {"render " + q(kModel) + " --size 32x32 -o " + q(out),
          "render " + q(kModel) + " --size 32x32 -o " + q(file("ok.png")) + " --state-out " + q(out)}) {
      const ProcessRun r = quatview(command, 20);
      EXPECT_FALSE(r.timed_out) << command;
      EXPECT_EQ(r.exit_code, 3) << command << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "not a regular file") || contains(r.output, "symbolic link to nothing"))
          << command << "\n"
          << r.output;
      EXPECT_EQ(line_count(r.output), 1) << r.output;
    }
  }
  // generate wants a .glb name: a FIFO and a folder so named.
  ASSERT_EQ(::mkfifo(file("pipe.glb").c_str(), 0600), 0);
  fs::create_directory(file("folder.glb"));
  for (const char* out : {"pipe.glb", "folder.glb"}) {
    const ProcessRun r = quatview("generate aircraft -o " + q(file(out)), 20);
    EXPECT_FALSE(r.timed_out) << out;
    EXPECT_EQ(r.exit_code, 3) << out << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  }
  EXPECT_TRUE(fs::is_fifo(file("pipe.glb")));
  EXPECT_TRUE(fs::is_directory(file("folder.glb")));
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  for (const char* link : {"link-to-pipe", "link-to-null", "dangling"}) {
    ASSERT_EQ(::lstat(file(link).c_str(), &info), 0) << link;
    EXPECT_TRUE(S_ISLNK(info.st_mode)) << link;
  }
  EXPECT_TRUE(fs::is_directory(file("folder")));
  EXPECT_TRUE(fs::is_empty(file("folder")));
  EXPECT_FALSE(fs::exists(file("ok.png")));
}

TEST_F(Hostile, ASymlinkToARegularFileStaysALinkAndItsTargetIsReplaced) {
  ASSERT_EQ(quatview("render " + q(kModel) + " --size 16x16 -o " + q(file("real.png"))).exit_code, 0);
  fs::create_symlink(file("real.png"), file("link.png"));
  const ProcessRun r = quatview("render " + q(kModel) + " --size 20x10 -o " + q(file("link.png")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(file("link.png")));
  const Expected<Image> image = read_png(file("real.png"));
  ASSERT_TRUE(image.has_value()) << image.error().message;
  EXPECT_EQ(image->width, 20);
}

// --- Nothing half-written: failed, killed and parallel writes ---

TEST_F(Hostile, AFailedRenderLeavesTheExistingPngAsItWas) {
  const std::string png = file("out.png");
  ASSERT_EQ(quatview("render " + q(kModel) + " --size 64x64 -o " + q(png)).exit_code, 0);
  const std::string before = file_sha256(png);
  write_text(file("broken.gltf"), "{\"asset\":{\"version\":\"2.0\"},\"meshes\":[{\"primitives\":[]}]}");
  const ProcessRun broken = quatview("render " + q(file("broken.gltf")) + " -o " + q(png));
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_EQ(file_sha256(png), before);
  EXPECT_EQ(names_in(folder_.path()), (std::set<std::string>{"out.png", "broken.gltf"}));
}

// RLIMIT_FSIZE makes every write past 8 KiB fail with EFBIG (SIGXFSZ ignored): a real write failure
// in the middle of the file, as a full disk gives.
TEST_F(Hostile, AWriteThatFailsMidwayLeavesTheOldFileAndNoTemporary) {
  const std::string png = file("out.png"), glb = file("sphere.glb"), state = file("state.json");
  ASSERT_EQ(quatview("render " + q(kModel) + " --size 32x32 -o " + q(png)).exit_code, 0);
  ASSERT_EQ(quatview("generate aircraft -o " + q(glb)).exit_code, 0);
  write_text(state, "{\"old\":true}\n");
  const std::set<std::string> names = names_in(folder_.path());
  const std::string hashes[] = {file_sha256(png), file_sha256(glb), file_sha256(state)};
  auto limited = [&](const std::string& arguments) {
    return run_process("trap '' XFSZ; ulimit -f 16; exec " + shell_quote(kBin) + " " + arguments, 60);
  };
  const ProcessRun big_png = limited("render " + q(kModel) + " --size 512x512 -o " + q(png));
  EXPECT_EQ(big_png.exit_code, 3) << big_png.output;
  EXPECT_TRUE(contains(big_png.output, "File too large")) << big_png.output;
  const ProcessRun big_glb = limited("generate sphere --triangles 20000 -o " + q(glb));
  EXPECT_EQ(big_glb.exit_code, 3) << big_glb.output;
  // STATE.json is written inside the render; its failure is an output that could not be written, the
  // file kept.
  const ProcessRun state_run =
      run_process("trap '' XFSZ; ulimit -f 1; exec " + shell_quote(kBin) + " render " + q(kModel) + " --size 8x8 -o " +
                      q(file("small.png")) + " --state-out " + q(state),
                  60);
  EXPECT_EQ(state_run.exit_code, 3) << state_run.output;
  EXPECT_EQ(file_sha256(png), hashes[0]);
  EXPECT_EQ(file_sha256(glb), hashes[1]);
  EXPECT_EQ(file_sha256(state), hashes[2]);
  EXPECT_EQ(names_in(folder_.path()), names);
}

// A writer killed at any moment leaves the old file or the complete new one. SIGTERM also removes the
// temporary; SIGKILL cannot be caught, so its temporary may stay (hidden, beside the target).
TEST_F(Hostile, AKilledWriterLeavesTheOldFileOrTheCompleteNewOne) {
  const std::string glb = file("sphere.glb");
  ASSERT_EQ(quatview("generate sphere --triangles 1000000 -o " + q(file("reference.glb"))).exit_code, 0);
  const std::string complete = file_sha256(file("reference.glb"));
  ASSERT_EQ(quatview("generate aircraft -o " + q(glb)).exit_code, 0);
  const std::string old = file_sha256(glb);
  int replaced = 0, kept = 0;
  for (int i = 0; i < 12; ++i) {
    const int delay_ms = 20 + 40 * i;
    const char* signal = i % 2 ? "TERM" : "KILL";
    const std::string line = shell_quote(kBin) + " generate sphere --triangles 1000000 -o " + q(glb) +
                             " >/dev/null 2>&1 & pid=$!; sleep " + std::to_string(delay_ms / 1000.0) + "; kill -" +
                             signal + " $pid 2>/dev/null; wait $pid; true";
    run_process("exec sh -c " + shell_quote(line), 60);
    const std::string now = file_sha256(glb);
    EXPECT_TRUE(now == old || now == complete) << "after " << delay_ms << " ms and SIG" << signal;
    (now == complete ? replaced : kept)++;
    if (i % 2) {  // SIGTERM: no temporary left behind
      for (const std::string& name : names_in(folder_.path()))
        EXPECT_FALSE(contains(name, ".tmp-") && contains(name, "sphere.glb") && i % 2) << name << " after SIGTERM";
    }
    for (const std::string& name : names_in(folder_.path()))
      if (contains(name, ".tmp-")) fs::remove(file(name));
  }
  RecordProperty("kept", kept);
  RecordProperty("replaced", replaced);
}

TEST_F(Hostile, ParallelRendersToOnePathEachLeaveACompleteFile) {
  const std::string png = file("shared.png");
  std::string line;
  for (int i = 0; i < 8; ++i) {
    const std::string size = std::to_string(40 + 8 * i) + "x" + std::to_string(30 + 2 * i);
    line += "(" + shell_quote(kBin) + " render " + q(kModel) + " --size " + size + " -o " + q(png) +
            " >/dev/null 2>&1; echo $? > " + q(file("code" + std::to_string(i))) + ") & ";
  }
  const ProcessRun r = run_process("exec sh -c " + shell_quote(line + "wait"), 120);
  ASSERT_FALSE(r.timed_out);
  for (int i = 0; i < 8; ++i) {
    std::ifstream in(file("code" + std::to_string(i)));
    int code = -1;
    in >> code;
    EXPECT_EQ(code, 0) << "writer " << i;
  }
  const Expected<Image> image = read_png(png);
  ASSERT_TRUE(image.has_value())
      << image.error().message;  // a mix of two writers' bytes does not decode (the IEND check)
  const int i = (image->width - 40) / 8;
  ASSERT_GE(i, 0);
  ASSERT_LT(i, 8);
  EXPECT_EQ(image->height, 30 + 2 * i);
  // Byte for byte the file that writer makes alone.
  ASSERT_EQ(quatview("render " + q(kModel) + " --size " + std::to_string(image->width) + "x" +
                     std::to_string(image->height) + " -o " + q(file("alone.png")))
                .exit_code,
            0);
  EXPECT_EQ(file_sha256(png), file_sha256(file("alone.png")));
  for (const std::string& name : names_in(folder_.path())) EXPECT_FALSE(contains(name, ".tmp-")) << name;
}

}  // namespace
}  // namespace qv
