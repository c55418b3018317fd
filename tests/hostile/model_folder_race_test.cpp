// model_folder_race_test.cpp: attackers change the model's folder while the model loads, over and over.
// One swaps a buffer file for a symlink to a file outside the folder: before, the folder check and the
// open were separate steps and 100 of 1500 loads read the outside file; now every file is opened beneath
// the folder's descriptor and checked on that descriptor. The other exchanges the whole folder with
// another (renameat2 RENAME_EXCHANGE): before, the model file was opened by its path and the folder by
// its path again afterwards, and about one load in fifteen took its buffer from the other folder; now the
// folder is opened first and the model file relative to it, so a load sees one folder or the other.
#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "gltf/load_model.h"
#include "temp_folder.h"

namespace qv {
namespace {

void write_floats(const std::string& path, float scale) {
  const float positions[9] = {0, 0, 0, scale, 0, 0, 0, scale, 0};
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(positions), sizeof positions);
}

// One triangle `width` wide from buf.bin, and the folder's name as the generator.
std::string scene_reading_buf(const std::string& generator) {
  return R"({"asset":{"version":"2.0","generator":")" + generator +
         R"("},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"buffers":[{"byteLength":36,"uri":"buf.bin"}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

TEST(ModelFolderRace, AnExchangedFolderNeverMixesTwoModels) {
  TempFolder folder;
  namespace fs = std::filesystem;
  // Folder "a" holds model a and its 1-wide triangle, "b" model b and a 1000-wide one, under the same names.
  for (const auto& [name, width] : {std::pair<std::string, float>{"a", 1.0f}, {"b", 1000.0f}}) {
    fs::create_directory(folder.file(name));
    write_floats(folder.file(name + "/buf.bin"), width);
    std::ofstream(folder.file(name + "/scene.gltf")) << scene_reading_buf(name);
  }
  std::atomic<bool> stop{false};
  std::atomic<int> exchanges{0};
  std::thread attacker([&] {
    const int parent = ::open(folder.path().c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
    while (!stop.load()) {
      if (::renameat2(parent, "a", parent, "b", RENAME_EXCHANGE) == 0) ++exchanges;
    }
    ::close(parent);
  });
  int loaded = 0, from_a = 0, mixed = 0;
  for (int i = 0; i < 3000; ++i) {
    const Expected<LoadedModel> result = load_model(folder.file("a/scene.gltf"));
    if (!result.has_value()) continue;
    ++loaded;
    const bool model_a = result->summary.generator == "a";
    const bool buffer_a = result->mesh.bounds.max.x < 10.0f;
    from_a += model_a;
    mixed += model_a != buffer_a;
  }
  stop = true;
  attacker.join();
  ASSERT_GT(exchanges.load(), 0) << "renameat2(RENAME_EXCHANGE) is not supported here";
  EXPECT_EQ(mixed, 0) << "of " << loaded << " loads, " << from_a << " of model a";
  EXPECT_GT(from_a, 0);
  EXPECT_LT(from_a, loaded) << "the attacker never won a race: the test tested nothing";
}

TEST(ModelFolderRace, ASwappedSymlinkNeverReadsOutside) {
  TempFolder folder;
  namespace fs = std::filesystem;
  fs::create_directory(folder.file("model"));
  write_floats(folder.file("outside.bin"), 1000.0f);    // the secret: a triangle 1000 wide
  write_floats(folder.file("model/inside.bin"), 1.0f);  // the real buffer: 1 wide
  std::ofstream(folder.file("model/scene.gltf"))
      << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"buffers":[{"byteLength":36,"uri":"buf.bin"}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
  const std::string buffer = folder.file("model/buf.bin");
  const std::string regular = folder.file("model/regular.tmp"), link = folder.file("model/link.tmp");
  std::atomic<bool> stop{false};
  // rename() swaps atomically between a regular file and an absolute symlink to the outside file.
  std::thread attacker([&] {
    for (bool flip = false; !stop.load(); flip = !flip) {
      if (flip) {
        fs::copy_file(folder.file("model/inside.bin"), regular, fs::copy_options::overwrite_existing);
        ::rename(regular.c_str(), buffer.c_str());
      } else {
        ::unlink(link.c_str());
        ::symlink(folder.file("outside.bin").c_str(), link.c_str());
        ::rename(link.c_str(), buffer.c_str());
      }
    }
  });
  int loaded = 0, refused = 0, outside = 0;
  for (int i = 0; i < 1500; ++i) {
    const Expected<LoadedModel> result = load_model(folder.file("model/scene.gltf"));
    if (!result.has_value()) {
      ++refused;
      continue;
    }
    ++loaded;
    if (result->mesh.bounds.max.x > 10.0f) ++outside;
  }
  stop = true;
  attacker.join();
  EXPECT_EQ(outside, 0) << loaded << " loaded, " << refused << " refused";
  EXPECT_GT(loaded, 0);
  EXPECT_GT(refused, 0) << "the attacker never won a race: the test tested nothing";
}

}  // namespace
}  // namespace qv
