// frame_bench: the interactive frame at 1280x720 against a bare draw of the same mesh with the same shader
// in the same context, for UV spheres of 10k, 100k and 1M triangles (issue 7, target 3: interactive
// ≤ 1.15x bare, ≥ 60 fps at 100k; target 4: no allocation per frame).
//   BM_BareDraw/N         glClear + MeshRenderer::draw of the GpuMesh, nothing else
//   BM_ViewerFrame/N      Viewer::handle (a drag event) + Viewer::frame, panels hidden (one ImGui frame
//                         still runs, as in the window)
//   BM_InteractiveFrame/N the same with the panels shown: what the user sees while dragging
//   BM_InteractiveVsBare/N the two alternating, frame by frame: the ratio, with both under the same load
// Host: the real GLFW window when DISPLAY is set (run it under xvfb-run; vsync off, so a frame is its
// work plus the swap), OSMesa otherwise; QUATVIEW_BENCH_HOST=osmesa forces OSMesa. Every frame ends in
// glFinish, so llvmpipe's work is inside the timed frame instead of queued into the next one. Times are
// wall clock (llvmpipe draws on its own threads).
// allocs_per_frame counts operator new and ImGui allocations in the timed frames (the driver's own
// mallocs are not ours and are not counted).
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>
#include <imgui.h>

#include "hosts/imgui_layer.h"
#include "mesh/mesh_bounds.h"
#include "mesh/shapes.h"
#include "platform/glfw_window.h"
#include "platform/osmesa_context.h"
#include "render/frame_target.h"
#include "render/gl_loader.h"
#include "viewer/viewer.h"
#include "viewer/viewer_panels.h"
// GLFW only for glfwSwapInterval; GL comes from the loader above.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

