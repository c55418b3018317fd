// The still frame's level of detail (mesh/still_level.h, MeshRenderer's still_level) draws the full
// mesh's picture: a 400k-triangle UV sphere with its interaction levels (mesh/mesh_lod.h), framed as the
// viewer frames it, turned, at several sizes and zooms; at each the level the choice takes is drawn
// (OSMesa, PBR shading) and compared with the full mesh's picture by the golden comparison and tolerance
// (image/image_compare.h). The sweep must choose a simplified level somewhere and refuse one somewhere,
// close up on a large picture, where every level differs visibly from the full mesh, none is chosen; and
// zooming in never chooses a coarser level.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "image/image_compare.h"
#include "mesh/mesh_lod.h"
#include "mesh/shapes.h"
#include "platform/osmesa_context.h"
#include "render/frame_target.h"
#include "render/gpu_mesh.h"
#include "render/mesh_renderer.h"
#include "render/read_pixels.h"
#include "viewer/camera.h"

namespace qv {
namespace {

struct Case {
  glm::ivec2 size;
  float zoom;
  bool pbr = true;  // else the flat teaching shading
};

class StillLevelPictures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new MeshData(make_uv_sphere(400000));
    levels_ = new LodSet(build_lod_levels(*mesh_));
  }
  static void TearDownTestSuite() {
    delete levels_;
    delete mesh_;
  }

  // Draws the sphere at `level` (0: the full mesh) into a fresh context of `size`, as the viewer would.
  Image draw(const Case& c, int level, int* chosen = nullptr) {
    Expected<std::unique_ptr<OsmesaContext>> context = OsmesaContext::create(c.size.x, c.size.y);
    EXPECT_TRUE(context.has_value()) << context.error().message;
    MeshRenderer renderer;
    EXPECT_TRUE(renderer.init().has_value());
    GpuMesh gpu;
    gpu.upload(*mesh_);
    for (const LodLevel& l : levels_->levels) gpu.add_level(l.indices, l.submeshes, l.error);
    CameraState state;
    state.zoom = c.zoom;
    const CameraView camera = frame_camera(mesh_->bounds, state, c.size);
    MeshDrawParams params;
    params.orientation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    params.pivot = mesh_->bounds.center;
    params.view = camera.view;
    params.projection = camera.projection;
    params.eye_world = camera.eye;
    params.pbr = c.pbr;
    params.light_dir_world = glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f));
    if (chosen) *chosen = still_level(gpu, params, c.size);
    begin_frame(c.size, {0.1f, 0.1f, 0.12f});
    renderer.draw(gpu, params, level);
    finish_frame();
    Image image;
    image.width = c.size.x;
    image.height = c.size.y;
    read_framebuffer_rgba(c.size.x, c.size.y, image.rgba);
    return image;
  }

  static MeshData* mesh_;
  static LodSet* levels_;
};
MeshData* StillLevelPictures::mesh_ = nullptr;
LodSet* StillLevelPictures::levels_ = nullptr;

TEST_F(StillLevelPictures, EachChosenLevelDrawsTheFullMeshsPictureWithinTheGoldenTolerance) {
  ASSERT_EQ(levels_->levels.size(), 3u) << levels_->note;
  // Both shadings over the sweep (flat: the teaching shading).
  const std::vector<Case> cases = {{{256, 256}, 1.0f, true},   {{256, 256}, 3.0f, false},   {{480, 360}, 1.0f, false},
                                   {{640, 360}, 0.5f, true},   {{640, 360}, 1.0f, true},    {{640, 360}, 2.0f, false},
                                   {{1024, 1024}, 1.0f, true}, {{1024, 1024}, 2.0f, false}, {{1920, 1080}, 1.0f, true},
                                   {{1920, 1080}, 4.0f, false}};
  bool chose_a_level = false, chose_the_full_mesh = false;
  for (const Case& c : cases) {
    int chosen = -1;
    const Image level = draw(c, 0, &chosen);  // finds the choice; drawn again below at it
    ASSERT_GE(chosen, 0);
    chose_a_level |= chosen > 0;
    chose_the_full_mesh |= chosen == 0;
    if (chosen == 0) continue;
    const CompareResult result = compare_images(draw(c, chosen), draw(c, 0));
    EXPECT_TRUE(result.pass) << c.size.x << "x" << c.size.y << " zoom " << c.zoom << (c.pbr ? " PBR" : " flat")
                             << ", level " << chosen << " ("
                             << levels_->levels[std::size_t(chosen) - 1].triangle_count()
                             << " triangles): " << result.summary;
  }
  EXPECT_TRUE(chose_a_level) << "no case drew less than the full mesh";
  EXPECT_TRUE(chose_the_full_mesh) << "no case needed the full mesh";
}

// Close up on a large picture every level shows (the golden comparison fails), and none is chosen.
TEST_F(StillLevelPictures, NoLevelIsChosenWhereEveryLevelIsVisible) {
  const Case close_up{{1920, 1080}, 4.0f};
  int chosen = -1;
  const Image full = draw(close_up, 0, &chosen);
  EXPECT_EQ(chosen, 0);
  for (int level = 1; level <= int(levels_->levels.size()); ++level) {
    EXPECT_FALSE(compare_images(draw(close_up, level), full).pass) << "level " << level << " looks the same here";
  }
}

TEST_F(StillLevelPictures, ZoomingInNeverChoosesACoarserLevel) {
  int previous = 1 << 20;
  for (const float zoom : {0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f}) {
    int chosen = -1;
    draw({{320, 240}, zoom}, 0, &chosen);
    EXPECT_LE(chosen, previous) << "zoom " << zoom;
    previous = chosen;
  }
  EXPECT_EQ(previous, 0) << "at 8× the full mesh's triangles are larger than pixels";
}

}  // namespace
}  // namespace qv
