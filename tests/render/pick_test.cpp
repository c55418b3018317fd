// A click picks a point on the model's surface from the depth buffer (OSMesa): by default a double-click
// moves the rotation centre; armed from the Change of basis panel, one click hands the panel the point
// instead and moves nothing else; a click on the background picks nothing.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "mesh/shapes.h"
#include "platform/osmesa_context.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

InputEvent press(double t, float x, float y) {
  InputEvent e;
  e.type = InputEvent::Type::press;
  e.time_s = t;
  e.x = x;
  e.y = y;
  e.button = MouseButton::left;
  return e;
}

class Pick : public ::testing::Test {
 protected:
  void SetUp() override {
    Expected<std::unique_ptr<OsmesaContext>> created = OsmesaContext::create(kSize.x, kSize.y);
    ASSERT_TRUE(created.has_value()) << created.error().message;
    context_ = std::move(*created);
    const Expected<void> ready = viewer_.init_gl();
    ASSERT_TRUE(ready.has_value()) << ready.error().message;
    viewer_.set_model(make_aircraft(), "aircraft", {}, {});
    viewer_.settings().show_panels = false;
    viewer_.frame(0.0, kSize, kSize);
  }
  static constexpr glm::ivec2 kSize{200, 150};
  // The context first, so the viewer's GL objects die before it does.
  std::unique_ptr<OsmesaContext> context_;
  Viewer viewer_;
};

TEST_F(Pick, AnArmedBasisPickHandsThePanelTheSurfacePointAndMovesNothingElse) {
  viewer_.set_camera_angle(CameraAngle::straight_on);
  viewer_.frame(0.5, kSize, kSize);
  glm::vec3 pivot = viewer_.pivot(), axis_point = viewer_.settings().axis_demo.point;
  viewer_.settings().basis_pick.pick_point = true;
  viewer_.handle(press(1.0, 100.0f, 75.0f));  // the nose, facing the camera straight on at the identity
  viewer_.frame(1.0, kSize, kSize);
  ASSERT_TRUE(viewer_.settings().basis_pick.picked_world.has_value());
  glm::vec3 p = *viewer_.settings().basis_pick.picked_world;
  // On the nose cone, in front of the centre: near x = y = 0, z up to the nose tip at +1.
  EXPECT_NEAR(p.x, 0.0f, 0.05f);
  EXPECT_GT(p.z, 0.3f);
  EXPECT_LE(p.z, 1.0f + 1e-3f);
  EXPECT_FALSE(viewer_.settings().basis_pick.pick_point);  // disarmed
  EXPECT_EQ(viewer_.pivot(), pivot);
  EXPECT_EQ(viewer_.settings().axis_demo.point, axis_point);
  EXPECT_FALSE(viewer_.trackball().dragging());
}

TEST_F(Pick, FromTheThreeQuarterViewThePickedPointLiesUnderThePointer) {
  viewer_.settings().basis_pick.pick_point = true;
  viewer_.handle(press(1.0, 90.0f, 80.0f));
  viewer_.frame(1.0, kSize, kSize);
  ASSERT_TRUE(viewer_.settings().basis_pick.picked_world.has_value());
  const glm::vec3 p = *viewer_.settings().basis_pick.picked_world;
  // Projected by the camera that drew it, the point lands on the pixel clicked (window units = pixels here).
  const CameraView& cam = viewer_.camera_view();
  const glm::vec4 clip = cam.projection * cam.view * glm::vec4(p, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  EXPECT_NEAR((ndc.x * 0.5f + 0.5f) * kSize.x, 90.0f, 1.0f);
  EXPECT_NEAR((0.5f - ndc.y * 0.5f) * kSize.y, 80.0f, 1.0f);
}

TEST_F(Pick, TheBackgroundPicksNothing) {
  viewer_.settings().basis_pick.pick_point = true;
  viewer_.handle(press(1.0, 2.0f, 2.0f));
  viewer_.frame(1.0, kSize, kSize);
  EXPECT_FALSE(viewer_.settings().basis_pick.picked_world.has_value());
  EXPECT_NE(viewer_.status().find("nothing picked"), std::string::npos) << viewer_.status();
}

}  // namespace
}  // namespace qv
