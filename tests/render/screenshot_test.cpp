// Screenshot tests: `quatview render`'s picture (render_headless, the same Viewer::frame as the window)
// against goldens in tests/render/goldens/, with the Mesa-update-proof tolerance of image_compare.h.
// Regenerate a golden: QUATVIEW_UPDATE_GOLDENS=1 build/tests/render/render_tests --gtest_filter=Screenshot*
// and look at the PNG before committing it.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "hosts/headless_render.h"
#include "math/rotation_spec.h"
#include "support/golden_image.h"
#include "test_scenes.h"

namespace qv {
namespace {

const std::string kGoldens = QUATVIEW_GOLDEN_DIR;
const std::string kSamples = QUATVIEW_SAMPLES_DIR;
const std::string kBundled = QUATVIEW_BUNDLED_MODEL;

// The goldens from before PBR keep the flat teaching shading (their pictures are unchanged); the PBR
// goldens say so (pbr()).
HeadlessOptions flat() {
  HeadlessOptions options;
  options.flat_shading = true;
  return options;
}
HeadlessOptions pbr() { return HeadlessOptions(); }

void expect_render_matches(const std::string& model, const std::string& golden, const std::string& spec = "",
                           HeadlessOptions options = flat()) {
  if (!options.size_given) options.size = {400, 300};
  options.size_given = true;
  if (!spec.empty()) {
    Expected<ParsedRotation> parsed = parse_rotation_spec(spec);
    ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
    options.orientation = parsed->rotation;
  }
  const Expected<HeadlessPicture> result = render_headless(model, options);
  ASSERT_TRUE(result.has_value()) << result.error().message;
  EXPECT_TRUE(matches_golden(result->image, kGoldens + "/" + golden + ".png", result->renderer));
}

// --- The bundled aircraft at several orientations: its front, top and sides are all distinct ---
TEST(ScreenshotBundled, Front) { expect_render_matches(kBundled, "plane_front"); }
TEST(ScreenshotBundled, QuarterTurnAboutY) { expect_render_matches(kBundled, "plane_yaw90", "axis:0,1,0:90"); }
TEST(ScreenshotBundled, FromAbove) { expect_render_matches(kBundled, "plane_top", "axis:1,0,0:90"); }
TEST(ScreenshotBundled, Oblique) { expect_render_matches(kBundled, "plane_oblique", "euler:ZXY:30,20,10"); }
TEST(ScreenshotBundled, WithTrackballOverlay) {
  HeadlessOptions options = flat();
  options.overlay = true;
  expect_render_matches(kBundled, "plane_overlay", "axis:1,1,0:35", options);
}

// The window's interactive frame at its coarsest (`render --frame interactive`): the aircraft has too few
// triangles for simplified levels or a lower resolution (a small model never turns blocky), so it is the
// full picture (headless has no multisampling to drop).
TEST(ScreenshotBundled, ASmallModelsInteractiveFrameIsTheFullPicture) {
  HeadlessOptions options = flat();
  options.interactive_frame = true;
  expect_render_matches(kBundled, "plane_oblique_interactive", "euler:ZXY:30,20,10", options);
}

// --- The Khronos samples: every container and feature they exercise ---
const char* kOblique = "euler:YXZ:35,-25,0";
TEST(ScreenshotSamples, BoxGltf) { expect_render_matches(kSamples + "/Box/glTF/Box.gltf", "box", kOblique); }
TEST(ScreenshotSamples, BoxEmbeddedLooksLikeBoxGltf) {
  expect_render_matches(kSamples + "/Box/glTF-Embedded/Box.gltf", "box", kOblique);
}
TEST(ScreenshotSamples, BoxBinaryLooksLikeBoxGltf) {
  expect_render_matches(kSamples + "/Box/glTF-Binary/Box.glb", "box", kOblique);
}
TEST(ScreenshotSamples, BoxInterleaved) {
  expect_render_matches(kSamples + "/BoxInterleaved/glTF/BoxInterleaved.gltf", "box_interleaved", kOblique);
}
TEST(ScreenshotSamples, BoxTextured) {
  expect_render_matches(kSamples + "/BoxTextured/glTF/BoxTextured.gltf", "box_textured", kOblique);
}
TEST(ScreenshotSamples, BoxTexturedBinaryLooksLikeGltf) {
  expect_render_matches(kSamples + "/BoxTextured/glTF-Binary/BoxTextured.glb", "box_textured", kOblique);
}
TEST(ScreenshotSamples, Duck) { expect_render_matches(kSamples + "/Duck/glTF/Duck.gltf", "duck", "axis:0,1,0:-30"); }
TEST(ScreenshotSamples, DuckBinaryLooksLikeGltf) {
  expect_render_matches(kSamples + "/Duck/glTF-Binary/Duck.glb", "duck", "axis:0,1,0:-30");
}
TEST(ScreenshotSamples, DamagedHelmet) {
  expect_render_matches(kSamples + "/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "damaged_helmet");
}
TEST(ScreenshotSamples, Triangle) { expect_render_matches(kSamples + "/Triangle/glTF/Triangle.gltf", "triangle"); }
TEST(ScreenshotSamples, TriangleWithoutIndicesLooksLikeTriangle) {
  expect_render_matches(kSamples + "/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf", "triangle");
}

// --- glTF features: every primitive mode (points 4 px, lines 1 px, unlit without normals), turned so
// the rotation is seen to carry lines and points with the triangles ---
TEST(ScreenshotFeatures, EveryPrimitiveMode) {
  const std::string path = test::write_primitive_modes(test::temp_folder("screenshot_modes"));
  expect_render_matches(path, "primitive_modes", "euler:YXZ:25,-15,0");
}

// --- Metallic-roughness PBR under the studio rig (the default shading), each looked at beside f3d's
// render of the same file ---
TEST(ScreenshotPbr, DamagedHelmetShowsItsNormalOcclusionAndEmissiveMaps) {
  expect_render_matches(kSamples + "/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "pbr_damaged_helmet",
                        "axis:0,1,0:-35", pbr());
}
TEST(ScreenshotPbr, BoxTextured) {
  expect_render_matches(kSamples + "/BoxTextured/glTF-Binary/BoxTextured.glb", "pbr_box_textured", kOblique, pbr());
}
TEST(ScreenshotPbr, DracoBox) {
  expect_render_matches(kSamples + "/Box/glTF-Draco/Box.gltf", "pbr_box_draco", kOblique, pbr());
}
// gltfpack's meshopt packing (-cc: filters, quantized texcoords with KHR_texture_transform) made now.
TEST(ScreenshotPbr, MeshoptDuckLooksLikeTheDuck) {
  const std::string folder = test::temp_folder("screenshot_meshopt");
  const std::string packed = folder + "/duck_meshopt.glb";
  if (std::string(QUATVIEW_GLTFPACK).empty()) GTEST_SKIP() << "gltfpack is not installed";
  const std::string command = std::string(QUATVIEW_GLTFPACK) + " -cc -i '" + kSamples +
                              "/Duck/glTF-Binary/Duck.glb' -o '" + packed + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  expect_render_matches(kSamples + "/Duck/glTF-Binary/Duck.glb", "pbr_duck", "axis:0,1,0:-30", pbr());
  expect_render_matches(packed, "pbr_duck_meshopt", "axis:0,1,0:-30", pbr());
}
// Through the Duck file's own camera (render --camera 0): the framing f3d --camera-index=0 shows.
TEST(ScreenshotPbr, DuckThroughItsOwnCamera) {
  HeadlessOptions options = pbr();
  options.file_camera = 0;
  expect_render_matches(kSamples + "/Duck/glTF-Binary/Duck.glb", "pbr_duck_camera", "", options);
}
TEST(ScreenshotPbr, EveryPrimitiveMode) {
  const std::string path = test::write_primitive_modes(test::temp_folder("screenshot_modes_pbr"));
  expect_render_matches(path, "pbr_primitive_modes", "euler:YXZ:25,-15,0", pbr());
}
// OPAQUE green, MASK blue (its transparent half cut away), BLEND red over a BLEND yellow quad that the
// file lists last but that lies behind: sorted back to front, the yellow shows through the red.
TEST(ScreenshotPbr, AlphaModes) {
  const std::string path = test::write_alpha_modes(test::temp_folder("screenshot_alpha"));
  expect_render_matches(path, "pbr_alpha_modes", "axis:0,1,0:20", pbr());
}

// --- The panels, drawn headless by ImGui's OpenGL3 backend under OSMesa (`quatview render --ui`) ---
// The default layout at the sizes a laptop, a desktop and a full-HD screen give, and at content scale 2:
// the panels at the edges (a strip of tabs below 900 wide), the model in the viewport they leave.
void expect_ui_matches(glm::ivec2 size, const std::string& golden, float content_scale = 1.0f) {
  HeadlessOptions options = flat();
  options.ui = true;
  options.size = size;
  options.size_given = true;
  options.content_scale = content_scale;
  expect_render_matches(kBundled, golden, "euler:YXZ:-35,25,-10", options);
}
TEST(ScreenshotUi, DefaultPanelLayout) { expect_ui_matches({1280, 800}, "ui_default"); }
TEST(ScreenshotUi, NarrowWindowShowsTabs) { expect_ui_matches({640, 480}, "ui_640x480"); }
TEST(ScreenshotUi, FullHd) { expect_ui_matches({1920, 1080}, "ui_1920x1080"); }
TEST(ScreenshotUi, ContentScale2) { expect_ui_matches({2560, 1600}, "ui_scale2", 2.0f); }

// A panel opened by an imgui.ini (`quatview render --ui --panels FILE.ini`), at an orientation.
void expect_panels_match(const std::string& ini, const std::string& spec, const std::string& golden) {
  HeadlessOptions options = flat();
  options.ui = true;
  options.size = {1280, 800};
  options.size_given = true;
  options.panels_ini_path = std::string(QUATVIEW_PANELS_DIR) + "/" + ini;
  expect_render_matches(kBundled, golden, spec, options);
}

// The Apollo 11 preset 2 degrees from gimbal lock: above, the three gimbals with the outer and inner rings
// coplanar (yellow); below, the four-gimbal set on the same orientation, its middle gimbal at right angles.
TEST(ScreenshotUi, FourGimbalsBesideThreeNearLock) {
  expect_panels_match("four_gimbals.ini", "euler:ZYX:30,88,20", "ui_four_gimbals");
}

// The EulerAnglesViz demo on the aircraft preset at the lecture slide's yaw 136, pitch 19.8, roll 12.8
// (rpy:12.8,19.8,136, the slide's R = Rz(yaw) Rx(pitch) Ry(roll)), the model shown in the lecture's
// frame (nose y, up z), with the slide's orientations 1 and 2 in the Yaw / Pitch / Roll table and the rings.
TEST(ScreenshotUi, EulerAnglesVizDemo) { expect_panels_match("euler_demo.ini", "rpy:12.8,19.8,136", "ui_euler_demo"); }

// The Quaternion space panel: q and -q on the two balls of S3, every interpolation method's path.
TEST(ScreenshotUi, QuaternionSpace) {
  expect_panels_match("quaternion_space.ini", "axis:1,1,0:120", "ui_quaternion_space");
}

// The three rings 3 degrees from lock, solid and labelled, from the gimbal view: outer and inner yellow.
TEST(ScreenshotUi, GimbalRingsNearLock) {
  expect_panels_match("rings_near_lock.ini", "euler:XYZ:30,87,20", "ui_rings_near_lock");
}

// Both comparisons over the whole viewport, each row and column labelled.
TEST(ScreenshotUi, ComparisonStripsOverT) { expect_panels_match("strips.ini", "", "ui_compare_strips"); }
TEST(ScreenshotUi, ComparisonSideBySide) { expect_panels_match("side_by_side.ini", "", "ui_compare_side_by_side"); }

TEST(ScreenshotUi, APanelsFileThatIsNotAFileIsRefused) {
  HeadlessOptions options;
  options.ui = true;
  options.panels_ini_path = std::string(QUATVIEW_PANELS_DIR);  // a folder
  const Expected<HeadlessPicture> result = render_headless(kBundled, options);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(exit_code_of(result.error().kind), 2);
  EXPECT_NE(result.error().message.find("is a directory, not a regular file"), std::string::npos)
      << result.error().message;
}

}  // namespace
}  // namespace qv
