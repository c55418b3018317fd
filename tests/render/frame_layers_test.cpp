// The frame's layers (OSMesa, whose buffer keeps the last frame as the window's back buffer does):
//   - a frame whose scene did not change shows the scene layer again without drawing the model;
//   - a frame that repaints only what changed (Viewer::set_framebuffer_kept) ends in the same picture as
//     one that repaints everything, after drags and panel changes;
//   - the panels through their cached layer look like the panels drawn straight;
//   - the mesh reordered for drawing (at the still frame's level) draws the same still picture; an interactive frame
//   draws the coarsest
//     level at 0.35 of the resolution and still resembles the still one;
//   - the window's still frame (multisampled offscreen, resolved) is the headless picture, antialiased;
//   - after interactive frames without multisampling the still frame comes in two: the full mesh at full
//     resolution without multisampling first, then the antialiased still frame, the same picture as one
//     drawn at rest;
//   - the window's still frame drawn in pieces between event polls (through the same Viewer::handle and
//     frame the window and a replay use): finished, it is the still frame drawn whole, to the bit; until
//     then the picture before stays on screen, never a partial one; input that changes the picture
//     abandons it, no piece drawn after. Pieces of a fixed size, one per call: nothing depends on time;
//   - the layers prepared while idle (Viewer::prepare_layers) are the ones a drag and its still frame
//     draw into: the drag allocates none, and preparing changes nothing on screen.
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hosts/imgui_layer.h"
#include "image/image_compare.h"
#include "input/input_event.h"
#include "mesh/shapes.h"
#include "platform/osmesa_context.h"
#include "render/frame_target.h"
#include "render/read_pixels.h"
#include "viewer/viewer.h"
#include "viewer/viewer_panels.h"

namespace qv {
namespace {

// The largest difference of any channel between two RGBA8 pictures of the same size, and how many
// pixels differ at all.
struct Difference {
  int max_channel = 0;
  long pixels = 0;
};
Difference compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Difference d;
  for (std::size_t i = 0; i < a.size() && i < b.size(); i += 4) {
    int m = 0;
    for (std::size_t c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a[i + c]) - int(b[i + c])));
    d.max_channel = std::max(d.max_channel, m);
    d.pixels += m > 0;
  }
  return d;
}

class FrameLayers : public ::testing::Test {
 protected:
  void SetUp() override {
    Expected<std::unique_ptr<OsmesaContext>> created = OsmesaContext::create(kSize.x, kSize.y);
    ASSERT_TRUE(created.has_value()) << created.error().message;
    context_ = std::move(*created);
    ASSERT_TRUE(viewer_.init_gl().has_value());
  }
  std::vector<std::uint8_t> pixels() {
    finish_frame();
    std::vector<std::uint8_t> out;
    read_framebuffer_rgba(kSize.x, kSize.y, out);
    return out;
  }
  // One frame as the window draws it: panels pass, scene, panels laid over what was repainted.
  void frame(double t, bool kept, ImGuiLayer* ui = nullptr) {
    if (ui) {
      ui->begin_frame(kSize, glm::vec2(1.0f), 1.0f / 60.0f);
      requests_.clear();
      draw_viewer_panels(viewer_, 1.0f / 60.0f, requests_);
      ui->end_frame();
      viewer_.set_framebuffer_kept(kept, ui->damage());
    } else {
      viewer_.set_framebuffer_kept(kept, {});
    }
    viewer_.frame(t, kSize, kSize);
    if (ui) ui->draw(viewer_.repainted());
  }
  // The pieces until the still frame in progress is complete, and the frame that shows it.
  long long finish_still(double t) {
    const long long before = viewer_.frame_composition().pieces_drawn();
    while (viewer_.still_in_progress()) viewer_.draw_still_pieces(0.0);
    const long long pieces = viewer_.frame_composition().pieces_drawn() - before;
    frame(t, false);
    return pieces;
  }
  // A press at the view's centre and `moves` moves right, a frame after each, every one interactive;
  // returns the last move's time.
  double drag_interactive(double t, int moves) {
    viewer_.handle(pointer_event(InputEvent::Type::press, t, 240.0f, 180.0f));
    for (int i = 1; i <= moves; ++i) {
      viewer_.handle(pointer_event(InputEvent::Type::move, t += 0.02, 240.0f + 8.0f * i, 180.0f));
      frame(t, false);
      EXPECT_TRUE(viewer_.frame_quality().interactive) << "move " << i;
    }
    return t;
  }
  static constexpr std::size_t kStillPiece = 60;  // indices: 20 triangles, the aircraft in many pieces
  static constexpr glm::ivec2 kSize{480, 360};
  std::unique_ptr<OsmesaContext> context_;
  Viewer viewer_;
  std::vector<ViewerCommand> requests_;
};

