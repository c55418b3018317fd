// empty_scene_text: a model that draws nothing gets a sentence saying why, picked from the summary's counts;
// a model that draws anything gets none.
#include "viewer/empty_scene_text.h"

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(EmptySceneText, SaysNothingWhenAnythingDraws) {
  for (int kind = 0; kind < 3; ++kind) {
    ModelSummary s;
    (kind == 0 ? s.triangle_count : kind == 1 ? s.line_count : s.point_count) = 1;
    EXPECT_EQ(empty_scene_text(s), "") << kind;
  }
}

TEST(EmptySceneText, NamesTheReason) {
  ModelSummary no_scene;
  EXPECT_NE(empty_scene_text(no_scene).find("no scene and no nodes"), std::string::npos);
  ModelSummary no_mesh;
  no_mesh.scene_count = 1;
  no_mesh.node_count = 2;
  EXPECT_NE(empty_scene_text(no_mesh).find("no meshes"), std::string::npos);
  ModelSummary unused = no_mesh;
  unused.mesh_count = 1;
  unused.primitive_count = 3;
  unused.drawn_scene = 0;
  EXPECT_NE(empty_scene_text(unused).find("(scene 0) uses any of its 3 primitive(s)"), std::string::npos);
  ModelSummary skipped = unused;
  skipped.drawn_primitive_count = 1;
  EXPECT_NE(empty_scene_text(skipped).find("warnings say"), std::string::npos);
  for (const ModelSummary* s : {&no_scene, &no_mesh, &unused, &skipped})
    EXPECT_EQ(empty_scene_text(*s).rfind("Nothing to draw: ", 0), 0u);
}

}  // namespace
}  // namespace qv