// --- Allocation counting: every operator new in this process, and ImGui's allocator ---

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t bytes) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(bytes ? bytes : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) { return operator new(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(bytes ? bytes : 1);
}
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept { return operator new(bytes, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

void* imgui_alloc(std::size_t bytes, void*) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(bytes);
}
void imgui_free(void* p, void*) { std::free(p); }

constexpr int kWidth = 1280, kHeight = 720;
const glm::ivec2 kSize{kWidth, kHeight};

// --- The host: one context for the whole run ---

struct Host {
  std::unique_ptr<qv::GlfwWindow> window;
  std::unique_ptr<qv::OsmesaContext> osmesa;
  std::string name;

  // Ends a frame: the window presents it; both wait until llvmpipe has finished drawing.
  void end_frame() {
    if (window) window->swap_buffers();
    qv::finish_frame();
  }
  void poll() {
    if (window) window->wait_events(0.0);
  }
};

Host& host() {
  static Host h;
  return h;
}

qv::Expected<void> make_host() {
  Host& h = host();
  const char* forced = std::getenv("QUATVIEW_BENCH_HOST");
  const bool want_window = std::getenv("DISPLAY") && !(forced && std::string(forced) == "osmesa");
  if (want_window) {
    qv::Expected<std::unique_ptr<qv::GlfwWindow>> window =
        qv::GlfwWindow::create(kWidth, kHeight, "quatview frame_bench");
    if (!window) return qv::fail(window.error());
    h.window = std::move(*window);
    glfwSwapInterval(0);  // measure the work, not the display's refresh
    h.name = "glfw";
  } else {
    qv::Expected<std::unique_ptr<qv::OsmesaContext>> context = qv::OsmesaContext::create(kWidth, kHeight);
    if (!context) return qv::fail(context.error());
    h.osmesa = std::move(*context);
    h.name = "osmesa";
  }
  return {};
}

// --- Meshes, made once per size ---

const qv::MeshData& sphere(std::size_t triangles) {
  static std::map<std::size_t, qv::MeshData> cache;
  auto it = cache.find(triangles);
  if (it == cache.end()) it = cache.emplace(triangles, qv::make_uv_sphere(triangles)).first;
  return it->second;
}

// A drag that keeps the model turning: a circle of pointer positions around the window's centre.
glm::vec2 drag_point(long i) {
  const float a = 0.05f * static_cast<float>(i);
  return {kWidth * 0.5f + 180.0f * std::cos(a), kHeight * 0.5f + 140.0f * std::sin(a)};
}

qv::InputEvent pointer_event(qv::InputEvent::Type type, glm::vec2 p, double t_s) {
  qv::InputEvent e;
  e.type = type;
  e.x = p.x;
  e.y = p.y;
  e.time_s = t_s;
  return e;
}

void report(benchmark::State& state, long allocations) {
  const double frames = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["allocs_per_frame"] = frames > 0 ? static_cast<double>(allocations) / frames : 0.0;
  state.counters["triangles"] = static_cast<double>(sphere(static_cast<std::size_t>(state.range(0))).triangle_count());
  state.SetLabel(host().name);
}

// --- One scene: the viewer with its panels, and the bare renderer, in the same context ---

class FrameScene {
 public:
  // quality: what the viewer draws (a still frame by default). With a quality the levels are built first,
  // as the window builds them (interactive frames draw them, a still frame the one under half a pixel),
  // unless `levels` is false.
  explicit FrameScene(std::size_t triangles, bool panels, std::optional<qv::FrameQuality> quality = std::nullopt,
                      int still_samples = 0, bool levels = true)
      : mesh_(sphere(triangles)) {
    for (const qv::Expected<void>& ready : {renderer_.init(), viewer_.init_gl()}) {
      if (!ready) {
        error_ = ready.error().message;
        return;
      }
    }
    gpu_.upload(mesh_);
    qv::MeshData copy = mesh_;
    viewer_.set_builds_levels(quality && levels);
    // The loader's summary as for the sphere's file: with none, the viewer would say "nothing to draw".
    qv::ModelSummary summary;
    summary.triangle_count = mesh_.indices.size() / 3;
    viewer_.set_model(std::move(copy), "sphere.glb", {}, summary);
    viewer_.set_still_samples(still_samples);
    if (quality) {
      viewer_.wait_for_levels();
      viewer_.set_frame_quality(quality->interactive ? viewer_.interactive_quality().coarsest() : *quality);
    }
    viewer_.settings().show_panels = panels;
    if (const qv::Expected<void> ready = ui_.init(host().window ? host().window.get() : nullptr); !ready) {
      error_ = ready.error().message;
      return;
    }
    // The camera the viewer frames this mesh with, so the bare draw draws the same picture.
    const qv::CameraView camera = qv::frame_camera(mesh_.bounds, qv::CameraState{}, kSize);
    params_.pivot = mesh_.bounds.center;
    params_.view = camera.view;
    params_.projection = camera.projection;
    params_.eye_world = camera.eye;
    params_.light_dir_world = glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f));
    // One frame first: the trackball learns the viewport and its ball there, so the press starts a drag.
    viewer_.frame(0.0, kSize, kSize);
    viewer_.handle(pointer_event(qv::InputEvent::Type::press, drag_point(0), 0.0));
    // Twenty frames of each, so shader variants are compiled (llvmpipe compiles some only after a few
    // frames: its own C++ allocations would count), ImGui's layout has settled and every buffer has
    // reached its size before anything is timed or counted.
    for (int k = 0; k < 20; ++k) {
      bare_frame();
      interactive_frame();
    }
    ready_ = true;
  }
  bool ready() const { return ready_; }
  long long scene_draws() const { return viewer_.scene_draws(); }
  const std::string& error() const { return error_; }

  // glClear + MeshRenderer::draw of the GpuMesh, turning about +y, nothing else.
  void bare_frame() {
    host().poll();
    params_.orientation = glm::angleAxis(0.01f * static_cast<float>(bare_i_++), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::vec3 background = qv::ViewerSettings{}.background;
    qv::begin_frame(kSize, background);
    renderer_.draw(gpu_, params_);
    host().end_frame();
  }
  // What the window does while the user drags: the event, the panels, Viewer::frame, the swap.
  void interactive_frame() {
    host().poll();
    t_s_ += 1.0 / 60.0;
    viewer_.handle(pointer_event(qv::InputEvent::Type::move, drag_point(++drag_i_), t_s_));
    ui_.begin_frame(kSize, glm::vec2(1.0f), 1.0f / 60.0f);
    requests_.clear();
    qv::draw_viewer_panels(viewer_, 1.0f / 60.0f, requests_);
    ui_.end_frame();
    viewer_.frame(t_s_, kSize, kSize);
    ui_.draw();
    host().end_frame();
  }
  // The same frame with the GL work finished after each stage, for the time each takes.
  struct Stages {
    double input_and_panels_ms = 0, scene_ms = 0, panels_draw_ms = 0, swap_ms = 0;
  };
  void staged_frame(Stages& out) {
    auto t0 = std::chrono::steady_clock::now();
    host().poll();
    t_s_ += 1.0 / 60.0;
    viewer_.handle(pointer_event(qv::InputEvent::Type::move, drag_point(++drag_i_), t_s_));
    ui_.begin_frame(kSize, glm::vec2(1.0f), 1.0f / 60.0f);
    requests_.clear();
    qv::draw_viewer_panels(viewer_, 1.0f / 60.0f, requests_);
    ui_.end_frame();
    auto t1 = std::chrono::steady_clock::now();
    viewer_.frame(t_s_, kSize, kSize);
    qv::finish_frame();
    auto t2 = std::chrono::steady_clock::now();
    ui_.draw();
    qv::finish_frame();
    auto t3 = std::chrono::steady_clock::now();
    host().end_frame();
    auto t4 = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    out.input_and_panels_ms += ms(t0, t1);
    out.scene_ms += ms(t1, t2);
    out.panels_draw_ms += ms(t2, t3);
    out.swap_ms += ms(t3, t4);
  }

 private:
  const qv::MeshData& mesh_;
  std::vector<qv::ViewerCommand> requests_;
  std::string error_;
  bool ready_ = false;
  qv::MeshRenderer renderer_;
  qv::GpuMesh gpu_;
  qv::MeshDrawParams params_;
  qv::Viewer viewer_;
  qv::ImGuiLayer ui_;
  long bare_i_ = 0, drag_i_ = 0;
  double t_s_ = 0.0;
};

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// --- Benchmarks ---

void BM_BareDraw(benchmark::State& state) {
  FrameScene scene(static_cast<std::size_t>(state.range(0)), true);
  if (!scene.ready()) return state.SkipWithError(scene.error().c_str());
  const long before = g_allocations.load();
  for (auto _ : state) scene.bare_frame();
  report(state, g_allocations.load() - before);
}

void frames(benchmark::State& state, bool panels) {
  FrameScene scene(static_cast<std::size_t>(state.range(0)), panels);
  if (!scene.ready()) return state.SkipWithError(scene.error().c_str());
  const long before = g_allocations.load();
  for (auto _ : state) scene.interactive_frame();
  report(state, g_allocations.load() - before);
}
void BM_ViewerFrame(benchmark::State& state) { frames(state, false); }

// The window's frames with the interactive path: the coarsest interactive frame (simplified mesh, no
// multisampling, half resolution) and the multisampled still frame, panels shown, each stage finished
// before the next is timed.
void staged(benchmark::State& state, std::optional<qv::FrameQuality> quality, int still_samples, bool levels = true) {
  FrameScene scene(static_cast<std::size_t>(state.range(0)), true, quality, still_samples, levels);
  if (!scene.ready()) return state.SkipWithError(scene.error().c_str());
  FrameScene::Stages stages;
  const long long draws_before = scene.scene_draws();
  const long before = g_allocations.load();
  for (auto _ : state) scene.staged_frame(stages);
  report(state, g_allocations.load() - before);
  const double n = static_cast<double>(state.iterations());
  state.counters["input_panels_ms"] = stages.input_and_panels_ms / n;
  state.counters["scene_ms"] = stages.scene_ms / n;
  state.counters["panels_draw_ms"] = stages.panels_draw_ms / n;
  state.counters["swap_ms"] = stages.swap_ms / n;
  state.counters["scene_draws_per_frame"] = static_cast<double>(scene.scene_draws() - draws_before) / n;
}
void BM_CoarsestInteractiveFrame(benchmark::State& state) {
  qv::FrameQuality interactive;
  interactive.interactive = true;
  staged(state, interactive, 4);
}
void BM_StillFrameMsaa4(benchmark::State& state) { staged(state, qv::FrameQuality{0, 4, 1.0f, false}, 4); }
// The same still frame from the full mesh, as before still frames took a level (mesh/still_level.h).
void BM_StillFrameMsaa4FullMesh(benchmark::State& state) {
  staged(state, qv::FrameQuality{0, 4, 1.0f, false}, 4, false);
}
// The same frame without multisampling: what a first, not yet antialiased, full-resolution picture costs.
void BM_StillFrameNoMsaa(benchmark::State& state) { staged(state, qv::FrameQuality{0, 0, 1.0f, false}, 4); }
void BM_InteractiveFrame(benchmark::State& state) { frames(state, true); }

// The ratio the target is about, robust to a busy machine: bare and interactive frames alternate, so
// both see the same load. Time per iteration is one of each.
void BM_InteractiveVsBare(benchmark::State& state) {
  FrameScene scene(static_cast<std::size_t>(state.range(0)), true);
  if (!scene.ready()) return state.SkipWithError(scene.error().c_str());
  double bare_ms = 0.0, interactive_ms = 0.0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    scene.bare_frame();
    bare_ms += elapsed_ms(t0);
    t0 = std::chrono::steady_clock::now();
    scene.interactive_frame();
    interactive_ms += elapsed_ms(t0);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["bare_ms"] = bare_ms / n;
  state.counters["interactive_ms"] = interactive_ms / n;
  state.counters["ratio"] = bare_ms > 0.0 ? interactive_ms / bare_ms : 0.0;
  state.SetLabel(host().name);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (const qv::Expected<void> made = make_host(); !made) {
    std::fprintf(stderr, "frame_bench: %s\n", made.error().message.c_str());
    return 1;
  }
  ImGui::SetAllocatorFunctions(imgui_alloc, imgui_free);
  std::fprintf(stderr, "frame_bench: host %s, %s, %dx%d\n", host().name.c_str(), qv::gl_renderer_string().c_str(),
               kWidth, kHeight);
  for (auto* bench : {benchmark::RegisterBenchmark("BM_BareDraw", BM_BareDraw),
                      benchmark::RegisterBenchmark("BM_ViewerFrame", BM_ViewerFrame),
                      benchmark::RegisterBenchmark("BM_InteractiveFrame", BM_InteractiveFrame),
                      benchmark::RegisterBenchmark("BM_InteractiveVsBare", BM_InteractiveVsBare),
                      benchmark::RegisterBenchmark("BM_CoarsestInteractiveFrame", BM_CoarsestInteractiveFrame),
                      benchmark::RegisterBenchmark("BM_StillFrameMsaa4", BM_StillFrameMsaa4),
                      benchmark::RegisterBenchmark("BM_StillFrameMsaa4FullMesh", BM_StillFrameMsaa4FullMesh),
                      benchmark::RegisterBenchmark("BM_StillFrameNoMsaa", BM_StillFrameNoMsaa)}) {
    bench->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  host().window.reset();
  host().osmesa.reset();
  return 0;
}