TEST_F(FrameLayers, AnUnchangedSceneIsShownAgainWithoutDrawingTheModel) {
  viewer_.set_model(make_aircraft(), "aircraft", {}, {});
  viewer_.settings().show_panels = false;
  frame(0.0, false);
  const long long drawn = viewer_.scene_draws();
  const std::vector<std::uint8_t> first = pixels();
  frame(0.5, false);  // nothing changed: the layer again
  EXPECT_EQ(viewer_.scene_draws(), drawn);
  EXPECT_FALSE(viewer_.scene_drawn());
  EXPECT_EQ(compare(first, pixels()).pixels, 0);
  viewer_.trackball().set_orientation(glm::angleAxis(0.4f, glm::vec3(0.0f, 1.0f, 0.0f)));
  frame(1.0, false);  // turned: drawn again, and the picture changed
  EXPECT_EQ(viewer_.scene_draws(), drawn + 1);
  EXPECT_GT(compare(first, pixels()).pixels, 500);
}

TEST_F(FrameLayers, RepaintingOnlyWhatChangedEndsInTheFullPicture) {
  ImGuiLayer ui;
  ASSERT_TRUE(ui.init(nullptr, 1.0f).has_value());
  viewer_.set_model(make_aircraft(), "aircraft", {}, {});
  // The panels settle over a few frames; then a drag over the view, a hover over the panels and a
  // toggle, each frame repainting only what it changed.
  for (int i = 0; i < 4; ++i) frame(0.1 * i, i > 0, &ui);
  double t = 1.0;
  viewer_.handle(pointer_event(InputEvent::Type::press, t, 300.0f, 180.0f));
  long long repainted = 0;
  for (int i = 1; i <= 8; ++i) {
    t += 0.05;
    viewer_.handle(pointer_event(InputEvent::Type::move, t, 300.0f + 12.0f * i, 180.0f + 5.0f * i));
    frame(t, true, &ui);
    for (const PixelRect& r : viewer_.repainted()) repainted += static_cast<long long>(r.w) * r.h;
  }
  viewer_.handle(pointer_event(InputEvent::Type::release, t, 396.0f, 220.0f));
  frame(t += 0.05, true, &ui);
  viewer_.settings().shading = Shading::flat;  // the Model panel's radio button changes with it
  frame(t += 0.05, true, &ui);
  frame(t += 0.05, true, &ui);
  const std::vector<std::uint8_t> partial = pixels();
  // Each drag frame repainted less than the whole window (the view and the Orientation panel).
  EXPECT_LT(repainted, 8LL * kSize.x * kSize.y);
  frame(t, false, &ui);  // the same state, everything repainted
  const Difference d = compare(partial, pixels());
  EXPECT_EQ(d.pixels, 0) << "max channel difference " << d.max_channel;
  ui.shutdown();
}

TEST_F(FrameLayers, CachedPanelsLookLikePanelsDrawnStraight) {
  ImGuiLayer ui;
  ASSERT_TRUE(ui.init(nullptr, 1.0f).has_value());
  viewer_.set_model(make_aircraft(), "aircraft", {}, {});
  for (int i = 0; i < 4; ++i) frame(0.1 * i, false, &ui);
  const std::vector<std::uint8_t> cached = pixels();
  ui.set_cached(false);
  frame(0.4, false, &ui);
  const std::vector<std::uint8_t> straight = pixels();
  // Premultiplied compositing rounds once more than blending straight: at most a step or two.
  const Difference d = compare(cached, straight);
  EXPECT_LE(d.max_channel, 2) << d.pixels << " pixels differ";
  ui.shutdown();
}

