// GL objects are move-only values that free their names: a name dies with its owner, a move hands it on,
// and everything holding GL names (meshes, renderers, programs, the ImGui layer) cannot be copied. A GL
// error is reported naming the call that raised it.
#include <string>
#include <type_traits>
#include <vector>

#include <glad/gl.h>
#include <gtest/gtest.h>

#include "hosts/imgui_layer.h"
#include "platform/osmesa_context.h"
#include "render/gl_errors.h"
#include "render/gl_object.h"
#include "render/gpu_mesh.h"
#include "render/line_renderer.h"
#include "render/mesh_renderer.h"
#include "render/shader_program.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T>;

static_assert(kMoveOnly<GlBuffer> && kMoveOnly<GlVertexArray> && kMoveOnly<GlTexture>);
static_assert(kMoveOnly<GlShader> && kMoveOnly<GlProgram> && kMoveOnly<ShaderProgram>);
static_assert(kMoveOnly<GpuMesh> && kMoveOnly<LineRenderer> && kMoveOnly<MeshRenderer>);
static_assert(!std::is_copy_constructible_v<Viewer> && !std::is_copy_assignable_v<Viewer>);
// Dear ImGui's context is one per process: the layer is neither copied nor moved.
static_assert(!std::is_copy_constructible_v<ImGuiLayer> && !std::is_copy_assignable_v<ImGuiLayer>);
static_assert(!std::is_move_constructible_v<ImGuiLayer> && !std::is_move_assignable_v<ImGuiLayer>);

class GlObjects : public ::testing::Test {
 protected:
  void SetUp() override {
    Expected<std::unique_ptr<OsmesaContext>> created = OsmesaContext::create(8, 8);
    ASSERT_TRUE(created.has_value()) << created.error().message;
    context_ = std::move(*created);
  }
  std::unique_ptr<OsmesaContext> context_;
};

// glIsBuffer is true only once a name has been bound.
unsigned bound_buffer(const GlBuffer& buffer) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer.get());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return buffer.get();
}

TEST_F(GlObjects, ANameDiesWithItsOwner) {
  unsigned buffer = 0, program = 0, shader = 0;
  {
    GlBuffer b = make_gl_buffer();
    GlProgram p = make_gl_program();
    GlShader s = make_gl_shader(GL_VERTEX_SHADER);
    buffer = bound_buffer(b);
    program = p.get();
    shader = s.get();
    EXPECT_TRUE(glIsBuffer(buffer));
    EXPECT_TRUE(glIsProgram(program));
    EXPECT_TRUE(glIsShader(shader));
  }
  EXPECT_FALSE(glIsBuffer(buffer));
  EXPECT_FALSE(glIsProgram(program));
  EXPECT_FALSE(glIsShader(shader));
}

TEST_F(GlObjects, AMoveHandsTheNameOnAndLeavesNothingBehind) {
  GlBuffer first = make_gl_buffer();
  const unsigned name = bound_buffer(first);
  GlBuffer second = std::move(first);
  EXPECT_EQ(first.get(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
  EXPECT_FALSE(first);
  EXPECT_EQ(second.get(), name);
  first.reset();  // an empty object frees nothing
  EXPECT_TRUE(glIsBuffer(name));
  std::vector<GlBuffer> grown;
  grown.push_back(std::move(second));
  for (int i = 0; i < 16; ++i) grown.push_back(make_gl_buffer());  // reallocation moves, never frees
  EXPECT_TRUE(glIsBuffer(name));
}

TEST_F(GlObjects, MoveAssignmentFreesTheNameItReplaces) {
  GlBuffer kept = make_gl_buffer();
  GlBuffer replaced = make_gl_buffer();
  const unsigned kept_name = bound_buffer(kept), replaced_name = bound_buffer(replaced);
  replaced = std::move(kept);
  EXPECT_FALSE(glIsBuffer(replaced_name));
  EXPECT_TRUE(glIsBuffer(kept_name));
}

TEST_F(GlObjects, AGpuMeshFreesItsTexturesWhenItDiesOrIsReplaced) {
  MeshData mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals.assign(3, glm::vec3(0, 0, 1));
  mesh.texcoords.assign(3, glm::vec2(0));
  mesh.indices = {0, 1, 2};
  TextureImage image;
  image.width = image.height = 1;
  image.rgba = {255, 0, 0, 255};
  mesh.textures.push_back(image);
  Material material;
  material.base_color_texture = 0;
  mesh.materials.push_back(material);
  mesh.submeshes.push_back({0, 3, 0});

  unsigned texture = 0, vertex_array = 0;
  {
    GpuMesh gpu;
    gpu.upload(mesh);
    ASSERT_EQ(gpu.submeshes().size(), 1u);
    texture = gpu.submeshes()[0].texture;
    vertex_array = gpu.vertex_array();
    EXPECT_TRUE(glIsTexture(texture));
    EXPECT_TRUE(glIsVertexArray(vertex_array));
    GpuMesh moved = std::move(gpu);
    EXPECT_TRUE(glIsTexture(texture));
    moved = GpuMesh();
    EXPECT_FALSE(glIsTexture(texture));
    EXPECT_FALSE(glIsVertexArray(vertex_array));
    moved.upload(mesh);
    texture = moved.submeshes()[0].texture;
    EXPECT_TRUE(glIsTexture(texture));
  }
  EXPECT_FALSE(glIsTexture(texture));
}

TEST_F(GlObjects, AGlErrorIsReportedNamingTheCall) {
  ASSERT_TRUE(gl_checks_enabled());
  // llvmpipe offers GL 4.5, so KHR_debug (core since 4.3): the message names the call.
  EXPECT_TRUE(gl_error_callback_installed());
  take_gl_errors();
  glLineWidth(-1.0f);  // a width <= 0 is GL_INVALID_VALUE in every profile and version
  check_gl_errors("after glLineWidth(-1)");
  std::vector<std::string> errors = take_gl_errors();
  ASSERT_EQ(errors.size(), 1u);  // once, whether from KHR_debug or glGetError
  EXPECT_NE(errors[0].find("GL_INVALID_VALUE"), std::string::npos) << errors[0];
  if (gl_error_callback_installed()) {
    EXPECT_NE(errors[0].find("glLineWidth"), std::string::npos) << errors[0];
  }
  EXPECT_TRUE(take_gl_errors().empty());
}

}  // namespace
}  // namespace qv