TEST_F(FrameLayers, AnInteractiveFrameDrawsTheCoarsestLevelAtAThirdOfTheResolution) {
  viewer_.set_builds_levels(true);
  viewer_.set_model(make_uv_sphere(400000), "sphere", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.settings().shading = Shading::flat;
  // The ball's rim line lies on the sphere's silhouette, where the depth test decides pixel by pixel
  // whether it shows: a level within half a pixel of the surface moves a few of them.
  viewer_.settings().show_overlay = false;
  viewer_.trackball().set_orientation(glm::angleAxis(0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))));
  frame(0.0, false);  // the mesh as loaded
  const std::vector<std::uint8_t> as_loaded = pixels();
  viewer_.wait_for_levels();                        // the mesh again in drawing order, and its levels
  ASSERT_EQ(viewer_.level_triangles().size(), 3u);  // <= 200k, <= 50k and <= 12.5k
  EXPECT_LE(viewer_.level_triangles().back(), 18750u);
  frame(0.05, false);
  const std::vector<std::uint8_t> still = pixels();
  // The reordered mesh, drawn at the level a still frame may take (mesh/still_level.h): the same picture
  // within the golden tolerance.
  const CompareResult same = compare_images(Image{kSize.x, kSize.y, still}, Image{kSize.x, kSize.y, as_loaded});
  EXPECT_TRUE(same.pass) << same.summary;
  const FrameQuality coarsest = viewer_.interactive_quality().coarsest();
  EXPECT_EQ(coarsest.lod_level, 3);
  EXPECT_EQ(coarsest.samples, 0);
  EXPECT_EQ(coarsest.scale, 0.35f);
  viewer_.set_frame_quality(coarsest);
  frame(0.1, false);
  EXPECT_TRUE(viewer_.scene_drawn());
  const std::vector<std::uint8_t> interactive = pixels();
  // Blurrier at its edges, the same picture elsewhere: few pixels differ by more than a few steps.
  long far = 0;
  for (std::size_t i = 0; i < still.size(); i += 4)
    far += std::abs(int(still[i]) - int(interactive[i])) > 24 ||
           std::abs(int(still[i + 1]) - int(interactive[i + 1])) > 24;
  EXPECT_GT(compare(still, interactive).pixels, 0);
  EXPECT_LT(far, kSize.x * kSize.y / 50) << far << " pixels differ by more than 24";
  viewer_.set_frame_quality(viewer_.interactive_quality().still());
  frame(0.2, false);
  EXPECT_EQ(compare(still, pixels()).pixels, 0);  // the still frame comes back exactly
}

TEST_F(FrameLayers, TheMultisampledStillFrameIsTheHeadlessPictureAntialiased) {
  viewer_.set_model(make_aircraft(), "aircraft", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.settings().shading = Shading::flat;
  frame(0.0, false);
  const std::vector<std::uint8_t> single = pixels();
  viewer_.set_still_samples(4);
  frame(0.1, false);
  const std::vector<std::uint8_t> msaa = pixels();
  // Only edges change: some pixels, and each by an edge's partial coverage, not a different picture.
  const Difference d = compare(single, msaa);
  EXPECT_GT(d.pixels, 50);
  EXPECT_LT(d.pixels, kSize.x * kSize.y / 10);
}

TEST_F(FrameLayers, AfterUnsampledInteractiveFramesTheStillFrameComesFirstUnsampledThenAntialiased) {
  // Large enough to drop resolution too (a small model's interactive frame keeps it: frame_quality.h).
  viewer_.set_model(make_uv_sphere(InteractiveQuality::kReduceResolutionFromTriangles), "sphere", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.settings().shading = Shading::flat;
  viewer_.set_still_samples(4);
  viewer_.set_automatic_quality(true);
  frame(0.0, false);
  EXPECT_EQ(viewer_.frame_quality(), viewer_.interactive_quality().still());
  // Slow frames step the drag down past multisampling (each over twice 15 ms: two steps at a time).
  for (int i = 0; i < 4; ++i) viewer_.interactive_quality().report_interactive(100.0);
  double t = drag_interactive(1.0, 5);
  ASSERT_LT(viewer_.frame_quality().samples, 4);
  t += Viewer::kStillDelayS + 0.05;  // held still mid-drag (a release now would fling it into a spin)
  ASSERT_TRUE(viewer_.still_frame_due(t));
  viewer_.advance(t);  // an advance before the frame's own (as a replay does) decides the same
  frame(t, false);
  EXPECT_EQ(viewer_.frame_quality(), viewer_.interactive_quality().draft_still());
  EXPECT_TRUE(viewer_.scene_drawn());
  const std::vector<std::uint8_t> draft = pixels();
  ASSERT_TRUE(viewer_.still_frame_due(t + 0.01)) << "the antialiased still frame must follow the draft";
  frame(t += 0.01, false);
  EXPECT_EQ(viewer_.frame_quality(), viewer_.interactive_quality().still());
  EXPECT_TRUE(viewer_.scene_drawn());
  EXPECT_FALSE(viewer_.still_frame_due(t + 0.01));
  const std::vector<std::uint8_t> refined = pixels();
  // The draft is the same picture but for its edges; the refined one is the still frame drawn at rest:
  // shading round and back forces a fresh still frame of the same scene, which must match to the bit.
  const Difference edges = compare(draft, refined);
  EXPECT_GT(edges.pixels, 50);
  EXPECT_LT(edges.pixels, kSize.x * kSize.y / 10);
  viewer_.settings().shading = Shading::pbr;
  frame(t += 0.5, false);
  viewer_.settings().shading = Shading::flat;
  frame(t += 0.5, false);
  EXPECT_TRUE(viewer_.scene_drawn());
  EXPECT_EQ(viewer_.frame_quality(), viewer_.interactive_quality().still());
  EXPECT_EQ(compare(refined, pixels()).pixels, 0);
}

TEST_F(FrameLayers, AStillFrameInPiecesFinishedIsTheStillFrameDrawnWholeAndUntilThenThePictureBeforeStays) {
  viewer_.set_model(make_aircraft(), "aircraft", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.settings().shading = Shading::flat;
  for (const int samples : {0, 4}) {
    SCOPED_TRACE(samples);
    viewer_.set_still_samples(samples);
    viewer_.set_still_in_pieces(false);
    viewer_.settings().shading = Shading::pbr;
    frame(0.0, false);
    const std::vector<std::uint8_t> pbr_whole = pixels();
    viewer_.settings().shading = Shading::flat;
    frame(0.1, false);
    const std::vector<std::uint8_t> flat = pixels();
    ASSERT_NE(flat, pbr_whole);

    viewer_.set_still_in_pieces(true);
    viewer_.frame_composition().set_piece_indices(kStillPiece);
    viewer_.settings().shading = Shading::pbr;
    const long long draws = viewer_.scene_draws();
    frame(0.2, false);  // the first piece
    ASSERT_TRUE(viewer_.still_in_progress());
    EXPECT_FALSE(viewer_.scene_drawn());
    EXPECT_EQ(pixels(), flat) << "a still frame in progress is not shown";
    frame(0.3, false);  // a frame in between (a hover over a panel) shows the picture before again
    EXPECT_EQ(pixels(), flat);
    const long long pieces = finish_still(0.4);
    EXPECT_GT(pieces, 3);
    EXPECT_FALSE(viewer_.still_in_progress());
    EXPECT_TRUE(viewer_.scene_drawn()) << "the frame after the last piece shows the new picture";
    EXPECT_EQ(viewer_.scene_draws(), draws + 1);
    EXPECT_EQ(pixels(), pbr_whole) << "the pieces draw the picture the whole still frame draws";
    frame(0.5, false);
    EXPECT_FALSE(viewer_.scene_drawn()) << "shown once: the next frame has nothing new";
    viewer_.settings().shading = Shading::flat;
    finish_still(0.6);
  }
}

TEST_F(FrameLayers, AStillFrameInPiecesIsAbandonedByInputThatChangesThePicture) {
  // A model big enough that its interactive frames differ from the still one (a small one keeps its
  // resolution: frame_quality.h).
  viewer_.set_model(make_uv_sphere(InteractiveQuality::kReduceResolutionFromTriangles), "sphere", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.settings().shading = Shading::flat;
  viewer_.set_still_samples(4);
  viewer_.set_automatic_quality(true);
  viewer_.set_still_in_pieces(true);
  viewer_.frame_composition().set_piece_indices(kStillPiece);
  frame(0.0, false);
  finish_still(0.0);
  // Slow frames step the drag down past multisampling: its frames are interactive ones.
  for (int i = 0; i < 4; ++i) viewer_.interactive_quality().report_interactive(100.0);
  double t = drag_interactive(1.0, 3);
  const std::vector<std::uint8_t> interactive = pixels();
  t += Viewer::kStillDelayS + 0.05;  // held still mid-drag: the still frame is due
  ASSERT_TRUE(viewer_.still_frame_due(t));
  frame(t, false);
  ASSERT_TRUE(viewer_.still_in_progress());
  EXPECT_FALSE(viewer_.still_frame_due(t)) << "begun: its pieces follow, not another frame";
  viewer_.draw_still_pieces(0.0);
  const long long pieces = viewer_.frame_composition().pieces_drawn();
  const long long abandoned = viewer_.frame_composition().stills_abandoned();

  // The drag moves on before the still frame is complete.
  EXPECT_TRUE(viewer_.handle(pointer_event(InputEvent::Type::move, t += 0.01, 300.0f, 200.0f)));
  EXPECT_FALSE(viewer_.still_in_progress());
  EXPECT_EQ(viewer_.frame_composition().stills_abandoned(), abandoned + 1);
  viewer_.draw_still_pieces(0.0);
  EXPECT_EQ(viewer_.frame_composition().pieces_drawn(), pieces) << "no piece after the input";
  EXPECT_EQ(pixels(), interactive) << "the abandoned still frame never reached the screen";
  frame(t, false);
  EXPECT_TRUE(viewer_.frame_quality().interactive);
  EXPECT_TRUE(viewer_.scene_drawn());
  EXPECT_NE(pixels(), interactive) << "the drag's next interactive frame";
  EXPECT_FALSE(viewer_.still_in_progress());
}

TEST_F(FrameLayers, LayersPreparedWhileIdleAreTheOnesADragDrawsInto) {
  viewer_.set_model(make_uv_sphere(InteractiveQuality::kReduceResolutionFromTriangles), "sphere", {}, {});
  viewer_.settings().show_panels = false;
  viewer_.set_still_samples(4);
  viewer_.set_automatic_quality(true);
  viewer_.set_still_in_pieces(true);
  frame(0.0, false);
  finish_still(0.0);
  for (int i = 0; i < 4; ++i) viewer_.interactive_quality().report_interactive(100.0);  // a reduced drag
  const std::vector<std::uint8_t> shown = pixels();
  int prepared = 0;
  while (viewer_.prepare_layers(kSize) && prepared < 10) ++prepared;
  EXPECT_EQ(prepared, 3) << "the still frame's second layer, the draft's and the interactive frame's";
  EXPECT_FALSE(viewer_.prepare_layers(kSize)) << "all there: nothing more to do";
  frame(0.5, false);
  EXPECT_EQ(pixels(), shown) << "preparing changed nothing on screen";
  const long long allocations = viewer_.frame_composition().layer_allocations();
  double t = drag_interactive(1.0, 3);
  t += Viewer::kStillDelayS + 0.05;  // held still: the draft, then the antialiased still frame
  for (int still = 0; still < 2; ++still) {
    frame(t, false);
    finish_still(t += 0.01);
  }
  EXPECT_FALSE(viewer_.frame_quality().interactive);
  EXPECT_EQ(viewer_.frame_composition().layer_allocations(), allocations) << "the drag allocated a layer";
}

}  // namespace
}  // namespace qv
